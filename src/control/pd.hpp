#pragma once
// PD (25) with the derivative on the measurement, and PD with the Brandenburg load
// observer (26), templated on the scalar.
//   PD:        τ = kp (r - θ_l) - kd ω_l          (ė = ṙ - ω_l with ṙ dropped: no kick)
//   observer:  J_m dω̂_m/dt = -c_m ω̂_m - T̂ + τ,   dT̂/dt = ko (ω̂_m - ω_m)
//   PD+obs:    τ = kp (r - θ_l) - kd ω_l + ks T̂
#include <Eigen/Core>

#include "model/plant.hpp"

namespace gts {

template <class T>
T pd_torque(const PlantState<T>& x, const T& r, double kp, double kd) {
  return kp * (r - x[0]) - kd * x[1];
}

// Observer state o = [ω̂_m, T̂]; returns its time derivative for applied torque τ.
template <class T, class P>
Eigen::Matrix<T, 2, 1> brandenburg_observer_rhs(const Eigen::Matrix<T, 2, 1>& o,
                                                const PlantState<T>& x, const T& tau,
                                                const PlantParamsT<P>& p, double ko) {
  Eigen::Matrix<T, 2, 1> d;
  d[0] = (-p.c_m * o[0] - o[1] + tau) / p.J_m;
  d[1] = ko * (o[0] - x[3]);
  return d;
}

}  // namespace gts
