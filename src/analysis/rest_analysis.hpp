#pragma once
// Rest analysis of the closed loop for a constant reference r, templated on the scalar so
// that the Ipopt adapter differentiates it with ceres::Jet.
//
// Equilibria (analysis/equilibrium.hpp): at rest on the hard plant (2), N0 Dead[θ] = 0 and
// τ = Dead[θ] = 0, so every θ in the plant's gap [-α_l, α_r] is an equilibrium, with the
// load at the y*(θ) where the law gives τ(y; θ) = 0. For the FL laws τ is affine in y = z1
// at rest, so y* follows from two evaluations of the law; e(θ) = r - y*(θ). The law is
// evaluated with its own model `law` of the plant (model mismatch in robust tuning).
//
// Attractivity of the rest set. In the gap the load is decoupled (J_l ω̇_l = -c_l ω_l) and
// the motor obeys J_m θ̈_m = τ - c_m ω_m. Linearised at an equilibrium,
//   λ² + d λ + q = 0,  d = (c_m - ∂τ/∂ω_m)/J_m,  q = -(∂τ/∂θ_m)/J_m,
// (the other eigenvalues: 0 along the equilibrium set and -c_l/J_l). The slowest decay rate
// of the motor at rest is σ(θ) = min Re(-λ). For the derived law one finds
// ∂τ/∂ω_m = c_m + J_m(c_l/J_l - k4) and, for small ϱ, q ≈ k3 - k4 c_l/J_l + c_l²/J_l²
// - ι(N0²/J_l + 1/J_m), while e ∝ T_s(θ) q / k1: driving the steady-state error to zero by
// pole placement drives q, hence the restoring stiffness in the gap, to zero — past it the
// rest set repels and the loop limit-cycles. The rest_decay_rate constraint keeps σ ≥ σ_min:
//   σ(θ) ≥ σ_min  ⇔  d - 2σ_min > 0  and  σ_min² - d σ_min + q > 0   (Routh–Hurwitz of the
// shifted polynomial), two smooth conditions used by the solvers.
//
// ∂τ/∂ω_m is exact by a central difference (τ is quadratic in ω_m at rest: λθ̇² and linear
// terms); ∂τ/∂θ_m by a fourth-order central difference with a step far below the length
// scales of T_s (truncation ~ (3e-3)⁴ relative, rounding well below 1e-9).
#include <algorithm>
#include <cmath>
#include <limits>

#include "control/closed_loop_rhs.hpp"
#include "model/scalar.hpp"

