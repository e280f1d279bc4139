#include "tune/tuner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tune/ipopt_solver.hpp"
#include "tune/nlopt_solver.hpp"

namespace gts::tune {

TuneResult run_tune(const TuneProblem& p, const SolverControl& control,
                    const std::vector<double>* start) {
  Stopwatch clock;
  TuneResult res;
  BestTracker tracker;
  res.baseline = evaluate_design(p, baseline_design(p));
  res.solver = p.solver.solver == SolverKind::ipopt ? solve_ipopt(p, control, tracker, start)
                                                     : solve_nlopt(p, control, tracker, start);
  if (const DesignEvaluation* b = tracker.best()) {
    res.best = *b;
  } else {
    // Nothing could be evaluated (e.g. interrupted at once): report the starting design.
    const std::vector<double> v =
        start ? *start : p.initial_values ? *p.initial_values : p.design.center_values();
    res.best = evaluate_design(p, p.design.decode(v));
  }
  res.status = res.solver.status;
  res.message = res.solver.message;
  if (res.status != Status::interrupted && !res.best.feasible) {
    res.status = Status::infeasible;
    std::ostringstream os;
    os << "no design met every constraint; the least-violating one is reported (scaled violation "
       << res.best.violation << ")";
    if (res.best.status != Status::ok) os << "; its simulation: " << res.best.message;
    res.message = os.str();
  }
  res.wall_time = clock.seconds();
  return res;
}

std::vector<double> pareto_levels(const ParetoOptions& o) {
  std::vector<double> v;
  const int n = std::max(2, o.levels);
  for (int i = 0; i < n; ++i) {
    const double s = double(i) / double(n - 1);
    v.push_back(o.log_spacing ? o.torque_min * std::pow(o.torque_max / o.torque_min, s)
                              : o.torque_min + s * (o.torque_max - o.torque_min));
  }
  return v;
}

void mark_dominated(std::vector<ParetoPoint>& pts) {
  auto tq = [](const ParetoPoint& q) { return q.result.best.metric(TuneMetric::torque_peak); };
  auto ob = [](const ParetoPoint& q) { return q.result.best.objective; };
  for (size_t i = 0; i < pts.size(); ++i) {
    ParetoPoint& a = pts[i];
    a.dominated = !a.result.best.feasible;
    for (size_t j = 0; j < pts.size() && !a.dominated; ++j) {
      if (j == i || !pts[j].result.best.feasible) continue;
      const bool no_worse = tq(pts[j]) <= tq(a) && ob(pts[j]) <= ob(a);
      const bool better = tq(pts[j]) < tq(a) || ob(pts[j]) < ob(a);
      // Strictly dominated, or an equal point that comes earlier (duplicates kept once).
      if (no_worse && (better || j < i)) a.dominated = true;
    }
  }
}

ParetoResult run_pareto(const TuneProblem& base, const SolverControl& control) {
  Stopwatch clock;
  ParetoResult out;
  const std::vector<double> levels = pareto_levels(base.pareto);
  std::optional<std::vector<double>> warm;
  for (size_t i = 0; i < levels.size(); ++i) {
    if (control.interrupted()) {
      out.status = Status::interrupted;
      break;
    }
    TuneProblem p = base;
    bool found = false;
    for (auto& c : p.constraints)
      if (c.metric == TuneMetric::torque_peak && c.upper) {
        c.limit = levels[i];
        found = true;
      }
    if (!found) p.constraints.push_back({TuneMetric::torque_peak, levels[i], true});
    if (warm) {
      p.solver.global_max_evals = 0;  // local stage from the previous design
      p.solver.multistart = 1;
    }
    SolverControl c = control;
    if (control.progress) {
      const auto inner = control.progress;
      std::ostringstream tag;
      tag << "pareto " << i + 1 << "/" << levels.size() << " (torque ≤ " << levels[i] << " N·m) ";
      const std::string t = tag.str();
      c.progress = [inner, t](const Progress& pr) {
        Progress q = pr;
        q.stage = t + pr.stage;
        inner(q);
      };
    }
    ParetoPoint pt;
    pt.torque_limit = levels[i];
    pt.result = run_tune(p, c, warm ? &*warm : nullptr);
    if (pt.result.best.feasible) warm = pt.result.best.design.values;
    if (pt.result.status == Status::interrupted) out.status = Status::interrupted;
    out.points.push_back(std::move(pt));
  }
  mark_dominated(out.points);
  if (out.status != Status::interrupted) {
    bool any = false;
    for (const auto& q : out.points) any |= !q.dominated;
    out.status = any ? Status::ok : Status::infeasible;
  }
  out.wall_time = clock.seconds();
  return out;
}

}  // namespace gts::tune
