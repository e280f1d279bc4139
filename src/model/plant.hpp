#pragma once
// State equations (14) of the GTS system (1), with Coulomb friction (issue 16):
//   x = [θ_l, ω_l, θ_m, ω_m],  θ = θ_m - N0 θ_l,
//   J_l ω̇_l = N0 D(θ) - c_l ω_l - T_cl s(ω_l),   J_m ω̇_m = τ - D(θ) - c_m ω_m - T_cm s(ω_m),
// with D the hard deadzone (2) (the true plant), one frozen piece of it (mode-locked
// integration), or the smooth model T_s (3) (the "smooth plant" the law is designed on).
//
// Coulomb friction is regularised, s(ω) = tanh(ω/ω_c) with ω_c = p.coulomb_speed (default
// 0.01 rad/s), rather than a hard sign with stiction events: one smooth, templated term that
// simulate (double, DOPRI5), identify (ceres::Jet, RK4) and tune share, differentiable
// everywhere. Near ω = 0 it acts as a viscous friction T_c/ω_c, a fast mode of rate
// T_c/(ω_c J): DOPRI5 adapts its step to it, identify's RK4 sub-steps count it
// (open_loop.hpp: rk4_substeps_for). A body "stuck" by |τ| < T_c creeps at
// ω = ω_c·atanh(τ/T_c) instead of resting exactly. With T_cm = T_cl = 0 exactly (value and
// derivatives: is_exact_zero) the term is skipped, so the model is bit-identical to (14).
#include <Eigen/Core>
#include <cmath>

#include "model/deadzone.hpp"
#include "model/inline.hpp"
#include "model/scalar.hpp"

namespace gts {

template <class T>
using PlantState = Eigen::Matrix<T, 4, 1>;

enum class DeadzoneKind { hard, smooth };

// Which transmission torque the plant uses.
struct PlantModel {
  DeadzoneKind kind = DeadzoneKind::hard;
  double rho = 20.0;  // soft degree ϱ, used when kind == smooth
};

template <class T>
T relative_displacement(const PlantState<T>& x, const T& N0) {
  return x[2] - N0 * x[0];
}

// Right-hand side of (14) for a given transmission torque D.
template <class T, class P>
GTS_ALWAYS_INLINE PlantState<T> plant_rhs_given_torque(const PlantState<T>& x, const T& tau,
                                                       const T& D, const PlantParamsT<P>& p) {
  using std::tanh;
  PlantState<T> dx;
  T load = p.N0 * D - p.c_l * x[1];
  if (!is_exact_zero(p.T_cl)) load -= p.T_cl * tanh(x[1] / p.coulomb_speed);
  T motor = tau - D - p.c_m * x[3];
  if (!is_exact_zero(p.T_cm)) motor -= p.T_cm * tanh(x[3] / p.coulomb_speed);
  dx[0] = x[1];
  dx[1] = load / p.J_l;
  dx[2] = x[3];
  dx[3] = motor / p.J_m;
  return dx;
}

// Transmission torque of the plant model at relative displacement θ.
template <class T, class P>
GTS_ALWAYS_INLINE T transmission_torque(const T& theta, const PlantParamsT<P>& p,
                                        const PlantModel& m) {
  return m.kind == DeadzoneKind::smooth ? dead_smooth(theta, p, m.rho) : dead_hard(theta, p);
}

// (14) with the hard deadzone (2) or the smooth model (3).
template <class T, class P>
GTS_ALWAYS_INLINE PlantState<T> plant_rhs(const PlantState<T>& x, const T& tau,
                                          const PlantParamsT<P>& p, const PlantModel& m) {
  const T theta = x[2] - p.N0 * x[0];
  return plant_rhs_given_torque(x, tau, transmission_torque(theta, p, m), p);
}

}  // namespace gts
