#pragma once
// Metrics of a simulated run. Conventions (documented in README "Metrics"):
//  - y = θ_l; r_f = r(t_final⁻), the last row's ref (sim/simulate.hpp); e = r - y.
//  - final_error = r_f - y(t_final).
//  - step metrics only when r is constant after t = 0: step Δ = r_f - y(0).
//    overshoot [%] = 100·max(0, max sign(Δ)(y - r_f))/|Δ|, and rise time (10 %→90 % of Δ)
//    are null when |Δ| ≤ settling_band (the paper's step starts at y = r);
//    settling_time = last time |y - r_f| > settling_band (absolute band, rad; 0 when never
//    outside, null when still outside at t_final); peak_deviation = max |y - r_f|.
//  - iae = ∫|r - y| dt (trapezoid on the output grid, r(t_i⁻) at each interval's end:
//    exact at reference edges on the grid, whichever side the row records).
//  - torque_peak = max |τ| over output samples, every accepted step end and (DOPRI5) the
//    extremum of τ inside each step on its dense output (sim/torque_peak.hpp): grid-free.
//  - contact_switches = number of gap→flank transitions (gear impacts) whose relative
//    speed θ̇ points into the flank (θ̇ > 0 onto the right flank, < 0 onto the left) with
//    |θ̇| > impact_speed_tol; impact_speed_max = max |θ̇| at those impacts. Transitions
//    below the threshold or with θ̇ of the wrong sign are the integrator grazing the break
//    point while the state rests on it (θ within ~1e-13 rad of α_r, |θ̇| ~ 1e-12 rad/s,
//    seen on the FL loop for ϱ ≥ 2000), not impacts.
//  - finite-time accuracy (constant r only), exact on the per-step polynomials of y
//    (analysis/finite_time_metrics.hpp): window_error = max |r_f - y| over each window
//    [t_a, t_b] of MetricsOptions::windows; error_at = |r_f - y(t)| at each error_times entry
//    (t ≤ t_final); time_to_rest = last time |y - y(t_final)| > rest_tol (0: never; null:
//    still moving at the end). Settling time and peak deviation use the same polynomials.
//  - limit cycle: on the tail (last tail_fraction of the horizon) y - mean(y) must cross
//    zero upwards at least 4 times, with regular spacing (relative std of periods ≤ 0.2), an
//    amplitude above limit_cycle_tol and no decay (last-cycle amplitude ≥ 0.5 of the first).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "analysis/equilibrium.hpp"
#include "sim/simulate.hpp"

namespace gts {

struct MetricsOptions {
  double settling_band = 0.02;    // absolute band around r_f for settling  [rad]
  double tail_fraction = 0.3;     // fraction of the horizon used for limit cycles [-]
  double limit_cycle_tol = 1e-6;  // minimal amplitude of y for a limit cycle [rad]
  double impact_speed_tol =
      1e-8;  // minimal |θ̇| of a gap→flank transition counted as an impact [rad/s]
  std::vector<std::array<double, 2>> windows;  // [t_a, t_b] of window_error                [s]
  std::vector<double> error_times;             // times of error_at                        [s]
  double rest_tol = 1e-6;  // band |y - y(t_final)| of time_to_rest                   [rad]
};

struct WindowError {
  double t_a = 0.0, t_b = 0.0;  // [s]
  double value = 0.0;           // max |r - y| over [t_a, t_b] [rad]
};
struct ErrorAt {
  double t = 0.0;      // [s]
  double value = 0.0;  // |r - y(t)| [rad]
};

struct LimitCycle {
  bool detected = false;
  double period = 0.0;           // [s]
  double amplitude_y = 0.0;      // half peak-to-peak of y on the tail [rad]
  double amplitude_theta = 0.0;  // half peak-to-peak of θ on the tail [rad]
  int cycles = 0;                // full periods seen on the tail
};

struct Metrics {
  Status status = Status::ok;
  std::string message;
  double final_error = 0.0;
  std::optional<double> steady_state_error_worst;  // constant r only
  double theta_worst = 0.0;
  double torque_peak = 0.0;
  std::optional<double> overshoot;      // [%]
  std::optional<double> rise_time;      // [s]
  std::optional<double> settling_time;  // [s]
  double peak_deviation = 0.0;          // [rad]
  double iae = 0.0;                     // [rad·s]
  long contact_switches = 0;
  double impact_speed_max = 0.0;          // [rad/s]
  std::vector<WindowError> window_error;  // constant r only
  std::vector<ErrorAt> error_at;          // constant r only, times within the run
  std::optional<double> time_to_rest;     // [s] constant r, complete runs
  LimitCycle limit_cycle;
};

Metrics compute_metrics(const SimulationProblem& pb, const SimulationResult& res,
                        const MetricsOptions& opt = {});

LimitCycle detect_limit_cycle(const Trajectory& tr, double N0, double tail_fraction, double tol);

}  // namespace gts
