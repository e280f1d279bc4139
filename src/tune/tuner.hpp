#pragma once
// `gts tune` as a library call: one tuning run (run_tune) and the ε-constraint Pareto
// sweep on the torque peak (run_pareto). The CLI (cli/cmd_tune.cpp) only parses, calls
// these; tune/tune_outcome.hpp adds the checks the report shows and report/tune_report.hpp
// writes the files.
//
// Status of a run:
//   interrupted    the interrupt flag was raised (SIGINT); the best design so far is kept
//   infeasible     no evaluated design met every constraint; the least-violating one is kept
//   not_converged  a feasible design was found but the solver stopped on its budget
//   ok             a feasible design and a converged solver
#include <optional>
#include <vector>

#include "tune/solver_common.hpp"

namespace gts {

struct TuneResult {
  Status status = Status::ok;
  std::string message;
  SolverOutcome solver;
  DesignEvaluation best;      // best feasible design, or the least-violating one
  DesignEvaluation baseline;  // the paper's design (or the problem's baseline) on the same spec
  double wall_time = 0.0;     // [s]
};

// What every caller (gts tune, the Python module) does to a parsed problem before run_tune or
// run_pareto: checks the solver options (check_solver_options), then fills the vs_baseline
// limits (resolve_baseline_limits, the baseline's metrics per start). What Ipopt cannot take
// (the impact count, per-start and vs_baseline limits) the parser refuses
// (tune/tune_problem.cpp validate). Throws InputError.
void prepare_tune_problem(TuneProblem& p);

// `start`: optional starting values (all variables); used for warm starts.
TuneResult run_tune(const TuneProblem& p, const SolverControl& control,
                    const std::vector<double>* start = nullptr);

struct ParetoPoint {
  double torque_limit = 0.0;  // ε of this point [N·m]
  TuneResult result;
  bool dominated = false;  // dropped from the front (or a duplicate of a kept point)
};

struct ParetoResult {
  Status status = Status::ok;       // interrupted, or ok when at least one point is feasible
  std::vector<ParetoPoint> points;  // in increasing torque limit
  // The payoff table: the least torque peak meeting the other constraints (the front's
  // left end) and the optimum of the objective without a torque limit (its right end).
  TuneResult min_torque, min_objective;
  double torque_lo = 0.0, torque_hi = 0.0;  // the range of the levels [N·m]
  long evaluations = 0;                     // all simulations of the sweep
  double wall_time = 0.0;
};

// `n` torque-peak levels from lo to hi (geometric or even spacing), both ends included.
std::vector<double> pareto_levels(double lo, double hi, int n, bool log_spacing);

// The ε-constraint method on the torque peak:
//   1. payoff table: the optimum of the objective under the problem's own torque limit (its
//      spec, which does not bind at the optimum; none: no limit) → torque_hi, its torque
//      peak; then the least torque peak under the other constraints (a global run and a
//      local one from the right end's design, the better) → torque_lo; pareto.torque_min /
//      torque_max override the two ends. When the forward sweep (2) finds a better optimum
//      than the payoff run, or a smaller torque peak than the least-torque run, that design
//      becomes the end and the levels are laid out again (at most 3 passes);
//   2. a forward sweep over the levels from torque_lo up, each warm-started from the
//      previous level's design (local stage only, pareto.local_max_evals), and a backward sweep
//      from torque_hi down, each warm-started from the next level's design;
//   3. each level keeps the best feasible design of the two sweeps and of every smaller
//      level (feasible there too), so the front's objective cannot increase with ε.
// Points not feasible, duplicates or dominated in (torque_peak, objective) are marked
// dominated (and still reported).
ParetoResult run_pareto(const TuneProblem& p, const SolverControl& control);

// Marks the dominated points (and duplicates) of `points` in place.
void mark_dominated(std::vector<ParetoPoint>& points, TuneMetric metric = TuneMetric::torque_peak);

}  // namespace gts
