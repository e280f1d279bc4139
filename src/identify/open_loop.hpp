#pragma once
// The open-loop plant (14) driven by a logged torque: the one dynamics path of
// identification, templated on the scalar (double for simulation and checks, ceres::Jet
// for the Jacobians of the multiple-shooting problem).
//
// Between two log samples t_k < t_{k+1} the logged torque u is the piece of
// input_interpolation.hpp (zoh, linear or cubic in the local time); the model is driven by
// τ = K_t·u + tau_bias (issue 16; exactly u at the defaults K_t = 1, tau_bias = 0), and the state
// is advanced by `n_sub` classical RK4 steps (sim/rk4.hpp) of equal size (t_{k+1} − t_k)/n_sub. The
// transmission torque is the hard deadzone (2) or the smooth model T_s (3) with soft degree ϱ
// (PlantModel).
#include <cmath>

#include "identify/input_interpolation.hpp"
#include "model/plant.hpp"
#include "sim/rk4.hpp"
#include "sim/rk4_events.hpp"

namespace gts {

// The torque applied to the model for the logged torque u: K_t·u + tau_bias.
template <class T, class P>
GTS_ALWAYS_INLINE T applied_torque(const T& u, const PlantParamsT<P>& p) {
  return p.K_t * u + p.tau_bias;
}

template <class T, class P>
struct OpenLoopRhs {
  const PlantParamsT<P>& p;
  const PlantModel& model;
  TorquePiece tau_s;  // the torque in the interval's local time  [N·m]
  GTS_ALWAYS_INLINE void operator()(double s, const PlantState<T>& x, PlantState<T>& dx) const {
    const T tau = applied_torque(T(tau_s.at(s)), p);
    dx = plant_rhs(x, tau, p, model);
  }
};

// Advances x over one log interval of length h (local time s ∈ [0, h]).
template <class T, class P>
GTS_FLATTEN void advance_interval(PlantState<T>& x, const PlantParamsT<P>& p,
                                  const PlantModel& model, const TorquePiece& tau, double h,
                                  int n_sub) {
  const OpenLoopRhs<T, P> f{p, model, tau};
  const double hs = h / double(n_sub);
  for (int j = 0; j < n_sub; ++j) rk4_step<T, 4>(f, double(j) * hs, x, hs);
}

// The same plant with the piece of the hard deadzone (2) locked to a contact mode: the system
// of sim/rk4_events.hpp (time in T, so the torque ramp carries ds/dp after a crossing).
template <class T, class P>
struct OpenLoopLockedRhs {
  const PlantParamsT<P>& p;
  TorquePiece tau_s;
  GTS_ALWAYS_INLINE void rhs(const T& s, const PlantState<T>& x, Contact mode,
                             PlantState<T>& dx) const {
    const T tau = applied_torque(tau_s.at(s), p);
    dx = plant_rhs_given_torque(x, tau, dead_piece(theta(x), p, mode), p);
  }
  T theta(const PlantState<T>& x) const { return x[2] - p.N0 * x[0]; }
  T alpha_l() const { return T(p.alpha_l); }
  T alpha_r() const { return T(p.alpha_r); }
};

// Advances x over one log interval with the hard deadzone (2), `n_sub` mode-locked RK4
// steps with the contact switches located (sim/rk4_events.hpp); `mode` is the hybrid state
// (the contact mode at the interval start, updated to the one at its end).
template <class T, class P>
void advance_interval_events(PlantState<T>& x, Contact& mode, const PlantParamsT<P>& p,
                             const TorquePiece& tau, double h, int n_sub,
                             EventStepStats* stats = nullptr) {
  const OpenLoopLockedRhs<T, P> f{p, tau};
  const double hs = h / double(n_sub);
  const EventStepOptions o;
  for (int j = 0; j < n_sub; ++j) rk4_events_step<T, 4>(f, double(j) * hs, x, hs, mode, o, stats);
}

// Step-size rule for the sub-steps: the fastest mode of the linearised plant in contact,
// ω_max² = max(k_l, k_r)·(1/J_m + N0²/J_l), plus the friction rates c_m/J_m, c_l/J_l, must
// satisfy ω_max·h_sub ≤ `omega_h_max` (default 0.25: RK4's phase error per step is then
// below (ωh)⁴/120 ≈ 3e-5 and the amplitude error below 1e-6, far inside RK4's stability
// interval |ωh| < 2.83). Returns the number of sub-steps for a log interval h.
inline int rk4_substeps(double k_max, double J_m, double J_l, double N0, double c_m, double c_l,
                        double h, double omega_h_max = 0.25) {
  const double w2 = k_max * (1.0 / J_m + N0 * N0 / J_l);
  const double rate = std::sqrt(w2) + c_m / J_m + c_l / J_l;
  const double n = std::ceil(rate * h / omega_h_max);
  return n < 1 ? 1 : (n > 1000 ? 1000 : int(n));
}

// The same for plant p with rigidity k_max, adding the rate of the regularised Coulomb
// friction near ω = 0 (plant.hpp), T_cm/(ω_c J_m) + T_cl/(ω_c J_l), as a friction rate.
inline int rk4_substeps_for(const PlantParams& p, double k_max, double h,
                            double omega_h_max = 0.25) {
  const double c_m = p.c_m + p.T_cm / p.coulomb_speed;
  const double c_l = p.c_l + p.T_cl / p.coulomb_speed;
  return rk4_substeps(k_max, p.J_m, p.J_l, p.N0, c_m, c_l, h, omega_h_max);
}

}  // namespace gts
