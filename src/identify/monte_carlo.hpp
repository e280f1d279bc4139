#pragma once
// A Monte Carlo study of an identification: the same fit on logs of one experiment recorded
// with sensor seeds 1..n (gts identify's identify.synthetic.monte_carlo), to compare the
// estimates' spread with their standard errors.
#include <functional>
#include <vector>

#include "identify/identify.hpp"

namespace gts {

struct MonteCarloRun {
  unsigned long seed = 0;
  IdentifyResult result;
};

// Fits log_of_seed(s) for s = 1..seeds with `opt`, the seeds on the cores
// (model/parallel.hpp; results identical to a serial run); log_of_seed must be safe to call
// from several threads. `on_seed` (may be empty) sees every finished fit, one call at a time,
// in the order they finish. Stops when opt.interrupt is raised: a seed cut short is not kept,
// nor any after it.
std::vector<MonteCarloRun> identify_monte_carlo(
    int seeds, const std::function<ExperimentLog(int)>& log_of_seed, const IdentifyOptions& opt,
    const std::function<void(const MonteCarloRun&)>& on_seed);

}  // namespace gts
