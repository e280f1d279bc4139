#pragma once
// `gts simulate` computed: one closed-loop run, its metrics and, for an FL law tracking a
// step, the loop's stability at rest (analysis/rest_stability.hpp). Nothing here writes.
#include <optional>

#include "analysis/metrics.hpp"
#include "analysis/rest_stability.hpp"
#include "sim/simulate.hpp"

namespace gts {

struct SimulationRun {
  SimulationResult result;            // trajectory and integrator statistics
  Metrics metrics;                    // analysis/metrics.hpp
  std::optional<RestStability> rest;  // empty where rest_stability does not apply
  double wall_time = 0.0;             // simulation and metrics [s]
};

SimulationRun run_simulation(const SimulationProblem& pb, const MetricsOptions& mo);

}  // namespace gts
