#include "tune/tune_problem.hpp"

#include <cmath>
#include <sstream>

#include "model/errors.hpp"

namespace gts {

const char* to_string(TuneMetric m) {
  switch (m) {
    case TuneMetric::steady_state_error_worst:
      return "steady_state_error_worst";
    case TuneMetric::final_error:
      return "final_error";
    case TuneMetric::torque_peak:
      return "torque_peak";
    case TuneMetric::settling_time:
      return "settling_time";
    case TuneMetric::overshoot:
      return "overshoot";
    case TuneMetric::iae:
      return "iae";
    case TuneMetric::impacts:
      return "impacts";
    case TuneMetric::rest_decay_rate:
      return "rest_decay_rate";
    case TuneMetric::tail_motion:
      return "tail_motion";
    case TuneMetric::contact_decay_rate:
      return "contact_decay_rate";
    case TuneMetric::window_error:
      return "window_error";
    case TuneMetric::error_at:
      return "error_at";
    case TuneMetric::time_to_rest:
      return "time_to_rest";
    case TuneMetric::rest_time_constant:
      return "rest_time_constant";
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

bool smooth_program_lacks(TuneMetric m) {
  return m == TuneMetric::window_error || m == TuneMetric::error_at ||
         m == TuneMetric::time_to_rest || m == TuneMetric::rest_time_constant;
}

bool Constraint::applies_to(const Scenario& s) const {
  if (starts.empty()) return true;
  for (const auto& n : starts)
    if (n == s.start) return true;
  return false;
}

std::array<double, 2> error_window(const TuneProblem& p) {
  if (p.window) return *p.window;
  double ts = 0.0;
  for (const auto& c : p.constraints)
    if (c.metric == TuneMetric::settling_time && c.upper) ts = c.limit;
  return {ts, p.t_final};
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
  // Ipopt, NLopt's gradient-based local stages and its polish run the smooth program.
  const bool smooth =
      ipopt || p.solver.polish.algorithm != "none" || p.solver.local.algorithm.rfind("LD_", 0) == 0;
  for (const auto& t : p.objective) {
    if (!(t.weight > 0) || !std::isfinite(t.weight))
      fail(std::string("objective.") + to_string(t.metric) + ": weight must be > 0");
    if (t.metric == TuneMetric::settling_time || t.metric == TuneMetric::impacts ||
        larger_is_better(t.metric))
      fail(std::string("objective.") + to_string(t.metric) +
           ": not available as an objective (use it as a constraint); objectives: "
           "steady_state_error_worst, final_error, torque_peak, overshoot, iae, window_error, "
           "error_at, "
           "time_to_rest, rest_time_constant");
    if (smooth && smooth_program_lacks(t.metric))
      fail(std::string("objective.") + to_string(t.metric) +
           ": not in the smooth program of Ipopt and NLopt's LD_ stages (tune/smooth_nlp.hpp); use "
           "solver "
           "nlopt with a derivative-free local_algorithm and polish_algorithm: none");
  }
  if (p.window &&
      !((*p.window)[0] >= 0 && (*p.window)[1] > (*p.window)[0] && (*p.window)[1] <= p.t_final))
    fail("window: need 0 <= t_a < t_b <= simulation.t_final");
  if (p.error_time && !(*p.error_time >= 0 && *p.error_time <= p.t_final))
    fail("error_time: must be in [0, simulation.t_final]");
  if (!(p.rest_tol > 0)) fail("rest_tol must be > 0 rad");
  if (!(p.solver.eval_output_dt >= 0)) fail("solver.eval_output_dt must be >= 0 s");
  for (const auto& c : p.constraints) {
    const std::string key = std::string("constraints.") + to_string(c.metric);
    if (smooth && (smooth_program_lacks(c.metric) || !c.starts.empty() || c.vs_baseline > 0))
      fail(key +
           ": not in the smooth program of Ipopt and NLopt's LD_ stages (this metric, starts: or "
           "vs_baseline:); use solver nlopt with a derivative-free local_algorithm and "
           "polish_algorithm: none");
    if (c.vs_baseline < 0 || !std::isfinite(c.vs_baseline)) fail(key + ": vs_baseline must be > 0");
    for (const auto& st : c.starts) {
      bool found = false;
      for (const auto& sc : p.scenarios) found |= sc.start == st;
      if (!found) fail(key + ": starts: no initial state named '" + st + "' (initial_states)");
    }
    if (c.vs_baseline > 0 && !c.upper) fail(key + ": vs_baseline is an upper limit (max) only");
    if (c.vs_baseline > 0) continue;  // the limits come from the baseline design
    if (!std::isfinite(c.limit)) fail(key + ": limit must be finite");
    if (c.upper == larger_is_better(c.metric))
      fail(key + (c.upper ? ": only a lower limit (min) makes sense"
                          : ": only an upper limit (max) makes sense"));
    if (larger_is_better(c.metric) ? c.limit < 0 : !(c.limit > 0))
      fail(key + ": limit must be > 0 (rest_decay_rate, contact_decay_rate: ≥ 0)");
    if (ipopt && c.metric == TuneMetric::impacts)
      fail(key + ": the impact count is not differentiable; use solver nlopt");
    if (c.metric == TuneMetric::settling_time && c.limit > p.t_final)
      fail(key + ": limit beyond the horizon simulation.t_final");
  }
  const SolverOptions& s = p.solver;
  if (!(s.feasibility_tol >= 0 && s.feasibility_tol < 0.5))
    fail("solver.feasibility_tol must be in [0, 0.5)");
  if (s.theta_grid < 2) fail("solver.theta_grid must be ≥ 2");
  if (s.global.max_evals < 0 || s.local.max_evals < 1)
    fail("solver: evaluation budgets must be ≥ 1");
  if (s.ipopt.multistart < 1) fail("solver.multistart must be ≥ 1");
  if (s.ipopt.max_iter < 1) fail("solver.max_iter must be ≥ 1");
  if (!(s.smooth.rk4_dt > 0) || !(s.smooth.sample_dt >= s.smooth.rk4_dt))
    fail("solver.rk4_dt must be > 0 s and solver.sample_dt ≥ rk4_dt");
  if (p.pareto.enabled) {
    if (p.pareto.levels < 2) fail("pareto.levels must be ≥ 2");
    if (ipopt && smooth_program_lacks(p.pareto.metric))
      fail(std::string("pareto.metric ") + to_string(p.pareto.metric) +
           ": not in Ipopt's smooth program; use solver nlopt");
    if ((p.pareto.torque_min && !(*p.pareto.torque_min > 0)) ||
        (p.pareto.torque_max && !(*p.pareto.torque_max > 0)) ||
        (p.pareto.torque_min && p.pareto.torque_max &&
         !(*p.pareto.torque_max > *p.pareto.torque_min)))
      fail("pareto: need 0 < torque_min < torque_max");
  }
  if (p.design.variables().empty()) fail("design: no design variables");
  if (p.initial_values && p.initial_values->size() != p.design.variables().size())
    fail("design.initial: one value per design variable needed");
}

}  // namespace gts