namespace gts {

template <class T>
struct RestPoint {
  T error;  // e(θ) = r - y*(θ)                               [rad]
  T d, q;   // λ² + d λ + q of the motor at rest                [1/s], [1/s²]
  T tau_l, tau_wl;  // ∂τ/∂θ_l (θ_m fixed) and ∂τ/∂ω_l of the law at rest  [N·m/rad], [N·m·s/rad]
                    // (with d, q: the linearised law, analysis/contact_stability.hpp)
  bool singular = false;  // the law cannot be evaluated (ι too small) or y* undefined
};

// The law's torque near rest: load at y with speed w_l, relative displacement θ (plant's),
// motor speed w.
template <class T>
T torque_at_rest(const T& y, const T& theta, const T& w, const T& r, const PlantParams& plant,
                 const PlantParams& law, const ControllerSpec& spec, const ControllerParamsT<T>& c,
                 bool* singular, const T& w_l = T(0.0)) {
  LoopState<T> X;
  X[0] = y;
  X[1] = w_l;
  X[2] = theta + plant.N0 * y;
  X[3] = w;
  X[4] = w;
  X[5] = T(0.0);
  return controller_torque(X, r, law, spec, c, singular);
}

// Central-difference step for ∂τ/∂θ_m: 3e-3 of the smallest length scale of T_s (the gap,
// and 1/(ϱ_max k) for the largest soft degree the design allows). It must not depend on the
// design, or the derivatives of the difference quotient would not be those of a fixed formula.
inline double rest_theta_step(const PlantParams& plant, const PlantParams& law, double rho_max) {
  const double scale = std::min(law.alpha_l + law.alpha_r + plant.alpha_l + plant.alpha_r,
                                1.0 / (std::max(rho_max, 1e-12) * std::max(law.k_l, law.k_r)));
  return 3e-3 * std::max(scale, 1e-12);
}

template <class T>
RestPoint<T> rest_point(double theta_d, double r_d, const PlantParams& plant,
                        const PlantParams& law, const ControllerSpec& spec,
                        const ControllerParamsT<T>& c, double theta_step) {
  RestPoint<T> rp;
  bool sing = false;
  const T r(r_d), theta(theta_d), zero(0.0);
  const T y0 = r, y1 = r + T(1.0);
  const T t0 = torque_at_rest(y0, theta, zero, r, plant, law, spec, c, &sing);
  const T t1 = torque_at_rest(y1, theta, zero, r, plant, law, spec, c, &sing);
  if (sing || !(std::abs(value_of(t1 - t0)) > 0.0)) {
    rp.singular = true;
    rp.error = rp.d = rp.q = rp.tau_l = rp.tau_wl = T(std::numeric_limits<double>::quiet_NaN());
    return rp;
  }
  const T y_star = y0 - t0 * (y1 - y0) / (t1 - t0);
  rp.error = r - y_star;
  // ∂τ/∂ω_m: central difference, exact for the quadratic dependence.
  const double hw = 1e-3;
  const T tw_p = torque_at_rest(y_star, theta, T(hw), r, plant, law, spec, c, &sing);
  const T tw_m = torque_at_rest(y_star, theta, T(-hw), r, plant, law, spec, c, &sing);
  const T dtau_dw = (tw_p - tw_m) / (2.0 * hw);
  // ∂τ/∂θ_m at fixed y (θ_m and θ move together), step `theta_step` (rest_theta_step).
  const double ht = theta_step;
  auto tau_th = [&](double dth) {
    return torque_at_rest(y_star, T(theta_d + dth), zero, r, plant, law, spec, c, &sing);
  };
  // Fourth-order central difference: (f(-2h) - 8f(-h) + 8f(h) - f(2h)) / 12h.
  const T dtau_dth =
      (tau_th(-2.0 * ht) - 8.0 * tau_th(-ht) + 8.0 * tau_th(ht) - tau_th(2.0 * ht)) / (12.0 * ht);
  rp.d = (plant.c_m - dtau_dw) / plant.J_m;
  rp.q = -dtau_dth / plant.J_m;
  // τ is affine in y at rest: t1 - t0 = ∂τ/∂y at fixed θ = ∂τ/∂θ_l + N0 ∂τ/∂θ_m.
  rp.tau_l = (t1 - t0) / (y1 - y0) - plant.N0 * dtau_dth;
  // ∂τ/∂ω_l: central difference (like ∂τ/∂ω_m, exact for a quadratic dependence).
  const T tl_p = torque_at_rest(y_star, theta, zero, r, plant, law, spec, c, &sing, T(hw));
  const T tl_m = torque_at_rest(y_star, theta, zero, r, plant, law, spec, c, &sing, T(-hw));
  rp.tau_wl = (tl_p - tl_m) / (2.0 * hw);
  rp.singular = sing;
  return rp;
}

// Slowest decay rate min Re(-λ) of λ² + d λ + q (negative: the rest point repels).
inline double decay_rate(double d, double q) {
  const double disc = d * d - 4.0 * q;
  if (disc < 0) return 0.5 * d;
  return 0.5 * (d - std::sqrt(disc));
}

// θ_j, j = 0..n-1, evenly over the plant's gap [-α_l, α_r] (both ends included).
inline double gap_point(const PlantParams& plant, int j, int n) {
  const double a = -plant.alpha_l, b = plant.alpha_r;
  return n <= 1 ? 0.5 * (a + b) : a + (b - a) * double(j) / double(n - 1);
}

}  // namespace gts
