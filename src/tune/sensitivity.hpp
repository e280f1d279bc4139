#pragma once
// Forward sensitivities of a closed-loop run: the fixed-step RK4 of sim/rk4.hpp on the
// closed-loop right-hand side of control/closed_loop_rhs.hpp, templated on the scalar. With
// T = ceres::Jet<double, N> whose derivative parts seed the design variables, every sample
// carries its exact derivative with respect to them (forward-mode sensitivities of the
// discretised flow).
//
// The plant is the HARD deadzone (2) — the plant every metric is about. Its right-hand side
// is continuous and piecewise linear in θ. Plain RK4 on it has a kink wherever a stage
// straddles a break point θ = α_r or -α_l, so its discrete map is only piecewise smooth in
// the design. The runs therefore use sim/rk4_events.hpp (mode-locked RK4, each crossing
// located and the step split there, the crossing time carrying its implicit-function
// derivative): the discrete map is then C¹ in the design at transversal crossings, and the
// Jets give its exact derivative. (`events = false` keeps plain RK4, for comparison. The
// smooth plant (3) would be differentiable everywhere but, under the derived law, is exactly
// the linear loop ż = A_c z + b k_g r: it has neither the backlash transients nor the
// steady-state error that the tuning is about.)
//
// The law runs on its own model `law` of the plant (the nominal one) and the plant on
// `plant` (a scenario, possibly worn): closed_loop_rhs with the two parameter sets split.
#include <cmath>
#include <vector>

#include "control/closed_loop_rhs.hpp"
#include "model/scalar.hpp"
#include "sim/rk4.hpp"
#include "sim/rk4_events.hpp"

namespace gts {

template <class T>
struct SampledRun {
  std::vector<double> t;         // sample times: every `sample_every` steps and t_final [s]
  std::vector<T> y, theta, tau;  // θ_l, θ = θ_m - N0 θ_l (plant's N0), τ at the samples
  bool singular = false;         // the law could not be evaluated somewhere
  bool finite = true;            // the state stayed finite
};

// The closed-loop right-hand side with the law on `law` and the plant on `plant`. Flattened:
// with ceres::Jet the many small Eigen operations must be inlined into one body, or the
// calls cost more than the arithmetic (measured 6x on Jet<double, 6>).
template <class T>
__attribute__((flatten)) void loop_rhs_flat(const LoopState<T>& X, const T& r,
                                            const PlantParams& plant, const PlantParams& law,
                                            const ControllerSpec& spec,
                                            const ControllerParamsT<T>& c, bool* singular,
                                            LoopState<T>& dX) {
  const T tau = controller_torque(X, r, law, spec, c, singular);
  const T theta = X[2] - plant.N0 * X[0];
  dX = closed_loop_rhs_given(X, tau, dead_hard(theta, plant), plant, spec);
}

// One RK4 step of the loop, flattened likewise (the stage combinations are Jet vectors).
template <class T>
__attribute__((flatten)) void loop_rk4_step(LoopState<T>& X, double t, double h, const T& r,
                                            const PlantParams& plant, const PlantParams& law,
                                            const ControllerSpec& spec,
                                            const ControllerParamsT<T>& c, bool* singular) {
  auto f = [&](double, const LoopState<T>& Y, LoopState<T>& dY) {
    loop_rhs_flat(Y, r, plant, law, spec, c, singular, dY);
  };
  rk4_step<T, 6>(f, t, X, h);
}

// The loop as a mode-locked system for sim/rk4_events.hpp: the hard deadzone's piece is
// frozen over each (sub)step and the crossings of θ = α_r, θ = -α_l are located, so the
// discrete map is C¹ in the design where plain RK4 on (2) has a kink each time a stage
// straddles a break point.
template <class T>
struct LoopEventSystem {
  const PlantParams& plant;
  const PlantParams& law;
  const ControllerSpec& spec;
  const ControllerParamsT<T>& c;
  T r;
  bool* singular;
  __attribute__((flatten)) void rhs(const T&, const LoopState<T>& X, Contact mode,
                                    LoopState<T>& dX) const {
    const T tau = controller_torque(X, r, law, spec, c, singular);
    const T th = X[2] - plant.N0 * X[0];
    dX = closed_loop_rhs_given(X, tau, dead_piece(th, plant, mode), plant, spec);
  }
  T theta(const LoopState<T>& X) const { return X[2] - plant.N0 * X[0]; }
  T alpha_l() const { return T(plant.alpha_l); }
  T alpha_r() const { return T(plant.alpha_r); }
};

// Simulates from x0 with step h for n = round(t_final/h) steps, recording a sample at step 0,
// every `sample_every` steps and at the last step. `run`'s vectors are reused (no allocation
// once they have grown).
template <class T>
void simulate_sampled(const PlantParams& plant, const PlantParams& law, const ControllerSpec& spec,
                      const ControllerParamsT<T>& c, const PlantState<double>& x0, double r,
                      double t_final, double h, long sample_every, SampledRun<T>& run,
                      bool events = true) {
  const long n = std::max(1L, long(std::llround(t_final / h)));
  const T rT(r);
  bool singular = false;
  auto torque = [&](const LoopState<T>& X) {
    return controller_torque(X, rT, law, spec, c, &singular);
  };
  LoopState<T> X;
  for (int i = 0; i < 4; ++i) X[i] = T(x0[i]);
  X[4] = T(x0[3]);
  X[5] = T(0.0);
  run.t.clear();
  run.y.clear();
  run.theta.clear();
  run.tau.clear();
  const size_t ns = size_t(n / std::max(1L, sample_every)) + 2;
  run.t.reserve(ns);
  run.y.reserve(ns);
  run.theta.reserve(ns);
  run.tau.reserve(ns);
  auto record = [&](double t) {
    run.t.push_back(t);
    run.y.push_back(X[0]);
    run.theta.push_back(X[2] - plant.N0 * X[0]);
    run.tau.push_back(torque(X));
  };
  record(0.0);
  run.finite = true;
  const LoopEventSystem<T> sys{plant, law, spec, c, rT, &singular};
  Contact mode = initial_contact<T, 6>(sys, X);
  const EventStepOptions eo;
  for (long i = 1; i <= n; ++i) {
    if (events)
      rk4_events_step<T, 6>(sys, double(i - 1) * h, X, h, mode, eo, nullptr);
    else
      loop_rk4_step(X, double(i - 1) * h, h, rT, plant, law, spec, c, &singular);
    if (singular) break;
    if (i % sample_every == 0 || i == n) {
      if (!std::isfinite(value_of(X[0])) || !std::isfinite(value_of(X[2])) ||
          !std::isfinite(value_of(X[3]))) {
        run.finite = false;
        break;
      }
      record(double(i) * h);
    }
  }
  run.singular = singular;
}

// Number of samples simulate_sampled records over a full run.
inline long sample_count(double t_final, double h, long sample_every) {
  const long n = std::max(1L, long(std::llround(t_final / h)));
  return 1 + n / sample_every + (n % sample_every != 0 ? 1 : 0);
}

}  // namespace gts
