#pragma once
// Evaluation of one design on every scenario of a tuning problem with the adaptive
// simulator (DOPRI5 on the hard plant, events at θ = α_r and θ = -α_l) and the metrics of
// analysis/metrics.hpp — exactly what `gts simulate` computes for the same problem — plus
// the rest analysis of analysis/rest_analysis.hpp. Metrics are taken in their worst case over
// the scenarios; constraint functions are scaled so that g ≤ 0 means "met".
#include <array>
#include <string>
#include <vector>

#include "analysis/metrics.hpp"
#include "sim/simulate.hpp"
#include "tune/tune_problem.hpp"

namespace gts {

struct ScenarioEvaluation {
  std::string name;
  Metrics metrics;               // compute_metrics of the simulated run
  double ss_error_grid = 0.0;    // max |e(θ_j)| on the θ grid used by the solvers   [rad]
  double rest_decay_rate = 0.0;  // min over the θ grid of σ(θ)                       [1/s]
  double routh_d = 0.0;  // min over θ of the Routh margin d - 2σ_min (σ_min of the constraint)
  double routh_q = 0.0;  // min over θ of σ_min² - dσ_min + q
  double settle_excess = 0.0;       // max |y - r| - band over t ≥ settling limit          [rad]
  double tail_motion = 0.0;         // max |y(t) - y(t_final)| over the tail window          [rad]
  double contact_decay_rate = 0.0;  // min over the θ grid (analysis/contact_stability.hpp)    [1/s]
  double window_error = 0.0;  // max |r - y| over error_window(p), exact (dense output)   [rad]
  double error_at = 0.0;      // |r - y(error_time)|                                     [rad]
  double time_to_rest = 0.0;  // last time |y - y(t_final)| > rest_tol (2 t_final: moving) [s]
};

struct DesignEvaluation {
  Design design;
  Status status = Status::ok;  // first non-ok status of a scenario (singular law, ...)
  std::string message;
  std::vector<ScenarioEvaluation> scenarios;
  std::array<double, kNumTuneMetrics> worst{};  // worst case of each metric over scenarios
  bool settled = true;                          // every scenario settles within the horizon
  double objective = 0.0;                       // Σ w_j worst_j
  std::vector<double> g;        // scaled constraint functions (≤ 0: met), one per constraint
                                // (two for rest_decay_rate)
  std::vector<double> margins;  // per constraint: limit - value (upper) or value - limit, SI
  std::vector<double> constraint_values;  // per constraint: its worst case over the scenarios
                                          // it applies to (Constraint::starts)
  double violation = 0.0;                 // Σ max(0, g) (infinite when the simulation failed)
  bool feasible = false;  // every constraint met within feasibility_tol of its limit
  double metric(TuneMetric m) const { return worst[size_t(m)]; }
};

// The SimulationProblem of scenario `s` for design `d` (what design.yaml reproduces).
SimulationProblem scenario_problem(const TuneProblem& p, const Scenario& s, const Design& d);
// The controller of a design (the problem's law type, ϱ, poles, k, k_g).
ControllerSpec design_controller(const TuneProblem& p, const Design& d);
// The baseline design (the paper's, unless the problem says otherwise).
Design baseline_design(const TuneProblem& p);

// Number of scaled constraint functions of the problem (rest_decay_rate counts twice).
int num_constraint_functions(const TuneProblem& p);

// Which output grid a design's runs are recorded on.
//  * solver: what the solvers need. solver.eval_output_dt when set; otherwise, when no metric of
//    the objective or constraints depends on the grid (iae, overshoot and tail_motion do),
//    none at all: the window, settling, error_at and time-to-rest rows are exact on the
//    per-step polynomials of y, the torque peak on each step's dense output
//    (sim/torque_peak.hpp), impacts on the located events, the rest rows on the θ grid.
//  * output: simulation.output_dt, what gts simulate of design.yaml records (reports).
enum class EvaluationGrid { solver, output };

DesignEvaluation evaluate_design(const TuneProblem& p, const Design& d,
                                 EvaluationGrid grid = EvaluationGrid::solver);

// The output_dt of the solvers' runs (EvaluationGrid::solver): t_final records no grid.
double solver_output_dt(const TuneProblem& p);
// True when a metric of the objective or the constraints is read off the output grid.
bool uses_grid_metric(const TuneProblem& p);

// The value of metric `m` in one scenario (what ev.worst takes the worst case of).
double scenario_metric(const ScenarioEvaluation& se, TuneMetric m, double t_final);

// Fills Constraint::scenario_limits of every vs_baseline constraint from the baseline design's
// metrics per scenario (evaluated once). Idempotent. Throws InputError when the baseline
// cannot be simulated from some start.
void resolve_baseline_limits(TuneProblem& p);

// How far past its limit a constraint still counts as met: solver.feasibility_tol times its
// scale, |limit|, or for contact_decay_rate the scale of its rows, max(limit, 1e-3 1/s) (a
// zero limit: within 1e-6 1/s, a growth time constant of 12 days, is met).
double constraint_tolerance(const TuneProblem& p, const Constraint& c);

// A long run of scenario `s` (horizon `t_final`): does the loop come to rest inside the
// equilibrium set? (A small equilibrium set can be left by a coasting load: the loop then
// hunts, a limit cycle, and the steady-state error is never reached.)
struct RestCheck {
  double t_final = 0.0;  // [s]
  Status status = Status::ok;
  double final_error = 0.0;               // r - y(t_final)                                  [rad]
  double tail_motion = 0.0;               // over the last 30 % of the long run               [rad]
  bool limit_cycle = false;               // analysis/metrics.hpp detector on the long run
  double steady_state_error_worst = 0.0;  // the equilibrium set's bound              [rad]
  bool inside = false;                    // |final_error| ≤ steady_state_error_worst (1e-3 slack)
};
RestCheck rest_check(const TuneProblem& p, const Scenario& s, const Design& d, double t_final);

// log of the objective, or a large finite value when the simulation failed (solvers).
double solver_objective(const DesignEvaluation& e);

}  // namespace gts
