#pragma once
// State equations (14) of the GTS system (1):
//   x = [θ_l, ω_l, θ_m, ω_m],  θ = θ_m - N0 θ_l,
//   J_l ω̇_l = N0 D(θ) - c_l ω_l,   J_m ω̇_m = τ - D(θ) - c_m ω_m,
// with D the hard deadzone (2) (the true plant), one frozen piece of it (mode-locked
// integration), or the smooth model T_s (3) (the "smooth plant" the law is designed on).
#include <Eigen/Core>

#include "model/deadzone.hpp"
#include "model/inline.hpp"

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
  PlantState<T> dx;
  dx[0] = x[1];
  dx[1] = (p.N0 * D - p.c_l * x[1]) / p.J_l;
  dx[2] = x[3];
  dx[3] = (tau - D - p.c_m * x[3]) / p.J_m;
  return dx;
}

// Transmission torque of the plant model at relative displacement θ.
template <class T, class P>
T transmission_torque(const T& theta, const PlantParamsT<P>& p, const PlantModel& m) {
  return m.kind == DeadzoneKind::smooth ? dead_smooth(theta, p, m.rho) : dead_hard(theta, p);
}

// (14) with the hard deadzone (2) or the smooth model (3).
template <class T, class P>
PlantState<T> plant_rhs(const PlantState<T>& x, const T& tau, const PlantParamsT<P>& p,
                        const PlantModel& m) {
  const T theta = x[2] - p.N0 * x[0];
  return plant_rhs_given_torque(x, tau, transmission_torque(theta, p, m), p);
}

}  // namespace gts
