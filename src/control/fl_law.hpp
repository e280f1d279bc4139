#pragma once
// Feedback-linearising law of Section III, templated on the scalar.
//
// Coordinates (15) on the smooth plant (D = T_s):
//   z1 = θ_l, z2 = ω_l, z3 = (N0 T_s - c_l ω_l)/J_l,  z4 = (N0 ι θ̇ - c_l z3)/J_l,
//   θ̇ = ω_m - N0 ω_l.
// Differentiating z4 along (14) with D = T_s:
//   ż4 = [N0 λ θ̇² + N0 ι ((τ - T_s - c_m ω_m)/J_m - N0 z3) - c_l z4] / J_l,
// so ż4 = u exactly (ż = A z + b u) for
//   τ = J_m/(N0 ι) [J_l u - N0 λ θ̇² + N0² ι z3 + c_l z4] + T_s + c_m ω_m.     (derived)
// The printed (17) reads
//   τ = J_m/(N0 ι) [u - N0 λ θ̇² + (N0ι/J_m)(T_s + c_m ω_m)
//                   - (c_l²/J_l - N0² ι)(N0 T_s - c_l ω_l)/J_l + c_l N0 ι θ̇]    (printed)
// which equals the derived law only when J_l = 1: it lacks the factor J_l on u and the
// 1/J_l on c_l N0 ι θ̇ (c_l z4 = c_l N0 ι θ̇/J_l - c_l² z3/J_l).
// u = -kᵀz + k_g r is (21).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "model/inline.hpp"
#include "model/plant.hpp"
#include "model/scalar.hpp"

