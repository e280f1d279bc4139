#pragma once
// One simulation of the closed loop: problem in, recorded trajectory and status out.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "control/closed_loop_rhs.hpp"
#include "sim/integrator_options.hpp"
#include "sim/load_segment.hpp"
#include "sim/reference.hpp"

namespace gts {

enum class IntegrationMethod {
  dopri5,  // adaptive, mode-locked, events at θ = α_r and θ = -α_l (default); switches to
           // RODAS4 while stiff unless integrator.stiff_switching is off (method: dopri5)
  rk4,     // fixed step `rk4_dt` (templated path, for AD comparisons)
};

struct SimulationProblem {
  PlantParams plant;
  PlantModel plant_model;  // hard (true plant) or smooth (design model)
  // Plant parameters the controller's law is computed with (its model of the plant).
  // Unset: the law knows the plant exactly. Set: model mismatch, e.g. a law designed on
  // the nominal plant running on a worn one (robust tuning, src/tune).
  std::optional<PlantParams> law_plant;
  ControllerSpec controller;
  Reference reference;
  PlantState<double> x0{2.0, 0.5, 10.0, 1.0};  // [θ_l, ω_l, θ_m, ω_m] (paper, Sec. IV)
  double t_final = 10.0;                       // horizon [s]
  IntegratorOptions integrator;
  IntegrationMethod method = IntegrationMethod::dopri5;
  double rk4_dt = 1e-4;  // RK4 step [s]
};

// A located change of contact (deadzone mode switch).
struct ContactEvent {
  double t;          // [s]
  int from, to;      // Contact values (-1 left, 0 gap, 1 right)
  double theta_dot;  // relative speed θ̇ at the switch [rad/s]
};

// Recording convention (both integrators): the recorded inputs are right-continuous.
// At a time where the input jumps, the sample holds the value that applies from then on:
//  * sampled controller (controller.sample_time = T_s > 0, zero-order hold): at a sample
//    instant t_k = k·T_s, tau = law(x(t_k), r(t_k)), the torque held on [t_k, t_{k+1});
//    between samples tau is that held value. A log of such a run is therefore reproduced
//    exactly by identification's `input_hold: zoh` (src/identify/open_loop.hpp).
//  * reference edge t_e (step, square wave): ref = r(t_e) (the new level) and tau is the
//    law evaluated with it.
//  * the last row, t_final: nothing is applied after it, so it holds what is in force up
//    to the end, r(t_final⁻) and the torque held on [t_{N-1}, t_final) (a sample instant or
//    an edge falling on t_final is not taken).
// torque_peak_all_steps (and the torque_peak metric) is the max of |tau| over these
// samples, the integrator's step ends and (DOPRI5) the extremum of τ inside each step on its
// dense output (sim/torque_peak.hpp), with the same convention: it does not depend on the grid.
struct Trajectory {
  std::vector<double> t, ref, tau;  // samples on the output grid
  std::vector<LoopState<double>> x;
  std::vector<ContactEvent> events;
  // θ_l over every accepted step as a polynomial (sim/load_segment.hpp): the exact
  // finite-time metrics (window errors, settling, time to rest) need no output grid.
  std::vector<LoadSegment> y_segments;
  bool has_observer = false;
  double torque_peak_all_steps = 0.0;  // max |τ| over samples, step ends, in-step extrema
  double theta(size_t i, double N0) const { return x[i][2] - N0 * x[i][0]; }
};

struct SimulationResult {
  Trajectory traj;
  IntegratorStats stats;
};

// The problem-file name of the integration method: "rk4", "auto" (DOPRI5 with stiffness
// switching to RODAS4, the default) or "dopri5" (explicit only).
inline const char* integration_method_name(const SimulationProblem& pb) {
  if (pb.method == IntegrationMethod::rk4) return "rk4";
  return pb.integrator.stiff_switching ? "auto" : "dopri5";
}

// The parameters the controller's law uses: law_plant when set, else plant.
inline const PlantParams& law_params(const SimulationProblem& pb) {
  return pb.law_plant ? *pb.law_plant : pb.plant;
}

// Initial loop state for the problem (observer starts at ω̂_m = ω_m(0), T̂ = 0).
LoopState<double> initial_loop_state(const SimulationProblem& pb);

SimulationResult simulate(const SimulationProblem& pb);

}  // namespace gts
