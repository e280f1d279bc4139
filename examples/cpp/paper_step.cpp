// The paper's step (Figs 2–4: Table I plant, derived FL law (17) with poles −3 ×4, ϱ = 20,
// r = 2 rad, x0 = (2, 0.5, 10, 1), 10 s on the true, non-smooth plant) through gts's C++ API:
// SimulationProblem's defaults are that case. Prints the number of steps, y(10) and the
// torque peak.
#include <cstdio>
#include <gts/analysis/metrics.hpp>
#include <gts/sim/simulate.hpp>

int main() {
  gts::SimulationProblem pb;  // the paper's step (sim/simulate.hpp)
  const gts::SimulationResult r = gts::simulate(pb);
  if (r.stats.status != gts::Status::ok) {
    std::fprintf(stderr, "paper_step: %s\n", gts::to_string(r.stats.status));
    return 3;
  }
  const gts::Metrics m = gts::compute_metrics(pb, r, gts::MetricsOptions{});
  std::printf("steps %ld\ny(10) %.9f\ntorque_peak %.6g\n", r.stats.steps_accepted,
              r.traj.x.back()[0], m.torque_peak);
  return 0;
}
