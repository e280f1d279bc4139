#pragma once
// `gts verify` as a library call: the claim table (claims.hpp) over the problem's plant and
// design, the generic scenario set and the design's own scenarios.
#include <atomic>
#include <functional>
#include <string>

#include "analysis/claims.hpp"

namespace gts {

struct VerifyOptions {
  ScenarioSetOptions set;         // the generic scenario set
  ScenarioSimOptions sim;         // its integration and violation tolerances
  int max_scenarios = 0;          // > 0: a seeded subset of that many scenarios    [-]
  std::uint64_t subset_seed = 1;  // seed of the subset choice
  int design_random_states = 10;  // random initial states of the design's own set  [-]
  int workers = 0;                // threads (0: default_workers(), model/parallel.hpp) [-]
  std::function<void(const std::string&)> log;   // progress lines (stderr in the CLI)
  const std::atomic<bool>* interrupt = nullptr;  // Ctrl-C: stop (report.interrupted)
};

struct VerificationReport {
  bool interrupted = false;  // stopped by VerifyOptions::interrupt: rows incomplete, not reported
  std::vector<ClaimRow> rows;
  std::vector<DataTable> tables;
  ScenarioSetResult scenarios;   // generic set
  ScenarioSetResult design_set;  // the design's own set (first: x0 and the reference)
  Theorem4Bound design_bound;    // evaluate_bound of the design
  int must_hold = 0, must_hold_failed = 0;
  double seconds = 0.0;
  bool passed() const { return must_hold_failed == 0; }
};

// The design's own scenarios: x0 with the reference (when piecewise constant), a step to 2
// and a ±1 square wave of period 10 s, from x0 and `random_states` seeded random states.
std::vector<VerificationScenario> design_scenarios(const VerifyInputs& in, int random_states,
                                                   std::uint64_t seed);

// A seeded subset of `n` scenarios (all when n ≤ 0 or n ≥ size), in the original order.
std::vector<VerificationScenario> scenario_subset(const std::vector<VerificationScenario>& all,
                                                  int n, std::uint64_t seed);

VerificationReport run_verification(const VerifyInputs& in, const VerifyOptions& o);

}  // namespace gts
