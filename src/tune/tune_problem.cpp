#include "tune/tune_problem.hpp"

#include <cmath>
#include <sstream>

#include "model/errors.hpp"

namespace gts::tune {

const char* to_string(TuneMetric m) {
  switch (m) {
    case TuneMetric::steady_state_error_worst: return "steady_state_error_worst";
    case TuneMetric::final_error: return "final_error";
    case TuneMetric::torque_peak: return "torque_peak";
    case TuneMetric::settling_time: return "settling_time";
    case TuneMetric::overshoot: return "overshoot";
    case TuneMetric::iae: return "iae";
    case TuneMetric::impacts: return "impacts";
    case TuneMetric::rest_decay_rate: return "rest_decay_rate";
    case TuneMetric::tail_motion: return "tail_motion";
    case TuneMetric::contact_decay_rate: return "contact_decay_rate";
  }
  return "?";
}

std::optional<TuneMetric> tune_metric_from_string(const std::string& s) {
  for (int i = 0; i < kNumTuneMetrics; ++i)
    if (s == to_string(TuneMetric(i))) return TuneMetric(i);
  return std::nullopt;
}

bool larger_is_better(TuneMetric m) {
  return m == TuneMetric::rest_decay_rate || m == TuneMetric::contact_decay_rate;
}

const char* to_string(SolverKind s) { return s == SolverKind::nlopt ? "nlopt" : "ipopt"; }

void validate(const TuneProblem& p, const std::string& where) {
  auto fail = [&](const std::string& msg) { throw InputError(where + ": " + msg); };
  if (p.scenarios.empty()) fail("scenarios: at least one scenario is needed");
  if (p.objective.empty()) fail("objective: at least one term is needed");
  if (!(p.t_final > 0)) fail("simulation.t_final must be > 0 s");
  if (!(p.settling_band > 0)) fail("settling_band must be > 0 rad");
  if (!std::isfinite(p.reference)) fail("reference.value must be finite");
  if (!(p.tail_window > 0) || p.tail_window > p.t_final)
    fail("tail_window must be in (0, simulation.t_final] s");
  if (!(p.contact_lo > 0) || !(p.contact_hi > p.contact_lo) || !std::isfinite(p.contact_hi))
    fail("contact_stiffness: need 0 < lo < hi (fractions of max(k_l, k_r))");
  const bool ipopt = p.solver.solver == SolverKind::ipopt;
  for (const auto& t : p.objective) {
    if (!(t.weight > 0) || !std::isfinite(t.weight))
      fail(std::string("objective.") + to_string(t.metric) + ": weight must be > 0");
    if (t.metric == TuneMetric::settling_time || t.metric == TuneMetric::impacts ||
        larger_is_better(t.metric))
      fail(std::string("objective.") + to_string(t.metric) +
           ": not available as an objective (use it as a constraint); objectives: "
           "steady_state_error_worst, final_error, torque_peak, overshoot, iae");
  }
  for (const auto& c : p.constraints) {
    const std::string key = std::string("constraints.") + to_string(c.metric);
    if (!std::isfinite(c.limit)) fail(key + ": limit must be finite");
    if (c.upper == larger_is_better(c.metric))
      fail(key + (c.upper ? ": only a lower limit (min) makes sense" : ": only an upper limit (max) makes sense"));
    if (larger_is_better(c.metric) ? c.limit < 0 : !(c.limit > 0))
      fail(key + ": limit must be > 0 (rest_decay_rate, contact_decay_rate: ≥ 0)");
    if (ipopt && c.metric == TuneMetric::impacts)
      fail(key + ": the impact count is not differentiable; use solver nlopt");
    if (c.metric == TuneMetric::settling_time && c.limit > p.t_final)
      fail(key + ": limit beyond the horizon simulation.t_final");
  }
  const SolverOptions& s = p.solver;
  if (!(s.feasibility_tol >= 0 && s.feasibility_tol < 0.5)) fail("solver.feasibility_tol must be in [0, 0.5)");
  if (s.theta_grid < 2) fail("solver.theta_grid must be ≥ 2");
  if (s.global_max_evals < 0 || s.local_max_evals < 1) fail("solver: evaluation budgets must be ≥ 1");
  if (s.multistart < 1) fail("solver.multistart must be ≥ 1");
  if (s.max_iter < 1) fail("solver.max_iter must be ≥ 1");
  if (!(s.rk4_dt > 0) || !(s.sample_dt >= s.rk4_dt))
    fail("solver.rk4_dt must be > 0 s and solver.sample_dt ≥ rk4_dt");
  if (p.pareto.enabled) {
    if (p.pareto.levels < 2) fail("pareto.levels must be ≥ 2");
    if ((p.pareto.torque_min && !(*p.pareto.torque_min > 0)) ||
        (p.pareto.torque_max && !(*p.pareto.torque_max > 0)) ||
        (p.pareto.torque_min && p.pareto.torque_max && !(*p.pareto.torque_max > *p.pareto.torque_min)))
      fail("pareto: need 0 < torque_min < torque_max");
  }
  if (p.design.variables().empty()) fail("design: no design variables");
  if (p.initial_values && p.initial_values->size() != p.design.variables().size())
    fail("design.initial: one value per design variable needed");
}

}  // namespace gts::tune
