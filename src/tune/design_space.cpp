#include "tune/design_space.hpp"

#include <algorithm>
#include <sstream>

#include "control/pole_placement.hpp"
#include "model/errors.hpp"

namespace gts {

namespace {
void check_bounds(const Bounds& b, const std::string& name, bool positive) {
  std::ostringstream os;
  os.precision(17);
  if (!std::isfinite(b.lo) || !std::isfinite(b.hi)) {
    os << name << " = [" << b.lo << ", " << b.hi << "]: bounds must be finite";
    throw InputError(os.str());
  }
  if (b.lo > b.hi) {
    os << name << " = [" << b.lo << ", " << b.hi << "]: lower bound above upper bound";
    throw InputError(os.str());
  }
  if (positive && b.lo <= 0) {
    os << name << " = [" << b.lo << ", " << b.hi << "]: must be > 0";
    throw InputError(os.str());
  }
}
}  // namespace

DesignSpace::DesignSpace(std::vector<PoleGroup> groups, Bounds log10_rho, const std::string& where)
    : groups_(std::move(groups)), log10_rho_(log10_rho) {
  int order = 0;
  for (size_t i = 0; i < groups_.size(); ++i) {
    const PoleGroup& g = groups_[i];
    const std::string base = where + ".poles[" + std::to_string(i) + "]";
    if (g.kind == PoleGroup::Kind::real) {
      if (g.multiplicity < 1 || g.multiplicity > 4)
        throw InputError(base + ".multiplicity = " + std::to_string(g.multiplicity) +
                         ": must be 1, 2, 3 or 4");
      check_bounds(g.rate, base + ".rate", true);
      vars_.push_back({"poles[" + std::to_string(i) + "].rate", g.rate});
    } else {
      check_bounds(g.omega_n, base + ".omega_n", true);
      check_bounds(g.zeta, base + ".zeta", true);
      vars_.push_back({"poles[" + std::to_string(i) + "].omega_n", g.omega_n});
      vars_.push_back({"poles[" + std::to_string(i) + "].zeta", g.zeta});
    }
    order += g.order();
  }
  if (order != 4)
    throw InputError(where + ".poles: the groups give " + std::to_string(order) +
                     " poles; the law (21) needs exactly 4 (relative degree 4)");
  check_bounds(log10_rho_, where + ".log10_rho", false);
  vars_.push_back({"log10_rho", log10_rho_});
  for (size_t i = 0; i < vars_.size(); ++i)
    if (!vars_[i].bounds.fixed()) free_.push_back(int(i));
}

std::vector<double> DesignSpace::values_from_unit(const std::vector<double>& u) const {
  std::vector<double> v(vars_.size());
  for (size_t i = 0; i < vars_.size(); ++i) v[i] = vars_[i].bounds.lo;
  for (size_t j = 0; j < free_.size() && j < u.size(); ++j) {
    const Bounds& b = vars_[size_t(free_[j])].bounds;
    v[size_t(free_[j])] = b.lo + std::clamp(u[j], 0.0, 1.0) * (b.hi - b.lo);
  }
  return v;
}

std::vector<double> DesignSpace::unit_from_values(const std::vector<double>& values) const {
  std::vector<double> u(free_.size());
  for (size_t j = 0; j < free_.size(); ++j) {
    const Bounds& b = vars_[size_t(free_[j])].bounds;
    u[j] = std::clamp((values[size_t(free_[j])] - b.lo) / (b.hi - b.lo), 0.0, 1.0);
  }
  return u;
}

std::vector<double> DesignSpace::center_values() const {
  std::vector<double> v(vars_.size());
  for (size_t i = 0; i < vars_.size(); ++i) v[i] = 0.5 * (vars_[i].bounds.lo + vars_[i].bounds.hi);
  return v;
}

Design DesignSpace::decode(const std::vector<double>& values) const {
  Design d;
  d.values = values;
  size_t iv = 0;
  for (const PoleGroup& g : groups_) {
    if (g.kind == PoleGroup::Kind::real) {
      const double a = values[iv++];
      for (int m = 0; m < g.multiplicity; ++m) d.poles.emplace_back(-a, 0.0);
    } else {
      const double w = values[iv++], z = values[iv++];
      if (z < 1.0) {
        const double wd = w * std::sqrt(1.0 - z * z);
        d.poles.emplace_back(-z * w, wd);
        d.poles.emplace_back(-z * w, -wd);
      } else {
        const double q = w * std::sqrt(z * z - 1.0);
        d.poles.emplace_back(-z * w + q, 0.0);
        d.poles.emplace_back(-z * w - q, 0.0);
      }
    }
  }
  d.rho = std::pow(10.0, values[iv]);
  // Gains from the polynomial of the groups (exact for any ζ), and k_g = k1.
  Eigen::Vector4d k;
  double rho = 0;
  gains_of_values<double>(values, k, rho);
  d.k = k;
  d.k_g = k[0];
  return d;
}

ControllerSpec controller_for(const Design& d, const ControllerSpec& base) {
  ControllerSpec c = base;
  c.rho = d.rho;
  c.poles = d.poles;
  c.gains.k = d.k;
  c.gains.k_g = d.k_g;
  return c;
}

}  // namespace gts
