#include "analysis/simulation_run.hpp"

#include <chrono>

namespace gts {

SimulationRun run_simulation(const SimulationProblem& pb, const MetricsOptions& mo) {
  SimulationRun run;
  const auto t0 = std::chrono::steady_clock::now();
  run.result = simulate(pb);
  run.metrics = compute_metrics(pb, run.result, mo);
  run.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.rest = rest_stability(pb);
  return run;
}

}  // namespace gts
