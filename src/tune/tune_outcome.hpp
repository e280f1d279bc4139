#pragma once
// Everything `gts tune` reports, computed before anything is written (report/tune_report.hpp
// only formats it): the tuner's result, the long-horizon rest check of the tuned design, the
// Theorem 4 bound (22) of the tuned and the baseline design, and the responses the plots draw.
#include <string>
#include <vector>

#include "analysis/theorem4_bounds.hpp"
#include "sim/simulate.hpp"
#include "tune/tuner.hpp"

namespace gts {

// |r − y| of the tuned and the baseline design in one scenario at t_k = k·t_final/1000,
// k = 0..1000 (NaN past the end of a run that stopped early).
struct ScenarioErrorCurves {
  std::string name;
  std::vector<double> tuned, baseline;
};

struct TuneOutcome {
  TuneResult result;
  RestCheck rest;  // tuned design, first scenario, over 100 × t_final
  // Theorem 4 (22) on the first scenario's initial state: tuned and baseline design.
  Theorem4Bound tuned_bound, baseline_bound;
  // First scenario, output thinned to about 1000 samples: what tuned.csv, baseline.csv and
  // response.png show.
  Trajectory tuned_response, baseline_response;
  // With two or more scenarios: every scenario's |r − y| and, per sample, the largest over
  // the scenarios (NaN samples ignored): scenarios.csv and scenarios.png.
  std::vector<double> error_times;  // t_k
  std::vector<ScenarioErrorCurves> scenario_errors;
  std::vector<double> worst_tuned, worst_baseline;
};

struct ParetoOutcome {
  ParetoResult result;
  std::vector<Theorem4Bound> point_bounds;  // (22) of each point's design, as result.points
};

// Theorem 4 (22) of design `d` on the first scenario's initial state and |r| of the problem
// (analysis/theorem4_bounds.hpp: the corrected bounds and the bound as printed).
Theorem4Bound design_bound(const TuneProblem& p, const Design& d);

// The checks and responses of a finished tune `r` (simulations of the first scenario, the
// rest check, the bounds; with several scenarios every scenario's error curves).
TuneOutcome tune_outcome(const TuneProblem& p, TuneResult r);
ParetoOutcome pareto_outcome(const TuneProblem& p, ParetoResult r);

}  // namespace gts