namespace gts {

enum class FlVariant { derived, printed };

template <class T>
struct FlCoordinates {
  Eigen::Matrix<T, 4, 1> z;
  T theta_dot, Ts, iota, lambda;
};

// Invariants of the law for one plant and ϱ (T_s's SoftDegree, 1/J_l, the singularity bound
// iota_min·min(k_l, k_r)): computed once per run by ClosedLoop instead of at every right-hand
// side. The law forms the same operations from them, so the numbers are the same (double and
// ceres::Jet alike).
template <class T>
struct FlConstants {
  SoftDegree<T> sd;
  T inv_Jl;
  double iota_min_abs = 0.0;
};

template <class T, class P, class R>
FlConstants<T> fl_constants(const PlantParamsT<P>& p, const R& rho, double iota_min_rel) {
  FlConstants<T> f;
  f.sd = soft_degree<T>(p, rho);
  f.inv_Jl = T(1.0) / p.J_l;
  f.iota_min_abs = iota_min_rel * std::min(value_of(p.k_l), value_of(p.k_r));
  return f;
}

// The coordinate change (15) (and the quantities the law needs).
template <class T, class P>
GTS_ALWAYS_INLINE FlCoordinates<T> fl_coordinates(const PlantState<T>& x, const PlantParamsT<P>& p,
                                                  const FlConstants<T>& f) {
  FlCoordinates<T> c;
  const T theta = x[2] - p.N0 * x[0];
  c.theta_dot = x[3] - p.N0 * x[1];
  const SmoothDeadzone<T> sd = smooth_deadzone(theta, p, f.sd);
  c.Ts = sd.Ts;
  c.iota = sd.iota;
  c.lambda = sd.lambda;
  c.z[0] = x[0];
  c.z[1] = x[1];
  c.z[2] = (p.N0 * c.Ts - p.c_l * x[1]) * f.inv_Jl;
  c.z[3] = (p.N0 * c.iota * c.theta_dot - p.c_l * c.z[2]) * f.inv_Jl;
  return c;
}

template <class T, class P, class R>
GTS_ALWAYS_INLINE FlCoordinates<T> fl_coordinates(const PlantState<T>& x, const PlantParamsT<P>& p,
                                                  const R& rho) {
  return fl_coordinates(x, p, fl_constants<T>(p, rho, 0.0));
}

namespace detail {
// kᵀz of (21). For double written out in the order Eigen's dot() sums four doubles (SSE2
// packets of two: (k0 z0 + k2 z2) + (k1 z1 + k3 z3)), so the numbers are dot()'s: dot() reads
// z, just stored component by component, as 16-byte packets, a load the CPU cannot forward
// from the two stores, and that stall in every right-hand side cost the paper step's kernel
// about 10 µs (benches/README.md, session 14). Other scalars (ceres::Jet) keep dot().
template <class T>
GTS_ALWAYS_INLINE T dot4(const Eigen::Matrix<T, 4, 1>& k, const Eigen::Matrix<T, 4, 1>& z) {
  if constexpr (std::is_same_v<T, double>)
    return (k[0] * z[0] + k[2] * z[2]) + (k[1] * z[1] + k[3] * z[3]);
  else
    return k.dot(z);
}

// The law (17) for the virtual input u, with the singularity bound iota_min_abs on ι.
template <class T, class P>
GTS_ALWAYS_INLINE T fl_torque_given(const FlCoordinates<T>& c, const PlantState<T>& x, const T& u,
                                    const PlantParamsT<P>& p, FlVariant variant,
                                    double iota_min_abs, bool* singular) {
  const T N0i = p.N0 * c.iota;
  if (!(value_of(c.iota) > iota_min_abs)) {
    if (singular) *singular = true;
    return T(0.0);
  }
  T bracket;
  if (variant == FlVariant::derived) {
    bracket = p.J_l * u - p.N0 * c.lambda * c.theta_dot * c.theta_dot + p.N0 * N0i * c.z[2] +
              p.c_l * c.z[3];
    const T tau = p.J_m / N0i * bracket + c.Ts + p.c_m * x[3];
    if (singular && !std::isfinite(value_of(tau))) *singular = true;
    return tau;
  }
  bracket = u - p.N0 * c.lambda * c.theta_dot * c.theta_dot + N0i / p.J_m * (c.Ts + p.c_m * x[3]) -
            (p.c_l * p.c_l / p.J_l - p.N0 * N0i) * c.z[2] + p.c_l * N0i * c.theta_dot;
  const T tau = p.J_m / N0i * bracket;
  if (singular && !std::isfinite(value_of(tau))) *singular = true;
  return tau;
}
}  // namespace detail

// Torque of the FL law for the virtual input u. `singular` is set when N0 ι is below
// `iota_min` (relative to min(k_l,k_r)) or the result is not finite: the law cannot be
// evaluated and the caller must report Status::controller_singular.
template <class T, class P>
GTS_ALWAYS_INLINE T fl_torque_from_u(const FlCoordinates<T>& c, const PlantState<T>& x, const T& u,
                                     const PlantParamsT<P>& p, FlVariant variant,
                                     double iota_min_rel, bool* singular) {
  const double kmin = std::min(value_of(p.k_l), value_of(p.k_r));
  return detail::fl_torque_given(c, x, u, p, variant, iota_min_rel * kmin, singular);
}

// (21) u = -kᵀz + k_g r and the law (derived or printed), from the law's invariants.
template <class T, class P>
GTS_ALWAYS_INLINE T fl_torque(const PlantState<T>& x, const T& r, const PlantParamsT<P>& p,
                              const FlConstants<T>& f, const Eigen::Matrix<T, 4, 1>& k,
                              const T& k_g, FlVariant variant, bool* singular) {
  const FlCoordinates<T> c = fl_coordinates(x, p, f);
  const T u = -detail::dot4(k, c.z) + k_g * r;
  return detail::fl_torque_given(c, x, u, p, variant, f.iota_min_abs, singular);
}

template <class T, class P, class R>
GTS_ALWAYS_INLINE T fl_torque(const PlantState<T>& x, const T& r, const PlantParamsT<P>& p,
                              const R& rho, const Eigen::Matrix<T, 4, 1>& k, const T& k_g,
                              FlVariant variant, double iota_min_rel, bool* singular) {
  return fl_torque(x, r, p, fl_constants<T>(p, rho, iota_min_rel), k, k_g, variant, singular);
}

}  // namespace gts
