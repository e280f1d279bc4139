#pragma once
// Design variables of `gts tune`: the closed-loop poles of (21) by groups and the soft
// degree ϱ of (3) on a log10 scale, each with bounds.
//
//   real group of multiplicity m:  (s + a)^m, m poles at -a        variable a   [1/s]
//   complex group:                 s² + 2ζω_n s + ω_n²              variables ω_n [rad/s], ζ [-]
//       ζ < 1: the pair -ζω_n ± iω_n√(1-ζ²);  ζ ≥ 1: two real poles -ω_n(ζ ± √(ζ²-1))
//   log10_rho:                     ϱ = 10^v                        variable v   [-]
//
// The product of the group factors is the characteristic polynomial of A_c = A - b kᵀ,
//   Π(s - p_i) = s⁴ + k4 s³ + k3 s² + k2 s + k1   (control/pole_placement.hpp),
// so k = (k1, k2, k3, k4) and k_g = -1/(cᵀA_c⁻¹b) = k1 (Theorem 4). Formed this way the gains
// are polynomials in the variables — smooth for every ζ > 0, also across ζ = 1 where the
// poles themselves are not — and templated on the scalar for automatic differentiation.
//
// A variable whose bounds coincide is fixed; the solvers see only the free ones, scaled to
// the unit box: x = lo + u (hi - lo), u ∈ [0, 1].
#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "control/controller.hpp"

namespace gts {

struct Bounds {
  double lo = 0.0, hi = 0.0;
  bool fixed() const { return lo == hi; }
};

struct PoleGroup {
  enum class Kind { real, complex };
  Kind kind = Kind::real;
  int multiplicity = 1;       // real groups: number of coincident poles (1..4)
  Bounds rate{1.0, 10.0};     // real: a, the pole is -a                     [1/s]
  Bounds omega_n{1.0, 10.0};  // complex: natural frequency                  [rad/s]
  Bounds zeta{0.3, 1.5};      // complex: damping ratio                       [-]
  int order() const { return kind == Kind::real ? multiplicity : 2; }
};

struct DesignVariable {
  std::string name;  // "poles[0].rate", "poles[1].omega_n", "poles[1].zeta", "log10_rho"
  Bounds bounds;
};

// A point of the design space in physical units.
struct Design {
  std::vector<double> values;               // every variable, fixed ones included
  double rho = 20.0;                        // soft degree ϱ             [-]
  std::vector<std::complex<double>> poles;  // four closed-loop poles
  Eigen::Vector4d k = Eigen::Vector4d::Zero();
  double k_g = 0.0;
};

class DesignSpace {
 public:
  DesignSpace() = default;
  // Throws InputError (prefixed by `where`) unless the orders add up to 4 and every bound is
  // finite, ordered and admissible (a, ω_n, ζ > 0).
  DesignSpace(std::vector<PoleGroup> groups, Bounds log10_rho, const std::string& where = "design");

  const std::vector<PoleGroup>& groups() const { return groups_; }
  const Bounds& log10_rho() const { return log10_rho_; }
  const std::vector<DesignVariable>& variables() const { return vars_; }
  // Indices (into variables()) of the free variables, in solver order.
  const std::vector<int>& free() const { return free_; }
  int num_free() const { return int(free_.size()); }

  // Physical values of all variables from the free ones in the unit box.
  std::vector<double> values_from_unit(const std::vector<double>& u) const;
  // Unit-box coordinates of the free variables of `values` (clamped to [0, 1]).
  std::vector<double> unit_from_values(const std::vector<double>& values) const;
  // Midpoint of every bound.
  std::vector<double> center_values() const;

  Design decode(const std::vector<double>& values) const;
  Design decode_unit(const std::vector<double>& u) const { return decode(values_from_unit(u)); }

  // Coefficients (k1, k2, k3, k4) of the characteristic polynomial and ϱ, templated: `u`
  // holds the free variables in the unit box (double or ceres::Jet).
  template <class T>
  void gains(const T* u, Eigen::Matrix<T, 4, 1>& k, T& rho) const;
  // The same from the physical values of all variables.
  template <class T>
  void gains_of_values(const std::vector<T>& v, Eigen::Matrix<T, 4, 1>& k, T& rho) const;

 private:
  std::vector<PoleGroup> groups_;
  Bounds log10_rho_{0.0, 4.0};
  std::vector<DesignVariable> vars_;
  std::vector<int> free_;
};

// The FL controller of a design: `base` with ϱ, poles, k and k_g replaced.
ControllerSpec controller_for(const Design& d, const ControllerSpec& base);

// ---- template implementation -------------------------------------------------------------
template <class T>
void DesignSpace::gains(const T* u, Eigen::Matrix<T, 4, 1>& k, T& rho) const {
  // Variable values: fixed ones as constants, free ones from the unit box.
  std::vector<T> v(vars_.size());
  for (size_t i = 0; i < vars_.size(); ++i) v[i] = T(vars_[i].bounds.lo);
  for (size_t j = 0; j < free_.size(); ++j) {
    const Bounds& b = vars_[size_t(free_[j])].bounds;
    v[size_t(free_[j])] = T(b.lo) + u[j] * (b.hi - b.lo);
  }
  gains_of_values(v, k, rho);
}

template <class T>
void DesignSpace::gains_of_values(const std::vector<T>& v, Eigen::Matrix<T, 4, 1>& k,
                                  T& rho) const {
  // Polynomial product, coefficients lowest power first.
  T c[5] = {T(1.0), T(0.0), T(0.0), T(0.0), T(0.0)};
  int deg = 0;
  auto multiply = [&](const T* f, int fdeg) {
    T n[5] = {T(0.0), T(0.0), T(0.0), T(0.0), T(0.0)};
    for (int i = 0; i <= deg; ++i)
      for (int j = 0; j <= fdeg; ++j) n[i + j] += c[i] * f[j];
    deg += fdeg;
    for (int i = 0; i < 5; ++i) c[i] = n[i];
  };
  size_t iv = 0;
  for (const PoleGroup& g : groups_) {
    if (g.kind == PoleGroup::Kind::real) {
      const T a = v[iv++];
      const T f[2] = {a, T(1.0)};
      for (int m = 0; m < g.multiplicity; ++m) multiply(f, 1);
    } else {
      const T w = v[iv++];
      const T z = v[iv++];
      const T f[3] = {w * w, T(2.0) * z * w, T(1.0)};
      multiply(f, 2);
    }
  }
  for (int i = 0; i < 4; ++i) k[i] = c[i];
  using std::exp;
  rho = exp(v[iv] * 2.30258509299404568402);  // 10^v
}

}  // namespace gts
