#include "tune/nlopt_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <nlopt.hpp>
#include <sstream>

#include "model/errors.hpp"
#include "model/parallel.hpp"
#include "tune/smooth_nlp.hpp"
#include "tune/trust_region.hpp"

namespace gts {

namespace {

// opt.optimize(x) with NLopt's exceptions (Ctrl-C's forced stop, round-off, failure) mapped
// to its result codes: x holds the best point either way.
nlopt::result optimize_to_result(nlopt::opt& opt, std::vector<double>& x) {
  double f = 0;
  try {
    return opt.optimize(x, f);
  } catch (const nlopt::forced_stop&) {
    return nlopt::FORCED_STOP;
  } catch (const nlopt::roundoff_limited&) {
    return nlopt::ROUNDOFF_LIMITED;
  } catch (const std::runtime_error&) {
    return nlopt::FAILURE;
  }
}

// By name among NLopt's algorithms. (Not nlopt_algorithm_from_string: for an unknown name it
// returns -1 as an nlopt_algorithm, a value outside the enum — UBSan's finding in make
// sanitize.)
nlopt::algorithm algorithm_of(const std::string& name, const std::string& key) {
  for (int i = 0; i < NLOPT_NUM_ALGORITHMS; ++i) {
    const char* n = nlopt_algorithm_to_string(nlopt_algorithm(i));
    if (n && name == n) return nlopt::algorithm(i);
  }
  throw InputError(key + " = '" + name + "': unknown NLopt algorithm");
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
                        const TuneProblem& p, std::vector<double>& u, long max_evals, bool local,
                        std::string& text) {
  const unsigned n = unsigned(u.size());
  const unsigned m = unsigned(num_constraint_functions(p));
  const bool wrap = !takes_constraints(alg) && m > 0;
  nlopt::opt opt(wrap ? nlopt::AUGLAG : alg, n);
  nlopt::opt inner;
  if (wrap) {
    inner = nlopt::opt(alg, n);
    if (local) {
      inner.set_xtol_rel(p.solver.local.xtol_rel);
      inner.set_ftol_rel(p.solver.local.ftol_rel);
    }
    inner.set_maxeval(int(max_evals));
    if (p.solver.global.population > 0) inner.set_population(unsigned(p.solver.global.population));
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
  if (!wrap && p.solver.global.population > 0 && !local)
    opt.set_population(unsigned(p.solver.global.population));
  if (local) {
    opt.set_xtol_rel(p.solver.local.xtol_rel);
    opt.set_ftol_rel(p.solver.local.ftol_rel);
    opt.set_initial_step(std::vector<double>(n, 0.02));
  }
  return optimize_to_result(opt, u);
}

// Gradient-based local stage (solver.local.algorithm LD_SLSQP, LD_MMA or LD_CCSAQ) on the
// smooth program of the Ipopt adapter (tune/smooth_nlp.hpp): variables (u, s), the same
// epigraph objective, per-sample and per-θ rows g ≤ 0 as one vector constraint, and the same
// forward-sensitivity derivatives. NLopt asks for f and g at the same point in two calls:
// one eval_derivatives per point, cached.
bool smooth_local(nlopt::algorithm a) {
  return a == nlopt::LD_SLSQP || a == nlopt::LD_MMA || a == nlopt::LD_CCSAQ;
}

struct SmoothContext {
  const SmoothNlp* nlp;
  const SolverControl* control;
  const Stopwatch* clock;
  const BestTracker* tracker;
  std::vector<double> x, grad, g, jac;
  double f = 0;
  bool ok = false;
  long gradient_evals = 0;
  bool at(const double* xx) {
    const size_t n = size_t(nlp->n());
    if (x.size() == n && std::equal(x.begin(), x.end(), xx)) return ok;
    x.assign(xx, xx + n);
    grad.resize(n);
    g.resize(size_t(nlp->m()));
    jac.resize(size_t(nlp->m()) * n);
    ok = nlp->eval_derivatives(xx, f, grad.data(), g.data(), jac.data());
    ++gradient_evals;
    if (control->progress) {
      Progress pr;
      pr.stage = "local (smooth)";
      pr.iteration = gradient_evals;
      pr.evaluations = gradient_evals;
      pr.objective = tracker->best_objective();
      pr.current = f;
      pr.violation = ok ? *std::max_element(g.begin(), g.end()) : HUGE_VAL;
      pr.elapsed = clock->seconds();
      control->progress(pr);
    }
    return ok;
  }
};

double smooth_objective_cb(unsigned n, const double* x, double* grad, void* data) {
  auto& c = *static_cast<SmoothContext*>(data);
  if (c.control->interrupted()) throw nlopt::forced_stop();
  // A point where the law is singular: an objective NLopt's line searches back off from.
  if (!c.at(x)) {
    if (grad) std::fill(grad, grad + n, 0.0);
    return HUGE_VAL;
  }
  if (grad) std::copy(c.grad.begin(), c.grad.end(), grad);
  return c.f;
}

void smooth_constraints_cb(unsigned m, double* result, unsigned n, const double* x, double* grad,
                           void* data) {
  auto& c = *static_cast<SmoothContext*>(data);
  if (c.control->interrupted()) throw nlopt::forced_stop();
  if (!c.at(x)) {
    std::fill(result, result + m, HUGE_VAL);
    if (grad) std::fill(grad, grad + size_t(m) * n, 0.0);
    return;
  }
  std::copy(c.g.begin(), c.g.end(), result);
  if (grad) std::copy(c.jac.begin(), c.jac.end(), grad);  // row-major m × n, as NLopt wants
}

// One NLopt solve of the smooth program from x with the design boxed to [lo, hi]: x receives
// NLopt's point (SLSQP: the best point it saw within the row tolerance).
nlopt::result smooth_solve(nlopt::algorithm alg, const TuneProblem& p, SmoothContext& ctx,
                           const std::vector<double>& lo, const std::vector<double>& hi,
                           long max_evals, std::vector<double>& x) {
  const SmoothNlp& nlp = *ctx.nlp;
  nlopt::opt opt(alg, unsigned(nlp.n()));
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(smooth_objective_cb, &ctx);
  // Rows are relative to their limits (or references): the same 1e-7 Ipopt's
  // constr_viol_tol asks.
  opt.add_inequality_mconstraint(smooth_constraints_cb, &ctx,
                                 std::vector<double>(size_t(nlp.m()), 1e-7));
  opt.set_xtol_rel(p.solver.local.xtol_rel);
  opt.set_ftol_rel(p.solver.local.ftol_rel);
  opt.set_maxeval(int(std::max(1L, max_evals)));
  return optimize_to_result(opt, x);
}

// The gradient-based local stage from design u (unit box); u receives the final design.
// solver.trust.radius = 0: one solve on the whole box. > 0: the trust region shared with the
// Ipopt adapter (tune/trust_region.hpp, run_trust_region) around NLopt: each subproblem boxes
// the design to x_k ± Δ with at most solver.trust.inner_iter derivative evaluations; its
// point is accepted when feasible (largest row ≤ 1e-4) and lower, or less violating from an
// infeasible x_k; Δ doubles when the point lies on the box (up to 0.5), a rejection quarters
// it. Converged: NLopt stopped on its tolerances off the trust box with < 0.1 % change of the
// objective, or stopped on them from a feasible x_k without lowering the objective. Returns
// NLopt's result (SUCCESS for the converged trust region, MAXEVAL_REACHED when the budget
// solver.local.max_evals ran out); `gradient_evals` counts derivative evaluations, `note`
// summarises the trust region.
nlopt::result run_smooth_stage(nlopt::algorithm alg, const TuneProblem& p,
                               const SolverControl& control, const Stopwatch& clock,
                               const BestTracker& tracker, std::vector<double>& u,
                               long& gradient_evals, std::string& note) {
  const SmoothNlp nlp(p, objective_references(p));
  std::vector<double> x;
  if (!nlp.start_point(u, x)) return nlopt::FAILURE;
  SmoothContext ctx{&nlp, &control, &clock, &tracker, {}, {}, {}, {}, 0, false, 0};
  const std::vector<double> lo0 = nlp.lower(), hi0 = nlp.upper();
  nlopt::result r = nlopt::FAILURE;
  if (p.solver.trust.radius <= 0) {
    r = smooth_solve(alg, p, ctx, lo0, hi0, p.solver.local.max_evals, x);
    // SLSQP returns the best point it saw within the row tolerance, also when its iterates
    // ended far outside the feasible set: then its stopping test certifies nothing.
    if (ctx.ok && !ctx.g.empty()) {
      const double last = *std::max_element(ctx.g.begin(), ctx.g.end());
      if (last > 1e-4 && r != nlopt::FORCED_STOP) {
        std::ostringstream os;
        os << "the last iterate is infeasible, largest row " << last
           << "; returned its best feasible point";
        note = os.str();
        r = nlopt::FAILURE;
      }
    }
  } else {
    double f = 0, v = 0;
    if (!smooth_merit(nlp, x, f, v)) return nlopt::FAILURE;
    TrustLoopOptions o;
    o.radius = p.solver.trust.radius;
    o.certify_without_decrease = true;
    o.print_level = p.solver.print_level;
    o.label = "trust region (NLopt)";
    auto solve = [&](const TrustBox& box, const std::vector<double>& xk, double, long budget) {
      TrustSubproblem s;
      s.x = xk;
      const nlopt::result rs = smooth_solve(alg, p, ctx, box.lo, box.hi, budget, s.x);
      s.forced_stop = rs == nlopt::FORCED_STOP;
      s.met_tolerances =
          rs == nlopt::FTOL_REACHED || rs == nlopt::XTOL_REACHED || rs == nlopt::SUCCESS;
      s.status = std::string("result ") + nlopt_result_to_string(nlopt_result(rs));
      return s;
    };
    const TrustRegionResult tr = run_trust_region(
        nlp, x, f, v, o, p.solver.trust.inner_iter, solve,
        [&] { return p.solver.local.max_evals - ctx.gradient_evals; }, [] { return false; });
    r = tr.end == TrustRegionEnd::converged          ? nlopt::SUCCESS
        : tr.end == TrustRegionEnd::forced_stop      ? nlopt::FORCED_STOP
        : tr.end == TrustRegionEnd::radius_underflow ? nlopt::ROUNDOFF_LIMITED
                                                     : nlopt::MAXEVAL_REACHED;
    note = tr.note();
  }
  gradient_evals = ctx.gradient_evals;
  u.assign(x.begin(), x.begin() + nlp.n_design());
  return r;
}

}  // namespace

void check_nlopt_algorithms(const SolverOptions& o) {
  const nlopt::algorithm g = algorithm_of(o.global.algorithm, "solver.global_algorithm");
  const nlopt::algorithm l = algorithm_of(o.local.algorithm, "solver.local_algorithm");
  const std::string gn = o.global.algorithm, ln = o.local.algorithm;
  if (gn.rfind("GN_", 0) != 0)
    throw InputError("solver.global_algorithm = '" + gn +
                     "': need a derivative-free global "
                     "algorithm (GN_ISRES, GN_DIRECT_L, GN_CRS2_LM, ...)");
  if (ln.rfind("LN_", 0) != 0 && !smooth_local(l))
    throw InputError("solver.local_algorithm = '" + ln +
                     "': need a derivative-free local "
                     "algorithm (LN_COBYLA, LN_BOBYQA, ...) or a gradient-based one with "
                     "inequality constraints (LD_SLSQP, LD_MMA, LD_CCSAQ)");
  if (o.polish.algorithm != "none" &&
      !smooth_local(algorithm_of(o.polish.algorithm, "solver.polish_algorithm")))
    throw InputError(
        "solver.polish_algorithm = '" + o.polish.algorithm +
        "': need none or a "
        "gradient-based algorithm with inequality constraints (LD_SLSQP, LD_MMA, LD_CCSAQ)");
  (void)g;
  (void)l;
}

void seed_nlopt(unsigned long seed) { nlopt::srand(seed); }

StageResult nlopt_global_stage(const StageContext& c, std::vector<double> u) {
  const TuneProblem& p = c.problem;
  check_nlopt_algorithms(p.solver);
  const GlobalStageOptions& o = p.solver.global;
  const int n = p.design.num_free();
  nlopt::srand(p.solver.seed);
  Context ctx{&c.eval, &c.control, &c.clock, &c.tracker, "global", 0, 1, 0};
  ctx.report_every = o.population > 0 ? o.population : 20L * (n + 1);
  std::string text;
  const nlopt::algorithm g = algorithm_of(o.algorithm, "solver.global_algorithm");
  const nlopt::result r = run_stage(g, o.algorithm, ctx, p, u, o.max_evals, false, text);
  StageResult out;
  out.interrupted = r == nlopt::FORCED_STOP;
  out.iterations = ctx.iteration;
  out.evaluations = ctx.stage_evals;
  out.text = text + " (" + std::to_string(ctx.stage_evals) + " evaluations)";
  return out;
}

namespace {

// What one start of the local stage did (its slot of the parallel part).
struct LocalStart {
  long stage_evals = 0;     // its evaluations (ctx.stage_evals)
  long iteration = 0;       // its progress iterations
  long gradient_evals = 0;  // smooth: derivative evaluations
  int runs = 0;             // NLopt runs (restarts from its best point)
  nlopt::result r = nlopt::FAILURE;
  std::string text;           // the stage's description (the same for every start)
  std::string smooth_result;  // smooth: NLopt's result
  double best_value = std::numeric_limits<double>::infinity();  // its best feasible objective
};

// Start k of the local stage from u on `eval` (feeding `tracker`; `own` is the record of
// this start's runs).
LocalStart local_start(const StageContext& c, nlopt::algorithm l, size_t k, size_t num_starts,
                       std::vector<double> u, UnitEvaluator& eval, BestTracker& tracker,
                       BestTracker& own) {
  const TuneProblem& p = c.problem;
  const LocalStageOptions& o = p.solver.local;
  const int n = p.design.num_free();
  LocalStart out;
  // Restarted from its best point while a run still improves the objective by more than
  // 1e-4 (relative) and budget remains: a fresh trust region crosses curved valleys along
  // active constraints much faster than one long COBYLA run.
  std::ostringstream st;
  st << "local";
  if (num_starts > 1) st << " " << k + 1 << "/" << num_starts;
  Context ctx{&eval, &c.control, &c.clock, &tracker, st.str(), 0, 1, 0};
  if (smooth_local(l)) {
    // One gradient-based run on the smooth program; its final design is offered to the
    // record through the adaptive simulation like every other design.
    std::string note;
    std::vector<double> uu = u;
    out.r = run_smooth_stage(l, p, c.control, c.clock, tracker, uu, out.gradient_evals, note);
    ++out.runs;
    ctx.stage_evals += out.gradient_evals;
    if (out.r != nlopt::FORCED_STOP) own.offer(eval(uu.data(), n));
    out.text = o.algorithm + " on the smooth program (forward-sensitivity gradients)";
    out.smooth_result = std::string(nlopt_result_to_string(nlopt_result(out.r))) +
                        (note.empty() ? "" : " (" + note + ")");
  }
  while (!smooth_local(l)) {
    const long left = o.max_evals - ctx.stage_evals;
    if (left <= 0) break;
    const double before = own.best_objective();
    std::vector<double> uu = u;
    out.r = run_stage(l, o.algorithm, ctx, p, uu, left, true, out.text);
    ++out.runs;
    // The stage's final point is its best (COBYLA returns the best feasible it saw).
    if (k > 0) own.offer(eval(uu.data(), n));
    if (const DesignEvaluation* b = own.best()) u = p.design.unit_from_values(b->design.values);
    if (out.r == nlopt::FORCED_STOP) break;
    const double after = own.best_objective();
    const bool improved =
        std::isfinite(after) && (!std::isfinite(before) || after < before * (1.0 - 1e-4));
    if (!improved) break;
  }
  out.stage_evals = ctx.stage_evals;
  out.iteration = ctx.iteration;
  const DesignEvaluation* ob = own.best();
  out.best_value = ob && ob->feasible ? ob->objective : std::numeric_limits<double>::infinity();
  return out;
}

}  // namespace

StageResult nlopt_local_stage(const StageContext& c, const std::vector<std::vector<double>>& starts,
                              bool interrupted_before) {
  const TuneProblem& p = c.problem;
  const LocalStageOptions& o = p.solver.local;
  StageResult out;
  const nlopt::algorithm l = algorithm_of(o.algorithm, "solver.local_algorithm");
  // The starts on the cores (model/parallel.hpp). The first runs on the run's evaluator and
  // record (its restarts see the best point so far); every other on an evaluator and record
  // of its own, merged after the parallel part in start order, as a serial loop would have
  // offered them (the record keeps the first of equals; model/parallel.hpp).
  const size_t ns = interrupted_before ? 0 : starts.size();
  // Progress from the starts' threads, one call at a time.
  std::mutex mu;
  SolverControl control = c.control;
  if (control.progress)
    control.progress = [&mu, inner = c.control.progress](const Progress& pr) {
      std::lock_guard<std::mutex> lock(mu);
      inner(pr);
    };
  const StageContext cc{c.problem, control, c.clock, c.eval, c.tracker};
  std::vector<LocalStart> runs(ns);
  std::vector<BestTracker> trackers(ns), owns(ns);
  std::vector<UnitEvaluator> evals;
  evals.reserve(ns);
  for (size_t k = 0; k < ns; ++k) evals.emplace_back(p, trackers[k]);
  parallel_for(ns, [&](size_t k) {
    if (k == 0)
      runs[0] = local_start(cc, l, 0, ns, starts[0], c.eval, c.tracker, c.tracker);
    else
      runs[k] = local_start(cc, l, k, ns, starts[k], evals[k], trackers[k], owns[k]);
  });
  // In start order; a start stopped by the interrupt ends the stage (the later ones are
  // dropped, as a serial loop would not have run them).
  bool interrupted = interrupted_before;
  long local_evals = 0, iteration = 0;
  int num_runs = 0;
  std::vector<std::string> smooth_results;  // NLopt's result per smooth run
  bool budget_out = false;                  // the start holding the best design used up its budget
  double best_start_value = std::numeric_limits<double>::infinity();
  nlopt::result r = nlopt::FAILURE;
  std::string text;
  for (size_t k = 0; k < ns && !interrupted; ++k) {
    const LocalStart& s = runs[k];
    if (k > 0) {
      c.tracker.merge(trackers[k]);
      c.eval.absorb(evals[k]);
    }
    r = s.r;
    text = s.text;
    num_runs += s.runs;
    out.gradient_evaluations += s.gradient_evals;
    if (!s.smooth_result.empty()) smooth_results.push_back(s.smooth_result);
    local_evals += s.stage_evals;
    // Not converged when the start that holds the best design ran out of budget; another
    // start running out (from a poor point) does not make the best design less converged.
    if (k == 0 || s.best_value < best_start_value) {
      best_start_value = s.best_value;
      budget_out = s.stage_evals >= o.max_evals;
    }
    iteration += s.iteration;  // (the progress iterations run on over the starts)
    out.iterations += iteration;
    interrupted = r == nlopt::FORCED_STOP;
  }
  std::ostringstream desc;
  desc << text << " (" << starts.size() << " start" << (starts.size() > 1 ? "s" : "") << ", "
       << num_runs << " run" << (num_runs > 1 ? "s" : "") << ", " << local_evals
       << (smooth_local(l) ? " derivative evaluations" : " evaluations");
  for (size_t k = 0; k < smooth_results.size(); ++k)
    desc << (k ? ", " : "; NLopt result ") << smooth_results[k];
  desc << ")";
  out.text = desc.str();
  out.evaluations = local_evals;
  out.interrupted = interrupted;
  if (budget_out) {
    out.status = Status::not_converged;
    out.message = "the local run that found the best design used up its budget of " +
                  std::to_string(o.max_evals) + " evaluations (solver.local_max_evals)";
  } else if (r == nlopt::FAILURE || r == nlopt::ROUNDOFF_LIMITED) {
    out.status = Status::not_converged;
    out.message = std::string("local stage stopped: ") + nlopt_result_to_string(nlopt_result(r));
  }
  return out;
}

// Where the rest, contact, torque and settling rows are active together the optimum lies in a
// thin curved valley in which COBYLA's linear models stall short of it (results/tuning/README.md,
// "NLopt and Ipopt"); exact derivatives follow the valley. The polished design is checked by
// the adaptive simulation like every other.
StageResult nlopt_polish_stage(const StageContext& c) {
  const TuneProblem& p = c.problem;
  StageResult out;
  const auto& best = c.tracker.best_feasible();
  if (!best) return out;
  const std::string& name = p.solver.polish.algorithm;
  const nlopt::algorithm a = algorithm_of(name, "solver.polish_algorithm");
  const double before = best->objective;
  std::vector<double> u = p.design.unit_from_values(best->design.values);
  std::string note;
  const nlopt::result r =
      run_smooth_stage(a, p, c.control, c.clock, c.tracker, u, out.gradient_evaluations, note);
  out.interrupted = r == nlopt::FORCED_STOP;
  std::ostringstream os;
  os << " + polish " << name << " on the smooth program (" << out.gradient_evaluations
     << " derivative evaluations, NLopt result " << nlopt_result_to_string(nlopt_result(r))
     << (note.empty() ? "" : " (" + note + ")") << "; from " << before;
  if (!out.interrupted) {
    const DesignEvaluation& e = c.eval(u.data(), p.design.num_free());
    out.kept = e.feasible && e.objective <= before;
    os << ", its design " << (e.feasible ? "feasible" : "infeasible") << " at " << e.objective
       << (out.kept ? ", kept" : ", not kept");
    // The final design is the polish's: a stationary point of the smooth program when NLopt
    // met its tolerances (a local run out of budget before it no longer matters).
    if (out.kept &&
        !(r == nlopt::SUCCESS || r == nlopt::FTOL_REACHED || r == nlopt::XTOL_REACHED)) {
      out.status = Status::not_converged;
      out.message = std::string("polish stopped: ") + nlopt_result_to_string(nlopt_result(r));
    }
  }
  os << ")";
  out.text = os.str();
  return out;
}

}  // namespace gts
