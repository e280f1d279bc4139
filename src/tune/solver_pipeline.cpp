#include "tune/solver_pipeline.hpp"

#include <sstream>
#include <utility>

#include "tune/ipopt_solver.hpp"
#include "tune/nlopt_solver.hpp"
#include "tune/solver_stage.hpp"

namespace gts {

namespace {

// The first starting point (unit box): `start`, else design.initial, else the box centre.
std::vector<double> first_start(const TuneProblem& p, const std::vector<double>* start) {
  return p.design.unit_from_values(start              ? *start
                                   : p.initial_values ? *p.initial_values
                                                      : p.design.center_values());
}

// Appends the points of `candidates` that are not within 0.1 (unit box) of one in `starts`,
// while `starts` has fewer than `limit`.
void add_distinct(std::vector<std::vector<double>>& starts,
                  std::vector<std::vector<double>> candidates, int limit) {
  for (auto& u : candidates) {
    bool near = false;
    for (const auto& q : starts) {
      double d2 = 0;
      for (size_t j = 0; j < q.size(); ++j) d2 += (q[j] - u[j]) * (q[j] - u[j]);
      near |= d2 < 1e-2;
    }
    if (!near && int(starts.size()) < limit) starts.push_back(std::move(u));
  }
}

void set_interrupted(SolverOutcome& out) {
  out.status = Status::interrupted;
  out.message = "interrupted; the best design so far is kept";
}

// solver nlopt: every stage on the run's evaluator and record.
SolverOutcome nlopt_pipeline(const TuneProblem& p, const SolverControl& control,
                             BestTracker& tracker, const std::vector<double>* start) {
  check_nlopt_algorithms(p.solver);
  const SolverOptions& o = p.solver;
  SolverOutcome out;
  Stopwatch clock;
  UnitEvaluator eval(p, tracker);
  const StageContext ctx{p, control, clock, eval, tracker};
  const int n = p.design.num_free();
  seed_nlopt(o.seed);
  const std::vector<double> u = first_start(p, start);
  std::ostringstream desc;
  desc << "nlopt ";
  bool interrupted = false;
  if (n == 0) {
    eval(u.data(), 0);
  } else {
    eval.set_archive(o.local.starts > 1);
    // A given start (design.initial, e.g. the baseline design) is a candidate of the local
    // stage like the screening's points: evaluated first, kept if it is among the best.
    if (p.initial_values && !start) eval(u.data(), n);
    // 1. screen
    if (o.screen.points > 0 && o.local.starts > 1) {
      interrupted = !screen_unit_box(eval, n, o.screen.points, o.seed, control);
      desc << "Halton screening (" << eval.evaluations() << " evaluations) + ";
    }
    // 2. global
    if (o.global.max_evals > 0 && !interrupted) {
      const StageResult g = nlopt_global_stage(ctx, u);
      interrupted = g.interrupted;
      out.iterations += g.iterations;
      desc << g.text << " + ";
    }
    // 3. local, from the best point so far, then (local_starts > 1) the next best distinct
    // points of the screening and the global stage.
    std::vector<std::vector<double>> starts;
    if (const DesignEvaluation* b = tracker.best())
      starts.push_back(p.design.unit_from_values(b->design.values));
    else
      starts.push_back(u);
    if (o.local.starts > 1)
      add_distinct(starts, best_distinct(eval.archive(), o.local.starts, 0.1), o.local.starts);
    eval.set_archive(false);
    const StageResult local = nlopt_local_stage(ctx, starts, interrupted);
    interrupted = local.interrupted;
    out.iterations += local.iterations;
    out.gradient_evaluations += local.gradient_evaluations;
    desc << local.text;
    // 4. polish
    StageResult polish;
    if (!interrupted && o.polish.algorithm != "none") {
      polish = nlopt_polish_stage(ctx);
      out.gradient_evaluations += polish.gradient_evaluations;
      interrupted = polish.interrupted;
      desc << polish.text;
    }
    // The verdict: the polish's when its design is kept, else the local stage's.
    const StageResult& last = polish.kept ? polish : local;
    if (!interrupted) {
      out.status = last.status;
      out.message = last.message;
    }
  }
  if (interrupted) set_interrupted(out);
  out.solver = desc.str();
  out.evaluations = eval.evaluations();
  if (const DesignEvaluation* b = tracker.best()) out.values = b->design.values;
  return out;
}

// solver ipopt: the screening and the global stage keep their own records and supply starts;
// the result is the best of Ipopt's final points.
SolverOutcome ipopt_pipeline(const TuneProblem& p, const SolverControl& control,
                             BestTracker& tracker, const std::vector<double>* start) {
  const SolverOptions& o = p.solver;
  SolverOutcome out;
  Stopwatch clock;
  IpoptLocalStage ipopt(p);
  if (!ipopt.initialised()) {
    out.status = Status::not_converged;
    out.message = "Ipopt could not be initialised";
    return out;
  }
  UnitEvaluator eval(p, tracker);
  const int nd = p.design.num_free();
  // Starting points: the warm start (or design.initial) first; then the global stage's best
  // point, the best distinct points of the screening, and seeded random points.
  std::vector<std::vector<double>> starts;
  const bool explicit_start = start || p.initial_values;
  const bool use_global =
      o.ipopt.from_global && nd > 0 && !explicit_start && o.global.max_evals > 0;
  // Without screening the first start is the box centre, or the global stage's best point.
  if (explicit_start || (o.screen.points <= 0 && !use_global))
    starts.push_back(first_start(p, start));
  // 1. screen
  BestTracker screen_tracker;
  UnitEvaluator screen(p, screen_tracker);
  if (o.screen.points > 0 && nd > 0) screen_unit_box(screen, nd, o.screen.points, o.seed, control);
  // 2. global
  std::string global_text;
  long global_evals = 0;
  if (use_global) {
    BestTracker global_tracker;
    UnitEvaluator global(p, global_tracker);
    const StageResult g = nlopt_global_stage(
        StageContext{p, control, clock, global, global_tracker}, first_start(p, nullptr));
    global_text = g.text;
    global_evals = global.evaluations();
    if (const DesignEvaluation* b = global_tracker.best())
      starts.push_back(p.design.unit_from_values(b->design.values));
  }
  // (The global stage's point may be among the screening's best.)
  add_distinct(starts, best_distinct(screen.archive(), o.ipopt.multistart, 0.1),
               o.ipopt.multistart);
  // 3. local
  const StageResult local = ipopt.run(StageContext{p, control, clock, eval, tracker}, starts);
  std::ostringstream desc;
  desc << ipopt.settings() << " × " << starts.size() << " starts";
  if (!global_text.empty()) desc << ", the first from the best point of " << global_text;
  if (o.screen.points > 0) {
    long nf = 0;
    for (const auto& a : screen.archive()) nf += a.feasible ? 1 : 0;
    desc << " from a screening of " << screen.evaluations() << " designs (" << nf << " feasible";
    if (screen_tracker.best_feasible())
      desc << ", best " << screen_tracker.best_feasible()->objective;
    desc << ")";
  }
  desc << "; status per start:" << local.text;
  out.solver = desc.str();
  out.iterations = local.iterations;
  out.gradient_evaluations = local.gradient_evaluations;
  out.evaluations = screen.evaluations() + global_evals + eval.evaluations() + local.evaluations;
  if (control.interrupted()) {
    set_interrupted(out);
  } else {
    out.status = local.status;
    out.message = local.message;
  }
  if (const DesignEvaluation* b = tracker.best()) out.values = b->design.values;
  return out;
}

}  // namespace

void check_solver_options(const SolverOptions& o) {
  if (o.solver == SolverKind::nlopt) check_nlopt_algorithms(o);
}

SolverOutcome run_solver_pipeline(const TuneProblem& p, const SolverControl& control,
                                  BestTracker& tracker, const std::vector<double>* start) {
  return p.solver.solver == SolverKind::ipopt ? ipopt_pipeline(p, control, tracker, start)
                                              : nlopt_pipeline(p, control, tracker, start);
}

}  // namespace gts
