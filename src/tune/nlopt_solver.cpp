#include "tune/nlopt_solver.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "model/errors.hpp"

namespace gts::tune {

namespace {

nlopt::algorithm algorithm_of(const std::string& name, const std::string& key) {
  const nlopt_algorithm a = nlopt_algorithm_from_string(name.c_str());
  if (int(a) < 0) throw InputError(key + " = '" + name + "': unknown NLopt algorithm");
  return nlopt::algorithm(a);
}

bool takes_constraints(nlopt::algorithm a) {
  return a == nlopt::GN_ISRES || a == nlopt::LN_COBYLA || a == nlopt::AUGLAG ||
         a == nlopt::AUGLAG_EQ || a == nlopt::GN_ORIG_DIRECT || a == nlopt::GN_ORIG_DIRECT_L;
}

struct Context {
  UnitEvaluator* eval;
  const SolverControl* control;
  const Stopwatch* clock;
  BestTracker* tracker;
  std::string stage;
  long iteration = 0;
  long report_every = 1;
  long stage_evals = 0;
};

void report(Context& c, const DesignEvaluation& e) {
  ++c.stage_evals;
  if (c.stage_evals % c.report_every != 0) return;
  ++c.iteration;
  if (!c.control->progress) return;
  Progress pr;
  pr.stage = c.stage;
  pr.iteration = c.iteration;
  pr.evaluations = c.eval->evaluations();
  pr.objective = c.tracker->best_objective();
  pr.current = e.objective;
  pr.violation = e.violation;
  pr.elapsed = c.clock->seconds();
  c.control->progress(pr);
}

double objective_cb(unsigned n, const double* u, double* grad, void* data) {
  auto& c = *static_cast<Context*>(data);
  if (grad) std::fill(grad, grad + n, 0.0);
  if (c.control->interrupted()) throw nlopt::forced_stop();
  const long before = c.eval->evaluations();
  const DesignEvaluation& e = (*c.eval)(u, int(n));
  if (c.eval->evaluations() != before) report(c, e);
  return solver_objective(e);
}

void constraints_cb(unsigned m, double* result, unsigned n, const double* u, double* grad,
                    void* data) {
  auto& c = *static_cast<Context*>(data);
  if (grad) std::fill(grad, grad + size_t(m) * n, 0.0);
  if (c.control->interrupted()) throw nlopt::forced_stop();
  const long before = c.eval->evaluations();
  const DesignEvaluation& e = (*c.eval)(u, int(n));
  if (c.eval->evaluations() != before) report(c, e);
  for (unsigned i = 0; i < m; ++i) result[i] = e.g[i];
}

// Runs one stage; returns NLopt's result (forced_stop when interrupted).
nlopt::result run_stage(nlopt::algorithm alg, const std::string& sub, Context& ctx,
                        const TuneProblem& p, std::vector<double>& u, long max_evals,
                        bool local, std::string& text) {
  const unsigned n = unsigned(u.size());
  const unsigned m = unsigned(num_constraint_functions(p));
  const bool wrap = !takes_constraints(alg) && m > 0;
  nlopt::opt opt(wrap ? nlopt::AUGLAG : alg, n);
  nlopt::opt inner;
  if (wrap) {
    inner = nlopt::opt(alg, n);
    if (local) {
      inner.set_xtol_rel(p.solver.xtol_rel);
      inner.set_ftol_rel(p.solver.ftol_rel);
    }
    inner.set_maxeval(int(max_evals));
    if (p.solver.population > 0) inner.set_population(unsigned(p.solver.population));
    opt.set_local_optimizer(inner);
    text = "AUGLAG(" + sub + ")";
  } else {
    text = sub;
  }
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_min_objective(objective_cb, &ctx);
  if (m > 0) opt.add_inequality_mconstraint(constraints_cb, &ctx, std::vector<double>(m, 1e-9));
  opt.set_maxeval(int(max_evals));
  if (!wrap && p.solver.population > 0 && !local) opt.set_population(unsigned(p.solver.population));
  if (local) {
    opt.set_xtol_rel(p.solver.xtol_rel);
    opt.set_ftol_rel(p.solver.ftol_rel);
    opt.set_initial_step(std::vector<double>(n, 0.02));
  }
  double f = 0;
  try {
    return opt.optimize(u, f);
  } catch (const nlopt::forced_stop&) {
    return nlopt::FORCED_STOP;
  } catch (const nlopt::roundoff_limited&) {
    return nlopt::ROUNDOFF_LIMITED;
  } catch (const std::runtime_error&) {
    return nlopt::FAILURE;
  }
}

}  // namespace

void check_nlopt_algorithms(const SolverOptions& o) {
  const nlopt::algorithm g = algorithm_of(o.global_algorithm, "solver.global_algorithm");
  const nlopt::algorithm l = algorithm_of(o.local_algorithm, "solver.local_algorithm");
  const std::string gn = o.global_algorithm, ln = o.local_algorithm;
  if (gn.rfind("GN_", 0) != 0)
    throw InputError("solver.global_algorithm = '" + gn + "': need a derivative-free global "
                     "algorithm (GN_ISRES, GN_DIRECT_L, GN_CRS2_LM, ...)");
  if (ln.rfind("LN_", 0) != 0)
    throw InputError("solver.local_algorithm = '" + ln + "': need a derivative-free local "
                     "algorithm (LN_COBYLA, LN_BOBYQA, ...)");
  (void)g;
  (void)l;
}

bool nlopt_global_stage(const TuneProblem& p, const SolverControl& control, UnitEvaluator& eval,
                        BestTracker& tracker, long& iterations, std::string& description) {
  check_nlopt_algorithms(p.solver);
  Stopwatch clock;
  const int n = p.design.num_free();
  nlopt::srand(p.solver.seed);
  Context ctx{&eval, &control, &clock, &tracker, "global", 0, 1, 0};
  ctx.report_every = p.solver.population > 0 ? p.solver.population : 20L * (n + 1);
  std::vector<double> u = p.design.unit_from_values(p.initial_values ? *p.initial_values
                                                                     : p.design.center_values());
  std::string text;
  const nlopt::algorithm g = algorithm_of(p.solver.global_algorithm, "solver.global_algorithm");
  const nlopt::result r =
      run_stage(g, p.solver.global_algorithm, ctx, p, u, p.solver.global_max_evals, false, text);
  iterations += ctx.iteration;
  description = text + " (" + std::to_string(ctx.stage_evals) + " evaluations)";
  return r != nlopt::FORCED_STOP;
}

SolverOutcome solve_nlopt(const TuneProblem& p, const SolverControl& control, BestTracker& tracker,
                          const std::vector<double>* start) {
  check_nlopt_algorithms(p.solver);
  SolverOutcome out;
  Stopwatch clock;
  UnitEvaluator eval(p, tracker);
  const int n = p.design.num_free();
  nlopt::srand(p.solver.seed);
  Context ctx{&eval, &control, &clock, &tracker, "", 0, 1, 0};
  std::vector<double> u = p.design.unit_from_values(
      start ? *start : p.initial_values ? *p.initial_values : p.design.center_values());
  std::ostringstream desc;
  desc << "nlopt ";
  bool interrupted = false;
  if (n == 0) {
    eval(u.data(), 0);
  } else {
    eval.set_archive(p.solver.local_starts > 1);
    if (p.solver.screen_points > 0 && p.solver.local_starts > 1) {
      interrupted = !screen_unit_box(eval, n, p.solver.screen_points, p.solver.seed, control);
      desc << "Halton screening (" << eval.evaluations() << " evaluations) + ";
    }
    if (p.solver.global_max_evals > 0 && !interrupted) {
      const nlopt::algorithm g = algorithm_of(p.solver.global_algorithm, "solver.global_algorithm");
      ctx.stage = "global";
      ctx.report_every = p.solver.population > 0 ? p.solver.population : 20L * (n + 1);
      std::string text;
      std::vector<double> ug = u;
      const nlopt::result r =
          run_stage(g, p.solver.global_algorithm, ctx, p, ug, p.solver.global_max_evals, false, text);
      interrupted = r == nlopt::FORCED_STOP;
      out.iterations += ctx.iteration;
      desc << text << " (" << ctx.stage_evals << " evaluations) + ";
    }
    // Starting points of the local stage: the best point so far, then (local_starts > 1) the
    // next best distinct points of the screening and the global stage.
    std::vector<std::vector<double>> starts;
    if (const DesignEvaluation* b = tracker.best()) starts.push_back(p.design.unit_from_values(b->design.values));
    else starts.push_back(u);
    if (p.solver.local_starts > 1) {
      for (auto& s2 : best_distinct(eval.archive(), p.solver.local_starts, 0.1)) {
        bool dup = false;
        for (const auto& q : starts) {
          double d2 = 0;
          for (size_t j = 0; j < q.size(); ++j) d2 += (q[j] - s2[j]) * (q[j] - s2[j]);
          dup |= d2 < 1e-2;
        }
        if (!dup && int(starts.size()) < p.solver.local_starts) starts.push_back(std::move(s2));
      }
    }
    eval.set_archive(false);
    const nlopt::algorithm l = algorithm_of(p.solver.local_algorithm, "solver.local_algorithm");
    long local_evals = 0;
    int runs = 0;
    bool budget_out = false;
    nlopt::result r = nlopt::FAILURE;
    std::string text;
    ctx.iteration = 0;
    for (size_t k = 0; k < starts.size() && !interrupted; ++k) {
      // Local stage, restarted from its best point while a run still improves the objective
      // by more than 1e-4 (relative) and budget remains: a fresh trust region crosses curved
      // valleys along active constraints much faster than one long COBYLA run.
      std::ostringstream st;
      st << "local";
      if (starts.size() > 1) st << " " << k + 1 << "/" << starts.size();
      ctx.stage = st.str();
      ctx.report_every = 1;
      ctx.stage_evals = 0;
      u = starts[k];
      // The best point of this start's runs (the first start: the best point so far).
      BestTracker own_tracker;
      BestTracker& own = k == 0 ? tracker : own_tracker;
      while (true) {
        const long left = p.solver.local_max_evals - ctx.stage_evals;
        if (left <= 0) break;
        const double before = own.best_objective();
        std::vector<double> uu = u;
        r = run_stage(l, p.solver.local_algorithm, ctx, p, uu, left, true, text);
        ++runs;
        // The stage's final point is its best (COBYLA returns the best feasible it saw).
        if (k > 0) own.offer(eval(uu.data(), n));
        if (const DesignEvaluation* b = own.best()) u = p.design.unit_from_values(b->design.values);
        if (r == nlopt::FORCED_STOP) break;
        const double after = own.best_objective();
        const bool improved = std::isfinite(after) && (!std::isfinite(before) || after < before * (1.0 - 1e-4));
        if (!improved) break;
      }
      local_evals += ctx.stage_evals;
      if (ctx.stage_evals >= p.solver.local_max_evals) budget_out = true;
      out.iterations += ctx.iteration;
      interrupted = r == nlopt::FORCED_STOP;
    }
    desc << text << " (" << starts.size() << " start" << (starts.size() > 1 ? "s" : "") << ", "
         << runs << " run" << (runs > 1 ? "s" : "") << ", " << local_evals << " evaluations)";
    if (!interrupted) {
      if (budget_out) {
        out.status = Status::not_converged;
        out.message = "a local run used up its budget of " + std::to_string(p.solver.local_max_evals) +
                      " evaluations (solver.local_max_evals)";
      } else if (r == nlopt::FAILURE || r == nlopt::ROUNDOFF_LIMITED) {
        out.status = Status::not_converged;
        out.message = std::string("local stage stopped: ") + nlopt_result_to_string(nlopt_result(r));
      }
    }
  }
  if (interrupted) {
    out.status = Status::interrupted;
    out.message = "interrupted; the best design so far is kept";
  }
  out.solver = desc.str();
  out.evaluations = eval.evaluations();
  if (const DesignEvaluation* b = tracker.best()) out.values = b->design.values;
  return out;
}

}  // namespace gts::tune
