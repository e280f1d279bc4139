#include "tune/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "analysis/contact_stability.hpp"
#include "analysis/finite_time_metrics.hpp"
#include "analysis/rest_analysis.hpp"
#include "model/errors.hpp"
#include "model/parallel.hpp"

namespace gts {

namespace {
constexpr double kFailed = 1e3;  // scaled constraint value of a failed simulation
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

ControllerSpec design_controller(const TuneProblem& p, const Design& d) {
  ControllerSpec base;
  base.type = p.law;
  return controller_for(d, base);
}

SimulationProblem scenario_problem(const TuneProblem& p, const Scenario& s, const Design& d) {
  SimulationProblem pb;
  pb.plant = s.plant;
  pb.law_plant = p.plant;
  pb.plant_model = PlantModel{DeadzoneKind::hard, d.rho};
  pb.controller = design_controller(p, d);
  pb.reference.type = Reference::Type::step;
  pb.reference.value = p.reference;
  pb.reference.initial = p.reference;
  pb.reference.time = 0.0;
  pb.x0 = s.x0;
  pb.t_final = p.t_final;
  pb.integrator = p.integrator;
  return pb;
}

Design baseline_design(const TuneProblem& p) {
  Design d;
  d.rho = p.baseline_rho;
  d.poles = p.baseline_poles;
  const StateFeedbackGains g = place_poles(d.poles, "baseline.poles");
  d.k = g.k;
  d.k_g = g.k_g;
  return d;
}

int num_constraint_functions(const TuneProblem& p) {
  int n = 0;
  for (const auto& c : p.constraints) n += c.metric == TuneMetric::rest_decay_rate ? 2 : 1;
  return n;
}

namespace {

double settling_limit(const TuneProblem& p) {
  for (const auto& c : p.constraints)
    if (c.metric == TuneMetric::settling_time && c.upper) return c.limit;
  return p.t_final;
}
double decay_limit(const TuneProblem& p) {
  for (const auto& c : p.constraints)
    if (c.metric == TuneMetric::rest_decay_rate && !c.upper) return c.limit;
  return 0.0;
}

ScenarioEvaluation evaluate_scenario(const TuneProblem& p, const Scenario& s, const Design& d,
                                     const ControllerParamsT<double>& cp, EvaluationGrid grid,
                                     Status& status, std::string& message) {
  ScenarioEvaluation se;
  se.name = s.name;
  SimulationProblem pb = scenario_problem(p, s, d);
  if (grid == EvaluationGrid::solver) pb.integrator.output_dt = solver_output_dt(p);
  const SimulationResult res = simulate(pb);
  MetricsOptions mo;
  mo.settling_band = p.settling_band;
  const std::array<double, 2> w = error_window(p);
  mo.windows = {w};
  mo.error_times = {p.error_time.value_or(p.t_final)};
  mo.rest_tol = p.rest_tol;
  se.metrics = compute_metrics(pb, res, mo);
  if (res.stats.status != Status::ok && status == Status::ok) {
    status = res.stats.status;
    message = s.name + ": " + (res.stats.message.empty() ? to_string(status) : res.stats.message);
  }
  // Settling constraint: max |y - r| - band over t ≥ the limit, exact on the dense output.
  const double ts = settling_limit(p);
  const Trajectory& tr = res.traj;
  const auto& segs = tr.y_segments;
  // Finite-time accuracy (analysis/finite_time_metrics.hpp). A complete run's metrics hold the
  // window and the time to rest already, from the same calls on the same polynomials (r_f = r,
  // the window's end t_final on the run): taken from there, not computed again.
  const bool complete = res.stats.status == Status::ok && !segs.empty();
  const std::optional<double> win = complete && se.metrics.window_error.size() == 1
                                        ? std::optional<double>(se.metrics.window_error[0].value)
                                        : window_error(segs, p.reference, w[0], w[1]);
  const bool same_window = ts == w[0] && p.t_final == w[1];
  se.settle_excess =
      (same_window ? win : window_error(segs, p.reference, ts, p.t_final)).value_or(0.0) -
      p.settling_band;
  se.window_error = win.value_or(kInf);
  const auto y_at = load_at(segs, p.error_time.value_or(p.t_final));
  se.error_at = y_at ? std::abs(p.reference - *y_at) : kInf;
  const auto t_rest = tr.x.empty() ? std::nullopt
                      : complete   ? se.metrics.time_to_rest
                                   : last_time_outside(segs, tr.x.back()[0], p.rest_tol);
  se.time_to_rest = t_rest ? *t_rest : 2.0 * p.t_final;
  if (res.stats.status != Status::ok) se.window_error = se.error_at = kInf;
  se.tail_motion = 0.0;
  if (!tr.t.empty()) {
    // Load motion plus the motor's motion in the gap, seen at the load side (θ/N0).
    const double N0 = s.plant.N0;
    const double y_end = tr.x.back()[0], th_end = tr.theta(tr.t.size() - 1, N0);
    for (size_t i = 0; i < tr.t.size(); ++i)
      if (tr.t[i] >= p.t_final - p.tail_window)
        se.tail_motion = std::max(se.tail_motion,
                                  std::hypot(tr.x[i][0] - y_end, (tr.theta(i, N0) - th_end) / N0));
  }
  // Rest analysis on the θ grid over this plant's gap.
  const double sig = decay_limit(p);
  se.ss_error_grid = 0.0;
  se.rest_decay_rate = kInf;
  se.routh_d = se.routh_q = kInf;
  se.contact_decay_rate = kInf;
  const double kmax = std::max(s.plant.k_l, s.plant.k_r);
  const double N_lo = p.contact_lo * kmax, N_hi = p.contact_hi * kmax;
  const int n = std::max(2, p.solver.theta_grid);
  for (int j = 0; j < n; ++j) {
    const RestPoint<double> rp = rest_point<double>(
        gap_point(s.plant, j, n), p.reference, s.plant, p.plant, pb.controller, cp,
        rest_theta_step(s.plant, p.plant, std::pow(10.0, p.design.log10_rho().hi)));
    if (rp.singular || !std::isfinite(rp.error)) {
      if (status == Status::ok) {
        status = Status::controller_singular;
        message = s.name + ": the law is singular at rest in the gap (ι too small for ϱ = " +
                  std::to_string(d.rho) + ")";
      }
      se.ss_error_grid = kInf;
      se.rest_decay_rate = -kInf;
      se.routh_d = se.routh_q = -kInf;
      se.contact_decay_rate = -kInf;
      break;
    }
    se.ss_error_grid = std::max(se.ss_error_grid, std::abs(rp.error));
    se.rest_decay_rate = std::min(se.rest_decay_rate, decay_rate(rp.d, rp.q));
    se.routh_d = std::min(se.routh_d, rp.d - 2.0 * sig);
    se.routh_q = std::min(se.routh_q, sig * sig - rp.d * sig + rp.q);
    const ContactPolynomial<double> cp_j = contact_polynomial(rp, s.plant);
    se.contact_decay_rate = std::min(se.contact_decay_rate, contact_decay_rate(cp_j, N_lo, N_hi));
  }
  return se;
}

}  // namespace

bool uses_grid_metric(const TuneProblem& p) {
  auto on_grid = [](TuneMetric m) {
    return m == TuneMetric::iae || m == TuneMetric::overshoot || m == TuneMetric::tail_motion;
  };
  for (const auto& t : p.objective)
    if (on_grid(t.metric)) return true;
  for (const auto& c : p.constraints)
    if (on_grid(c.metric)) return true;
  return false;
}

double solver_output_dt(const TuneProblem& p) {
  const double dt = p.integrator.output_dt;
  if (p.solver.eval_output_dt > 0)
    return std::max(dt, std::min(p.solver.eval_output_dt, p.t_final));
  return uses_grid_metric(p) ? dt : std::max(dt, p.t_final);
}

double scenario_metric(const ScenarioEvaluation& se, TuneMetric m, double t_final) {
  const Metrics& mt = se.metrics;
  switch (m) {
    case TuneMetric::steady_state_error_worst:
      return mt.steady_state_error_worst ? std::max(*mt.steady_state_error_worst, se.ss_error_grid)
                                         : kInf;
    case TuneMetric::final_error:
      return std::abs(mt.final_error);
    case TuneMetric::torque_peak:
      return mt.torque_peak;
    case TuneMetric::settling_time:
      return mt.settling_time ? *mt.settling_time : 2.0 * t_final;
    case TuneMetric::overshoot:
      return mt.overshoot ? *mt.overshoot : 0.0;
    case TuneMetric::iae:
      return mt.iae;
    case TuneMetric::impacts:
      return double(mt.contact_switches);
    case TuneMetric::rest_decay_rate:
      return se.rest_decay_rate;
    case TuneMetric::tail_motion:
      return se.tail_motion;
    case TuneMetric::contact_decay_rate:
      return se.contact_decay_rate;
    case TuneMetric::window_error:
      return se.window_error;
    case TuneMetric::error_at:
      return se.error_at;
    case TuneMetric::time_to_rest:
      return se.time_to_rest;
    case TuneMetric::rest_time_constant:
      return se.rest_decay_rate > 0 ? 1.0 / se.rest_decay_rate : kInf;
  }
  return kInf;
}

DesignEvaluation evaluate_design(const TuneProblem& p, const Design& d, EvaluationGrid grid) {
  DesignEvaluation ev;
  ev.design = d;
  const ControllerParamsT<double> cp = controller_params<double>(design_controller(p, d));
  for (int m = 0; m < kNumTuneMetrics; ++m)
    ev.worst[size_t(m)] = larger_is_better(TuneMetric(m)) ? kInf : 0.0;
  // The scenarios on the cores (model/parallel.hpp), each into its own slot with its own
  // status; then, in scenario order, the first failure is the design's (as a serial loop
  // would keep it) and the worst cases are taken.
  const size_t ns = p.scenarios.size();
  ev.scenarios.resize(ns);
  std::vector<Status> st(ns, Status::ok);
  std::vector<std::string> msg(ns);
  parallel_for(ns, [&](size_t i) {
    ev.scenarios[i] = evaluate_scenario(p, p.scenarios[i], d, cp, grid, st[i], msg[i]);
  });
  for (size_t i = 0; i < ns; ++i) {
    if (st[i] != Status::ok && ev.status == Status::ok) {
      ev.status = st[i];
      ev.message = msg[i];
    }
    const ScenarioEvaluation& se = ev.scenarios[i];
    if (!se.metrics.settling_time) ev.settled = false;
    for (int m = 0; m < kNumTuneMetrics; ++m) {
      const double v = scenario_metric(se, TuneMetric(m), p.t_final);
      double& w = ev.worst[size_t(m)];
      w = larger_is_better(TuneMetric(m)) ? std::min(w, v) : std::max(w, v);
    }
  }
  const bool failed = ev.status != Status::ok;
  ev.objective = 0.0;
  for (const auto& t : p.objective) ev.objective += t.weight * ev.metric(t.metric);
  if (failed) ev.objective = kInf;
  // Constraint functions and margins.
  ev.feasible = !failed;
  ev.violation = 0.0;
  for (const auto& c : p.constraints) {
    // The worst case over the scenarios the constraint applies to, against each one's limit.
    double v = larger_is_better(c.metric) ? kInf : 0.0;
    double margin = kInf, g_rel = -kInf;
    for (size_t i = 0; i < ev.scenarios.size(); ++i) {
      if (!c.applies_to(p.scenarios[i])) continue;
      const double vi = scenario_metric(ev.scenarios[i], c.metric, p.t_final);
      const double li = c.limit_for(i);
      v = larger_is_better(c.metric) ? std::min(v, vi) : std::max(v, vi);
      margin = std::min(margin, c.upper ? li - vi : vi - li);
      g_rel = std::max(g_rel, (c.upper ? vi - li : li - vi) / std::max(std::abs(li), 1e-12));
    }
    ev.margins.push_back(failed ? -kInf : margin);
    ev.constraint_values.push_back(v);
    const double tol = constraint_tolerance(p, c);
    if (!(margin >= -tol)) ev.feasible = false;
    auto push = [&](double g) {
      g = failed || !std::isfinite(g) ? kFailed : g;
      ev.g.push_back(g);
      ev.violation += std::max(0.0, g);
    };
    switch (c.metric) {
      case TuneMetric::settling_time: {
        double ex = -kInf;
        for (size_t i = 0; i < ev.scenarios.size(); ++i)
          if (c.applies_to(p.scenarios[i])) ex = std::max(ex, ev.scenarios[i].settle_excess);
        push(ex / p.settling_band);
        // The settle excess and the settling time agree (both exact on the dense output)
        // when the limit is the settling limit; the reported margin is the settling time's.
        break;
      }
      case TuneMetric::rest_decay_rate: {
        double gd = kInf, gq = kInf;
        for (size_t i = 0; i < ev.scenarios.size(); ++i) {
          if (!c.applies_to(p.scenarios[i])) continue;
          gd = std::min(gd, ev.scenarios[i].routh_d);
          gq = std::min(gq, ev.scenarios[i].routh_q);
        }
        push(-gd / (1.0 + 2.0 * c.limit));
        push(-gq / (1.0 + c.limit * c.limit));
        break;
      }
      case TuneMetric::contact_decay_rate:
        // The same scaling as the smooth program's rows (tune/smooth_nlp.hpp).
        push((c.limit - v) / contact_rate_scale(c.limit));
        break;
      default:
        push(g_rel);
    }
  }
  if (failed) ev.violation = kInf;
  return ev;
}

void resolve_baseline_limits(TuneProblem& p) {
  bool any = false;
  for (const auto& c : p.constraints) any |= c.vs_baseline > 0 && c.scenario_limits.empty();
  if (!any) return;
  // On simulation.output_dt: the limits gts simulate would give.
  const DesignEvaluation b = evaluate_design(p, baseline_design(p), EvaluationGrid::output);
  if (b.status != Status::ok)
    throw InputError("baseline: the baseline design cannot be simulated (" + b.message +
                     "), so vs_baseline limits have nothing to refer to");
  for (auto& c : p.constraints) {
    if (!(c.vs_baseline > 0)) continue;
    c.scenario_limits.clear();
    for (const auto& se : b.scenarios)
      c.scenario_limits.push_back(
          std::max(c.at_least, c.vs_baseline * scenario_metric(se, c.metric, p.t_final)));
    double lo = kInf;
    for (double l : c.scenario_limits) lo = std::min(lo, l);
    c.limit = lo;  // the tightest, for scaling and display
  }
}

double constraint_tolerance(const TuneProblem& p, const Constraint& c) {
  const double scale = c.metric == TuneMetric::contact_decay_rate
                           ? contact_rate_scale(c.limit)
                           : std::max(std::abs(c.limit), 1e-12);
  return p.solver.feasibility_tol * scale;
}

RestCheck rest_check(const TuneProblem& p, const Scenario& s, const Design& d, double t_final) {
  RestCheck rc;
  rc.t_final = t_final;
  SimulationProblem pb = scenario_problem(p, s, d);
  pb.t_final = t_final;
  pb.integrator.output_dt = std::max(pb.integrator.output_dt, t_final / 20000.0);
  const SimulationResult res = simulate(pb);
  MetricsOptions mo;
  mo.settling_band = p.settling_band;
  const Metrics m = compute_metrics(pb, res, mo);
  rc.status = res.stats.status;
  rc.final_error = m.final_error;
  rc.limit_cycle = m.limit_cycle.detected;
  rc.steady_state_error_worst = m.steady_state_error_worst ? *m.steady_state_error_worst : kInf;
  const Trajectory& tr = res.traj;
  if (!tr.t.empty()) {
    const double N0 = s.plant.N0;
    const size_t n = tr.t.size();
    for (size_t i = 0; i < n; ++i)
      if (tr.t[i] >= 0.7 * t_final)
        rc.tail_motion = std::max(
            rc.tail_motion,
            std::hypot(tr.x[i][0] - tr.x[n - 1][0], (tr.theta(i, N0) - tr.theta(n - 1, N0)) / N0));
  }
  rc.inside = rc.status == Status::ok &&
              std::abs(rc.final_error) <= rc.steady_state_error_worst * (1.0 + 1e-3);
  return rc;
}

double solver_objective(const DesignEvaluation& e) {
  if (!(e.objective > 0) || !std::isfinite(e.objective)) return e.objective == 0.0 ? -700.0 : 1e3;
  return std::log(e.objective);
}

}  // namespace gts
