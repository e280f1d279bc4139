#include "tune/tune_outcome.hpp"

#include <algorithm>
#include <cmath>

#include "model/parallel.hpp"

namespace gts {

namespace {

// First scenario, thinned to about 1000 samples (the files are for the plot; report.json
// has the metrics).
void first_scenario_responses(const TuneProblem& p, TuneOutcome& o) {
  const Scenario& s = p.scenarios.front();
  SimulationProblem pt = scenario_problem(p, s, o.result.best.design),
                    pbase = scenario_problem(p, s, o.result.baseline.design);
  const double dt = std::max(pt.integrator.output_dt, p.t_final / 1000.0);
  pt.integrator.output_dt = pbase.integrator.output_dt = dt;
  o.tuned_response = simulate(pt).traj;
  o.baseline_response = simulate(pbase).traj;
}

// |r − y| of one design in scenario `s` at t_k = k·t_final/1000, k = 0..1000.
std::vector<double> error_curve(const TuneProblem& p, const Scenario& s, const Design& d) {
  SimulationProblem pb = scenario_problem(p, s, d);
  pb.integrator.output_dt = p.t_final / 1000.0;
  const SimulationResult res = simulate(pb);
  std::vector<double> e;
  for (size_t k = 0; k < 1001; ++k)
    e.push_back(k < res.traj.t.size() ? std::abs(p.reference - res.traj.x[k][0]) : NAN);
  return e;
}

// The curves of every scenario (curves[i], computed before) and their worst case at each time.
void scenario_error_curves(const TuneProblem& p, std::vector<ScenarioErrorCurves> curves,
                           TuneOutcome& o) {
  if (p.scenarios.size() < 2) return;
  for (size_t k = 0; k < 1001; ++k) o.error_times.push_back(double(k) * p.t_final / 1000.0);
  o.worst_tuned.assign(1001, 0.0);
  o.worst_baseline.assign(1001, 0.0);
  for (ScenarioErrorCurves& c : curves) {
    // The worst case over the scenarios at each time: what the acceptance compares.
    for (size_t k = 0; k < 1001; ++k) {
      o.worst_tuned[k] = std::max(o.worst_tuned[k], c.tuned[k]);
      o.worst_baseline[k] = std::max(o.worst_baseline[k], c.baseline[k]);
    }
    o.scenario_errors.push_back(std::move(c));
  }
}

}  // namespace

Theorem4Bound design_bound(const TuneProblem& p, const Design& d) {
  return evaluate_bound(p.plant, design_controller(p, d), p.scenarios.front().x0,
                        std::abs(p.reference));
}

TuneOutcome tune_outcome(const TuneProblem& p, TuneResult r) {
  TuneOutcome o;
  o.result = std::move(r);
  // The long rest check, the first scenario's responses and every scenario's error curves
  // side by side (model/parallel.hpp), each into its own slot; the worst case after.
  const size_t n = p.scenarios.size() < 2 ? 0 : p.scenarios.size();
  std::vector<ScenarioErrorCurves> curves(n);
  parallel_for(2 + n, [&](size_t j) {
    if (j == 0) {
      o.rest = rest_check(p, p.scenarios.front(), o.result.best.design, 100.0 * p.t_final);
    } else if (j == 1) {
      first_scenario_responses(p, o);
    } else {
      const Scenario& s = p.scenarios[j - 2];
      curves[j - 2] = {s.name, error_curve(p, s, o.result.best.design),
                       error_curve(p, s, o.result.baseline.design)};
    }
  });
  o.tuned_bound = design_bound(p, o.result.best.design);
  o.baseline_bound = design_bound(p, o.result.baseline.design);
  scenario_error_curves(p, std::move(curves), o);
  return o;
}

ParetoOutcome pareto_outcome(const TuneProblem& p, ParetoResult r) {
  ParetoOutcome o;
  o.result = std::move(r);
  for (const ParetoPoint& q : o.result.points)
    o.point_bounds.push_back(design_bound(p, q.result.best.design));
  return o;
}

}  // namespace gts
