#include "tune/tuner.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <sstream>

#include "model/parallel.hpp"
#include "tune/solver_pipeline.hpp"

namespace gts {

void prepare_tune_problem(TuneProblem& p) {
  check_solver_options(p.solver);
  resolve_baseline_limits(p);
}

TuneResult run_tune(const TuneProblem& problem, const SolverControl& control,
                    const std::vector<double>* start) {
  Stopwatch clock;
  TuneProblem p = problem;
  resolve_baseline_limits(p);  // vs_baseline limits: the baseline's metrics per start
  // The report holds designs as gts simulate of design.yaml sees them: on simulation.output_dt
  // (the solvers' evaluations record a coarser grid, or none: evaluate.hpp, EvaluationGrid).
  const EvaluationGrid out = EvaluationGrid::output;
  TuneResult res;
  BestTracker tracker;
  res.baseline = evaluate_design(p, baseline_design(p), out);
  res.solver = run_solver_pipeline(p, control, tracker, start);
  if (const DesignEvaluation* b = tracker.best()) {
    // The solvers' evaluation, or the same design again on the output grid.
    res.best =
        solver_output_dt(p) != p.integrator.output_dt ? evaluate_design(p, b->design, out) : *b;
  } else {
    // Nothing could be evaluated (e.g. interrupted at once): report the starting design.
    const std::vector<double> v = start              ? *start
                                  : p.initial_values ? *p.initial_values
                                                     : p.design.center_values();
    res.best = evaluate_design(p, p.design.decode(v), out);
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

std::vector<double> pareto_levels(double lo, double hi, int n, bool log_spacing) {
  std::vector<double> v;
  n = std::max(2, n);
  for (int i = 0; i < n; ++i) {
    const double s = double(i) / double(n - 1);
    v.push_back(log_spacing ? lo * std::pow(hi / lo, s) : lo + s * (hi - lo));
  }
  return v;
}

void mark_dominated(std::vector<ParetoPoint>& pts, TuneMetric metric) {
  auto tq = [&](const ParetoPoint& q) { return q.result.best.metric(metric); };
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

namespace {

// `base` with the upper limits of the front's metric (pareto.metric) replaced by one at
// `limit` on every scenario (none when limit is empty).
TuneProblem with_torque_limit(const TuneProblem& base, std::optional<double> limit) {
  TuneProblem p = base;
  const TuneMetric m = base.pareto.metric;
  std::vector<Constraint> cs;
  for (const auto& c : p.constraints)
    if (!(c.metric == m && c.upper)) cs.push_back(c);
  // A rest time constant ≤ T is the rest rate ≥ 1/T, which the smooth program has (its Routh
  // rows); an existing rest_decay_rate limit stays, the tighter one binds.
  if (limit && m == TuneMetric::rest_time_constant)
    cs.push_back(Constraint::bound(TuneMetric::rest_decay_rate, 1.0 / *limit, false));
  else if (limit)
    cs.push_back(Constraint::bound(m, *limit, true));
  p.constraints = cs;
  return p;
}

SolverControl tagged(const SolverControl& control, const std::string& tag) {
  SolverControl c = control;
  if (control.progress) {
    const auto inner = control.progress;
    c.progress = [inner, tag](const Progress& pr) {
      Progress q = pr;
      q.stage = tag + pr.stage;
      inner(q);
    };
  }
  return c;
}

// Local stage only, from `warm` (budget `max_evals`; 0: the problem's).
TuneResult local_run(TuneProblem p, const SolverControl& c, const std::vector<double>& warm,
                     long max_evals = 0) {
  if (max_evals > 0) p.solver.local.max_evals = max_evals;
  p.solver.global.max_evals = 0;
  p.solver.screen.points = 0;
  p.solver.ipopt.multistart = 1;
  p.solver.local.starts = 1;
  return run_tune(p, c, &warm);
}

bool better(const DesignEvaluation& a, const DesignEvaluation& b) {
  if (a.feasible != b.feasible) return a.feasible;
  return a.feasible ? a.objective < b.objective : a.violation < b.violation;
}

}  // namespace

ParetoResult run_pareto(const TuneProblem& base, const SolverControl& caller) {
  Stopwatch clock;
  ParetoResult out;
  // Independent runs go to the cores (model/parallel.hpp): the two payoff runs, and the
  // backward sweep beside the forward one (each sweep warm-starts level to level, so each
  // stays sequential). Their progress, one call at a time.
  std::mutex mu;
  SolverControl control = caller;
  if (control.progress)
    control.progress = [&mu, inner = caller.progress](const Progress& pr) {
      std::lock_guard<std::mutex> lock(mu);
      inner(pr);
    };
  // 1. Payoff table. Right end: the optimum of the objective under the problem's own torque
  // limit (its spec; none: unconstrained — without any limit ϱ grows without bound).
  // Left end: the least torque peak under the other constraints — a global run, and a local
  // one from the right end's design; the better of the two.
  TuneProblem pt = with_torque_limit(base, std::nullopt);
  pt.objective = {{base.pareto.metric, 1.0}};
  if (smooth_program_lacks(base.pareto.metric)) {
    // Not in the smooth program: this payoff run stays derivative-free.
    pt.solver.polish.algorithm = "none";
    if (pt.solver.local.algorithm.rfind("LD_", 0) == 0) pt.solver.local.algorithm = "LN_COBYLA";
  }
  parallel_for(2, [&](size_t k) {
    if (k == 0)
      out.min_objective = run_tune(base, tagged(control, "payoff: optimum of the objective "));
    else
      out.min_torque = run_tune(pt, tagged(control, "payoff: least torque peak, global "));
  });
  out.evaluations = out.min_torque.solver.evaluations + out.min_objective.solver.evaluations;
  if (out.min_objective.best.feasible) {
    TuneResult lt = local_run(pt, tagged(control, "payoff: least torque peak, local "),
                              out.min_objective.best.design.values);
    out.evaluations += lt.solver.evaluations;
    if (better(lt.best, out.min_torque.best)) out.min_torque = lt;
  }
  std::vector<std::optional<TuneResult>> fwd, bwd;
  std::vector<double> levels;
  constexpr int kMaxPasses = 3;
  for (int pass = 0; pass < kMaxPasses && !control.interrupted(); ++pass) {
    const double t_lo = out.min_torque.best.metric(base.pareto.metric);
    const double t_hi = out.min_objective.best.metric(base.pareto.metric);
    out.torque_lo = base.pareto.torque_min.value_or(t_lo);
    out.torque_hi = base.pareto.torque_max.value_or(std::max(t_hi, out.torque_lo * (1.0 + 1e-3)));
    levels =
        pareto_levels(out.torque_lo, out.torque_hi, base.pareto.levels, base.pareto.log_spacing);
    const size_t n = levels.size();
    fwd.assign(n, std::nullopt);
    bwd.assign(n, std::nullopt);
    auto level_tag = [&](size_t i, const char* dir) {
      std::ostringstream tag;
      tag << "pareto " << dir << " " << i + 1 << "/" << n << " (" << to_string(base.pareto.metric)
          << " ≤ " << levels[i] << ") ";
      return tag.str();
    };
    // 2. Forward sweep from the least-torque design, backward from the right end's design,
    // side by side; the backward one is kept only when the forward one moves no end (below).
    long fwd_evals = 0, bwd_evals = 0;
    auto sweep_up = [&] {
      std::vector<double> warm = out.min_torque.best.design.values;
      for (size_t i = 0; i < n && !control.interrupted(); ++i) {
        fwd[i] = local_run(with_torque_limit(base, levels[i]), tagged(control, level_tag(i, "up")),
                           warm, base.pareto.local_max_evals);
        fwd_evals += fwd[i]->solver.evaluations;
        if (fwd[i]->best.feasible) warm = fwd[i]->best.design.values;
      }
    };
    auto sweep_down = [&] {
      std::vector<double> warm = out.min_objective.best.design.values;
      for (size_t k = n; k-- > 0 && !control.interrupted();) {
        bwd[k] =
            local_run(with_torque_limit(base, levels[k]), tagged(control, level_tag(k, "down")),
                      warm, base.pareto.local_max_evals);
        bwd_evals += bwd[k]->solver.evaluations;
        warm = bwd[k]->best.design.values;
      }
    };
    // (On one core the backward sweep waits for the verdict, as it may not be needed.)
    const bool side_by_side = default_workers() > 1 && !in_parallel_region();
    if (side_by_side)
      parallel_for(2, [&](size_t k) { k == 0 ? sweep_up() : sweep_down(); });
    else
      sweep_up();
    out.evaluations += fwd_evals;
    // The forward sweep may find a better optimum than the payoff run, or a smaller torque
    // peak than the least-torque run (the problem is multimodal; every feasible design of a
    // level meets the other constraints): those designs then become the ends, and the
    // levels are laid out again (once).
    bool moved = false;
    const bool last = pass + 1 == kMaxPasses;
    for (const auto& r : fwd) {
      if (last || !r || !r->best.feasible) continue;
      if (r->best.objective < out.min_objective.best.objective * (1.0 - 1e-3) &&
          !base.pareto.torque_max) {
        out.min_objective = *r;
        out.min_objective.message =
            "right end found by the forward sweep (better than the payoff run)";
        moved = true;
      }
      if (r->best.metric(base.pareto.metric) <
              out.min_torque.best.metric(base.pareto.metric) * (1.0 - 1e-3) &&
          !base.pareto.torque_min) {
        out.min_torque = *r;
        out.min_torque.message =
            "left end found by the forward sweep (less torque than the payoff run)";
        moved = true;
      }
    }
    if (moved) {
      bwd.assign(n, std::nullopt);  // from the old right end: not a result
      continue;
    }
    if (!side_by_side) sweep_down();
    out.evaluations += bwd_evals;
    break;
  }
  // 3. The best of both sweeps per level, and of the smaller levels (feasible here too).
  for (size_t i = 0; i < levels.size(); ++i) {
    ParetoPoint q;
    q.torque_limit = levels[i];
    const TuneResult* best = nullptr;
    for (const auto* r : {&fwd[i], &bwd[i]})
      if (*r && (!best || better((*r)->best, best->best))) best = &**r;
    if (!best) break;  // interrupted before this level
    q.result = *best;
    if (!out.points.empty() && better(out.points.back().result.best, q.result.best) &&
        out.points.back().result.best.feasible) {
      q.result = out.points.back().result;
      q.result.message = "the design of the level below is better (and feasible here)";
    }
    if (q.result.status == Status::interrupted) out.status = Status::interrupted;
    out.points.push_back(std::move(q));
  }
  if (control.interrupted()) out.status = Status::interrupted;
  // Interrupted before the sweeps laid out a level: the payoff runs' designs (the front's two
  // ends, as far as they got) are the points found; they are kept, not lost.
  if (out.points.empty() && out.status == Status::interrupted)
    for (const TuneResult* r : {&out.min_torque, &out.min_objective})
      if (r->solver.evaluations > 0 && std::isfinite(r->best.objective)) {
        ParetoPoint q;
        q.torque_limit = r->best.metric(base.pareto.metric);
        q.result = *r;
        q.result.message = "payoff end reached before the interrupt (no sweep level yet)";
        out.points.push_back(std::move(q));
      }
  mark_dominated(out.points, base.pareto.metric);
  if (out.status != Status::interrupted) {
    bool any = false;
    for (const auto& q : out.points) any |= !q.dominated;
    out.status = any ? Status::ok : Status::infeasible;
  }
  out.wall_time = clock.seconds();
  return out;
}

}  // namespace gts
