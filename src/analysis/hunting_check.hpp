#pragma once
// Does the loop come to rest? Long runs of a design with a step reference on the hard plant
// from several initial states: the load's motion over the tail of each run tells a loop at
// rest (no motion) from one that hunts, a limit cycle through both flanks (the condition that
// predicts it: contact_decay_rate, analysis/contact_stability.hpp), or one still creeping
// towards its rest point (a slow rest_decay_rate, analysis/rest_analysis.hpp). The evidence behind
// claim 8.6 of `gts verify`; the same check as scripts/tuning_hunting.py for gts tune's designs.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/simulate.hpp"

namespace gts {

struct HuntingStart {
  std::string label;
  PlantState<double> x0;
};

struct HuntingRun {
  HuntingStart start;
  Status status = Status::ok;
  double tail_motion = 0.0;  // max - min of θ_l over the tail window                  [rad]
  double final_error = 0.0;  // r - θ_l(t_final)                                        [rad]
  bool limit_cycle = false;  // analysis/metrics.hpp's detector on the tail: hunting
  bool at_rest = false;      // the run succeeded, tail_motion <= tol and no limit cycle
};

struct HuntingCheckOptions {
  double t_final = 1000.0;  // horizon of each run                                    [s]
  double tail = 100.0;      // window at the end in which the load must not move        [s]
  double tol = 1e-6;        // load motion above this over the tail: not at rest        [rad]
  double output_dt = 0.1;   // sampling of the runs                                     [s]
};

struct HuntingCheck {
  HuntingCheckOptions options;
  std::vector<HuntingRun> runs;
  int not_at_rest() const;   // runs not at rest at t_final (hunting, still creeping, or failed)
  int limit_cycles() const;  // runs in a limit cycle
};

// The starts: the problem's x0; at rest at 0; r - 0.1 and r - 0.01 at rest with the gap
// centred; r + 0.1 moving back (ω_l = -0.5, ω_m = -1); at r with the gear pressed past
// each flank by the gap's width (θ = α_r + g and -α_l - g, g = α_l + α_r); then `random`
// seeded states around r (θ_l ∈ r ± 0.2, ω_l ∈ ±0.5, θ ∈ [-α_l - g, α_r + g], ω_m ∈ ±2).
// For r = 2 on Table I the first six are those of results/tuning/hunting.md.
std::vector<HuntingStart> hunting_starts(const SimulationProblem& pb, int random = 4,
                                         std::uint64_t seed = 1);

// Runs `pb` (a step reference) from each start. The reference must be a step.
HuntingCheck hunting_check(const SimulationProblem& pb, const std::vector<HuntingStart>& starts,
                           const HuntingCheckOptions& o = {});

}  // namespace gts
