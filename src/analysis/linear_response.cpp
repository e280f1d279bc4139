#include "analysis/linear_response.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "analysis/l1_norm.hpp"
#include "control/pole_placement.hpp"
#include "model/errors.hpp"

namespace gts {

bool piecewise_constant(const Reference& r) {
  switch (r.type) {
    case Reference::Type::step:
    case Reference::Type::square:
      return true;
    case Reference::Type::pwl:
      for (size_t i = 1; i < r.pwl_r.size(); ++i)
        if (r.pwl_r[i] != r.pwl_r[i - 1]) return false;
      return true;
    default:
      return false;
  }
}

std::vector<double> linear_response(const Eigen::Vector4d& k, double k_g, const Eigen::Vector4d& z0,
                                    const Reference& r, const std::vector<double>& t) {
  if (!piecewise_constant(r))
    throw InputError(std::string("linear_response: reference type ") + to_string(r.type) +
                     " is not piecewise constant");
  const Eigen::Matrix4d Ac = closed_loop_matrix(k);
  const Eigen::Vector4d bk = chain_b() * k_g;
  const Eigen::Matrix4d Acinv = Ac.inverse();
  auto z_eq = [&](double rv) -> Eigen::Vector4d { return -Acinv * bk * rv; };
  std::vector<double> y(t.size());
  if (t.empty()) return y;
  double ta = 0.0;
  Eigen::Vector4d z = z0;
  double rv = r(0.0);
  double cached_dt = -1.0;
  Eigen::Matrix4d Phi = Eigen::Matrix4d::Identity();
  // The steps seen, exactly: the rounding of t (2e-15 s at t ≈ 10 s) exceeds 1e-13·dt of a
  // 2 ms grid, so the steps of a grid take a few dozen distinct values, and with one cached
  // step e^{A_c dt} was recomputed at almost every sample (a quarter of gts verify).
  std::vector<std::pair<double, Eigen::Matrix4d>> seen;
  size_t next_slot = 0;
  auto propagate = [&](double dt) {
    if (dt <= 0) return;
    // Output grids repeat one step up to rounding of t: reuse e^{A_c dt} then (the time
    // error, ≤ 1e-13·dt, is far below the integrator's).
    if (std::abs(dt - cached_dt) > 1e-13 * dt) {
      // A step seen before exactly has the same e^{A_c dt}; else computed.
      auto it =
          std::find_if(seen.begin(), seen.end(), [&](const auto& e) { return e.first == dt; });
      if (it != seen.end()) {
        Phi = it->second;
      } else {
        Phi = expm(Eigen::MatrixXd(Ac * dt));
        if (seen.size() < 64) {
          seen.emplace_back(dt, Phi);
        } else {
          seen[next_slot] = {dt, Phi};
          next_slot = (next_slot + 1) % seen.size();
        }
      }
      cached_dt = dt;
    }
    const Eigen::Vector4d ze = z_eq(rv);
    z = Phi * (z - ze) + ze;
  };
  for (size_t j = 0; j < t.size(); ++j) {
    // Jumps of r in (ta, t_j]: propagate to each, then switch level (r right-continuous).
    for (double tb = r.next_breakpoint(ta); tb <= t[j]; tb = r.next_breakpoint(ta)) {
      propagate(tb - ta);
      ta = tb;
      rv = r(tb);
    }
    propagate(t[j] - ta);
    ta = t[j];
    y[j] = z[0];
  }
  return y;
}

}  // namespace gts
