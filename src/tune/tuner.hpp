#pragma once
// `gts tune` as a library call: one tuning run (run_tune) and the ε-constraint Pareto
// sweep on the torque peak (run_pareto). The CLI (cli/cmd_tune.cpp) only parses, calls
// these and writes files (io/tune_report.hpp).
//
// Status of a run:
//   interrupted    the interrupt flag was raised (SIGINT); the best design so far is kept
//   infeasible     no evaluated design met every constraint; the least-violating one is kept
//   not_converged  a feasible design was found but the solver stopped on its budget
//   ok             a feasible design and a converged solver
#include <optional>
#include <vector>

#include "tune/solver_common.hpp"

namespace gts::tune {

struct TuneResult {
  Status status = Status::ok;
  std::string message;
  SolverOutcome solver;
  DesignEvaluation best;      // best feasible design, or the least-violating one
  DesignEvaluation baseline;  // the paper's design (or the problem's baseline) on the same spec
  double wall_time = 0.0;     // [s]
};

// `start`: optional starting values (all variables); used for warm starts.
TuneResult run_tune(const TuneProblem& p, const SolverControl& control,
                    const std::vector<double>* start = nullptr);

struct ParetoPoint {
  double torque_limit = 0.0;  // ε of this point [N·m]
  TuneResult result;
  bool dominated = false;     // dropped from the front (or a duplicate of a kept point)
};

struct ParetoResult {
  Status status = Status::ok;  // interrupted, or ok when at least one point is feasible
  std::vector<ParetoPoint> points;  // in increasing torque limit
  double wall_time = 0.0;
};

// The torque-peak levels of the sweep (geometric or even spacing between torque_min/max).
std::vector<double> pareto_levels(const ParetoOptions& o);

// Minimises the objective under torque_peak ≤ ε for each level, from the smallest ε up:
// the first level runs the full solver, the next ones start from the previous design (which
// stays feasible as ε grows, so the front's objective cannot increase), local stage only.
// Points not feasible or dominated in (torque_peak, objective) are marked dominated.
ParetoResult run_pareto(const TuneProblem& p, const SolverControl& control);

// Marks the dominated points (and duplicates) of `points` in place.
void mark_dominated(std::vector<ParetoPoint>& points);

}  // namespace gts::tune
