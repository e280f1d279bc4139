#pragma once
// The closed loop (plant (14) + controller) as one templated right-hand side, shared by
// the adaptive double integrator, the fixed-step RK4 and automatic differentiation.
// State X = [θ_l, ω_l, θ_m, ω_m, ω̂_m, T̂] (the last two: Brandenburg observer (26), zero
// derivatives for the other controllers).
#include <Eigen/Core>
#include <algorithm>

#include "control/controller.hpp"
#include "control/fl_law.hpp"
#include "control/pd.hpp"
#include "model/inline.hpp"
#include "model/plant.hpp"
#include "model/scalar.hpp"

namespace gts {

template <class T>
using LoopState = Eigen::Matrix<T, 6, 1>;

// Controller quantities that may be design variables (scalar T for AD).
template <class T>
struct ControllerParamsT {
  T rho;
  Eigen::Matrix<T, 4, 1> k;
  T k_g;
  T kp, kd, ks;
};

template <class T>
ControllerParamsT<T> controller_params(const ControllerSpec& s) {
  ControllerParamsT<T> c;
  c.rho = T(s.rho);
  for (int i = 0; i < 4; ++i) c.k[i] = T(s.gains.k[i]);
  c.k_g = T(s.gains.k_g);
  c.kp = T(s.kp);
  c.kd = T(s.kd);
  c.ks = T(s.ks);
  return c;
}

// Commanded torque of the controller (before saturation); `f`: the FL law's invariants for
// p and c.rho (fl_constants; unused by the other laws).
template <class T, class P>
GTS_ALWAYS_INLINE T controller_torque(const LoopState<T>& X, const T& r, const PlantParamsT<P>& p,
                                      const ControllerSpec& spec, const ControllerParamsT<T>& c,
                                      const FlConstants<T>& f, bool* singular) {
  const PlantState<T> x = X.template head<4>();
  switch (spec.type) {
    case ControllerType::fl:
    case ControllerType::fl_printed:
      return fl_torque(x, r, p, f, c.k, c.k_g,
                       spec.type == ControllerType::fl ? FlVariant::derived : FlVariant::printed,
                       singular);
    case ControllerType::pd:
      return c.kp * (r - x[0]) - c.kd * x[1];
    case ControllerType::pd_observer:
      return c.kp * (r - x[0]) - c.kd * x[1] + c.ks * X[5];
    case ControllerType::open_loop:
      return T(0.0);
  }
  return T(0.0);
}

// The same, the invariants formed on the spot (callers that evaluate the law once).
template <class T, class P>
GTS_ALWAYS_INLINE T controller_torque(const LoopState<T>& X, const T& r, const PlantParamsT<P>& p,
                                      const ControllerSpec& spec, const ControllerParamsT<T>& c,
                                      bool* singular) {
  return controller_torque(
      X, r, p, spec, c, spec.is_fl() ? fl_constants<T>(p, c.rho, spec.iota_min) : FlConstants<T>{},
      singular);
}

template <class T>
GTS_ALWAYS_INLINE T saturate(const T& tau, double limit) {
  if (tau > T(limit)) return T(limit);
  if (tau < T(-limit)) return T(-limit);
  return tau;
}

// Closed-loop derivative for applied torque `tau` and transmission torque D.
template <class T, class P>
GTS_ALWAYS_INLINE LoopState<T> closed_loop_rhs_given(const LoopState<T>& X, const T& tau,
                                                     const T& D, const PlantParamsT<P>& p,
                                                     const ControllerSpec& spec) {
  LoopState<T> dX;
  const PlantState<T> x = X.template head<4>();
  dX.template head<4>() = plant_rhs_given_torque(x, tau, D, p);
  if (spec.has_observer()) {
    const Eigen::Matrix<T, 2, 1> o = X.template tail<2>();
    dX.template tail<2>() = brandenburg_observer_rhs(o, x, tau, p, spec.ko);
  } else {
    dX[4] = T(0.0);
    dX[5] = T(0.0);
  }
  return dX;
}

// Continuous-time closed loop with the plant's own deadzone (hard (2) or smooth (3)).
template <class T, class P>
LoopState<T> closed_loop_rhs(const LoopState<T>& X, const T& r, const PlantParamsT<P>& p,
                             const PlantModel& pm, const ControllerSpec& spec,
                             const ControllerParamsT<T>& c, bool* singular) {
  const T tau = saturate(controller_torque(X, r, p, spec, c, singular), spec.torque_limit);
  const T theta = X[2] - p.N0 * X[0];
  return closed_loop_rhs_given(X, tau, transmission_torque(theta, p, pm), p, spec);
}

}  // namespace gts
