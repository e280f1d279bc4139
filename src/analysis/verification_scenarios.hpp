#pragma once
// The scenario set of `gts verify` (claim 7): the derived FL law on the HARD plant over a
// grid of soft degrees, pole sets, plants, initial states and references; each scenario is
// simulated and compared with the corrected Theorem-4 bounds and with (22) as printed.
//
// Per scenario: simulated ‖y‖∞ and ‖y - y_lin‖∞ (y_lin: the exact linear response from the
// same z0, linear_response.hpp), the corrected bounds (deviation, output), (22) as printed,
// the tightness ratios simulated/bound, the measured sup|σ_i(t)| (chain rule, exact) and the
// a-posteriori deviation bound Σ‖H_i‖₁ max_t|σ_i(t)| on the samples. A scenario whose law
// becomes singular or whose integration fails is reported with that status (its samples up
// to the failure are still checked against the bound).
#include <atomic>
#include <complex>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "analysis/theorem4_bounds.hpp"
#include "control/pole_placement.hpp"
#include "sim/simulate.hpp"

namespace gts {

struct VerificationScenario {
  int id = 0;
  std::string plant_name;
  PlantParams plant;
  std::string pole_set;
  std::vector<std::complex<double>> poles;  // informative when the gains come from k directly
  StateFeedbackGains gains;                 // k and k_g of (21) used by the law
  double rho = 1.0;
  std::string x0_name;  // "paper" or "random<i>"
  PlantState<double> x0;
  std::string reference_name;  // "step" or "square"
  Reference reference;
  double t_final = 10.0;  // [s]
};

struct ScenarioSetOptions {
  int n_rho = 17;  // ϱ log-spaced over [rho_min, rho_max]              [-]
  double rho_min = 1.0, rho_max = 1e4;
  int random_states = 2;          // seeded random initial states per combination      [-]
  std::uint64_t seed = 20240611;  // std::mt19937_64 seed of the random initial states
  double t_step = 15.0;           // horizon of the step scenarios                      [s]
  double t_square = 20.0;         // horizon of the square-wave scenarios               [s]
};

// The scenario references: a step to 2 rad and a ±1 rad square wave of period 10 s.
Reference scenario_step_reference();
Reference scenario_square_reference();
// A seeded random initial state: θ_l ∈ U[-1, 3] rad, ω_l ∈ U[-1, 1] rad/s, and the gear
// state θ = θ_m − N0 θ_l ∈ U[-0.05, 0.05] rad, θ̇ ∈ U[-1, 1] rad/s.
PlantState<double> random_initial_state(std::mt19937_64& rng, double N0);

// Plants: Table I ("paper"), equal rigidities ("equal_k"), a 10× wider gap ("wide_gap"),
// 100× stiffer gears ("stiff"). Pole sets: the paper's (-3)^4, distinct real, two complex
// pairs, a lightly damped pair, fast (-8)^4, Butterworth radius 3.
std::vector<VerificationScenario> default_scenario_set(const ScenarioSetOptions& o = {});

struct ScenarioSimOptions {
  double rtol = 1e-9, atol = 1e-11;  // integrator tolerances
  double output_dt = 2e-3;           // sample spacing of y and σ                    [s]
  long max_steps = 400'000;          // step budget (→ max_steps_exceeded)
  double violation_rel = 1e-6;       // simulated > bound (1 + rel) + abs is a violation
  double violation_abs = 1e-8;       //                                               [rad]
  // Set (Ctrl-C): running scenarios stop, no new one starts (status interrupted). May be null.
  const std::atomic<bool>* interrupt = nullptr;
};

struct ScenarioOutcome {
  int id = 0;
  Status status = Status::ok;
  std::string message;
  bool applicable = true;
  double t_reached = 0.0;  // [s]
  long samples = 0;
  double y_inf = 0.0;            // simulated ‖y‖∞                                [rad]
  double deviation_inf = 0.0;    // simulated ‖y - y_lin‖∞                        [rad]
  double y_lin_inf = 0.0;        // ‖y_lin‖∞                                       [rad]
  double bound_deviation = 0.0;  // corrected, a priori                           [rad]
  double bound_output = 0.0;     // corrected, a priori                           [rad]
  double bound_deviation_posterior = 0.0;  // Σ‖H_i‖₁ max_t|σ_i(t)| (measured σ)        [rad]
  double paper_22 = 0.0, paper_22_abs_sigma = 0.0;           // [rad]
  double ratio_deviation = 0.0;                              // deviation_inf / bound_deviation
  double ratio_output = 0.0;                                 // y_inf / bound_output
  bool violates_deviation = false, violates_output = false;  // must never be true
  bool violates_paper_22 = false, violates_paper_22_abs = false;
  std::array<double, 4> sigma_measured_sup{};
  double sigma_measured_norm_sup = 0.0;
  double sigma_mismatch_derived = 0.0, sigma_mismatch_paper = 0.0;  // max ‖σ_meas - σ(θ)‖∞
  double sigma_scale = 0.0;                 // max ‖σ_derived(θ(t))‖∞ over the samples
  double zdot_scale = 0.0;                  // max ‖ż‖∞ over the samples (roundoff scale)
  double torque_peak = 0.0;                 // [N·m]
  double theta_min = 0.0, theta_max = 0.0;  // range of θ visited [rad]
  long steps = 0;
  double seconds = 0.0;  // wall time of simulation + checks              [s]
};

// One scenario against a precomputed bound (bound.applicable must be true to be checked).
ScenarioOutcome run_scenario(const VerificationScenario& sc, const Theorem4Bound& bound,
                             const ScenarioSimOptions& o = {});

// All scenarios on `workers` threads (0: default_workers(), model/parallel.hpp; the outcomes
// do not depend on it); bounds computed once per (plant, ϱ) and per pole set.
// `progress(done, total)` is called from the workers (serialised) after each scenario.
struct ScenarioSetResult {
  std::vector<VerificationScenario> scenarios;
  std::vector<Theorem4Bound> bounds;      // one per scenario
  std::vector<ScenarioOutcome> outcomes;  // one per scenario
  double seconds = 0.0;
};
ScenarioSetResult run_scenario_set(const std::vector<VerificationScenario>& scenarios,
                                   const ScenarioSimOptions& o, int workers,
                                   const std::function<void(int, int)>& progress = {});

}  // namespace gts
