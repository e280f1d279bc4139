#include "tune/ipopt_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cstdio>
#include <mutex>
#include <random>
#include <sstream>

#include "tune/lagrangian_hessian.hpp"
#include "tune/smooth_nlp.hpp"
#include "tune/trust_region.hpp"

namespace gts {

namespace {

using Ipopt::Index;
using Ipopt::Number;

// Ipopt 3.11's MUMPS interface is not thread-safe (MUMPS keeps Fortran globals; Ipopt 3.14
// put a mutex around it): the solves of runs on several threads (a Pareto front's sweeps side
// by side, model/parallel.hpp) take turns here. So the Ipopt multistart stays sequential.
std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

class TuneTnlp : public Ipopt::TNLP {
 public:
  TuneTnlp(const SmoothNlp& nlp, std::vector<double> x0, const SolverControl& control,
           const Stopwatch& clock, std::string stage, long* gradient_evals, long* evals_so_far,
           const BestTracker& tracker, bool exact_hessian)
      : nlp_(nlp),
        x0_(std::move(x0)),
        control_(control),
        clock_(clock),
        stage_(std::move(stage)),
        gradient_evals_(gradient_evals),
        evals_(evals_so_far),
        tracker_(tracker),
        exact_hessian_(exact_hessian),
        lo_(nlp.lower()),
        hi_(nlp.upper()) {}

  // Trust-region subproblem: the design variables boxed to [lo, hi] (inside the unit box),
  // and the objective multiplied by `scale` (Ipopt sees scale·f; the minimiser is the same).
  void set_box(std::vector<double> lo, std::vector<double> hi) {
    lo_ = std::move(lo);
    hi_ = std::move(hi);
  }
  void set_objective_scale(double scale) { obj_scale_ = scale; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = nlp_.n();
    m = nlp_.m();
    nnz_jac_g = n * m;
    nnz_h_lag = exact_hessian_ ? n * (n + 1) / 2 : 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = lo_[size_t(i)];
      x_u[i] = hi_[size_t(i)];
    }
    for (Index j = 0; j < m; ++j) {
      g_l[j] = -1e19;
      g_u[j] = 0.0;
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (Index i = 0; i < n; ++i) x[i] = x0_[size_t(i)];
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    if (!values(n, x)) return false;
    f = obj_scale_ * f_;
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    if (!derivatives(n, x)) return false;
    for (Index i = 0; i < n; ++i) grad[i] = obj_scale_ * grad_[size_t(i)];
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    if (!values(n, x)) return false;
    std::copy(g_.begin(), g_.begin() + m, g);
    return true;
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* iRow, Index* jCol,
                  Number* values_out) override {
    if (!values_out) {
      for (Index r = 0; r < m; ++r)
        for (Index i = 0; i < n; ++i) {
          iRow[r * n + i] = r;
          jCol[r * n + i] = i;
        }
      return true;
    }
    if (!derivatives(n, x)) return false;
    std::copy(jac_.begin(), jac_.end(), values_out);
    return true;
  }
  // ∇²L by central differences of the exact ∇L (tune/lagrangian_hessian.hpp): the dense
  // lower triangle, packed by rows. Ipopt sees obj_scale·f, so σ is scaled with it.
  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index m, const Number* lambda,
              bool, Index nele_hess, Index* iRow, Index* jCol, Number* values_out) override {
    if (!exact_hessian_) return false;
    if (!values_out) {
      Index k = 0;
      for (Index i = 0; i < n; ++i)
        for (Index j = 0; j <= i; ++j, ++k) {
          iRow[k] = i;
          jCol[k] = j;
        }
      return k == nele_hess;
    }
    if (m != nlp_.m()) return false;
    *gradient_evals_ += 2 * n;
    return lagrangian_hessian_fd(nlp_, x, obj_scale_ * obj_factor, lambda, values_out);
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    x_final_.assign(x, x + n);
    obj_final_ = obj;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj, Number inf_pr, Number,
                             Number, Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    if (control_.progress) {
      Progress pr;
      pr.stage = stage_;
      pr.iteration = iter;
      pr.evaluations = *evals_ + value_evals_;
      pr.objective = tracker_.best_objective();
      pr.current = obj;
      pr.violation = inf_pr;
      pr.elapsed = clock_.seconds();
      control_.progress(pr);
    }
    return !control_.interrupted();
  }

  Ipopt::SolverReturn status() const { return status_; }
  const std::vector<double>& x_final() const { return x_final_; }
  long iterations() const { return iterations_; }
  long value_evaluations() const { return value_evals_; }

 private:
  bool same(const std::vector<double>& a, Index n, const Number* x) const {
    if (a.size() != size_t(n)) return false;
    for (Index i = 0; i < n; ++i)
      if (a[size_t(i)] != x[i]) return false;
    return true;
  }
  bool values(Index n, const Number* x) {
    if (same(xv_, n, x)) return ok_v_;
    if (same(xd_, n, x)) return ok_d_;
    xv_.assign(x, x + n);
    g_.resize(size_t(nlp_.m()));
    ok_v_ = nlp_.eval(x, f_, g_.data());
    ++value_evals_;
    return ok_v_;
  }
  bool derivatives(Index n, const Number* x) {
    if (same(xd_, n, x)) return ok_d_;
    xd_.assign(x, x + n);
    xv_.clear();
    g_.resize(size_t(nlp_.m()));
    grad_.resize(size_t(n));
    jac_.resize(size_t(nlp_.m()) * size_t(n));
    ok_d_ = nlp_.eval_derivatives(x, f_, grad_.data(), g_.data(), jac_.data());
    ++*gradient_evals_;
    return ok_d_;
  }

  const SmoothNlp& nlp_;
  std::vector<double> x0_;
  const SolverControl& control_;
  const Stopwatch& clock_;
  std::string stage_;
  long* gradient_evals_;
  long* evals_;
  const BestTracker& tracker_;
  bool exact_hessian_ = false;
  std::vector<double> lo_, hi_;
  double obj_scale_ = 1.0;
  std::vector<double> xv_, xd_, g_, grad_, jac_, x_final_;
  double f_ = 0;
  bool ok_v_ = false, ok_d_ = false;
  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
  double obj_final_ = 0;
  long iterations_ = 0, value_evals_ = 0;
};

bool converged(Ipopt::SolverReturn s) {
  return s == Ipopt::SUCCESS || s == Ipopt::STOP_AT_ACCEPTABLE_POINT;
}

const char* status_name(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS:
      return "success";
    case Ipopt::MAXITER_EXCEEDED:
      return "max_iter";
    case Ipopt::CPUTIME_EXCEEDED:
      return "cpu_time";
    case Ipopt::STOP_AT_TINY_STEP:
      return "tiny_step";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      return "acceptable";
    case Ipopt::LOCAL_INFEASIBILITY:
      return "local_infeasibility";
    case Ipopt::USER_REQUESTED_STOP:
      return "user_stop";
    case Ipopt::DIVERGING_ITERATES:
      return "diverging";
    case Ipopt::RESTORATION_FAILURE:
      return "restoration_failure";
    case Ipopt::ERROR_IN_STEP_COMPUTATION:
      return "error_in_step";
    case Ipopt::INVALID_NUMBER_DETECTED:
      return "invalid_number";
    case Ipopt::TOO_FEW_DEGREES_OF_FREEDOM:
      return "too_few_dof";
    case Ipopt::INTERNAL_ERROR:
      return "internal_error";
    default:
      return "unassigned";
  }
}

struct StartRun {
  Ipopt::SolverReturn status = Ipopt::UNASSIGNED;
  std::vector<double> x;  // final point (empty: none)
  long iterations = 0;
  long value_evaluations = 0;
  std::string note;  // trust-region summary
};

// One Ipopt solve from x0 on the whole box.
StartRun plain_start(const SmoothNlp& nlp, Ipopt::IpoptApplication& app,
                     const std::vector<double>& x0, const SolverControl& control,
                     const Stopwatch& clock, const std::string& stage, long* gradient_evals,
                     long* value_evals, const BestTracker& tracker, bool exact_hessian) {
  StartRun r;
  Ipopt::SmartPtr<TuneTnlp> tnlp = new TuneTnlp(nlp, x0, control, clock, stage, gradient_evals,
                                                value_evals, tracker, exact_hessian);
  {
    std::lock_guard<std::mutex> lock(ipopt_mutex());
    app.OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
  }
  r.status = tnlp->status();
  r.x = tnlp->x_final();
  r.iterations = tnlp->iterations();
  r.value_evaluations = tnlp->value_evaluations();
  return r;
}

// Trust region around Ipopt (tune/trust_region.hpp, run_trust_region): each subproblem is
// solved by Ipopt from x_k with at most solver.trust.inner_iter iterations and the objective scaled
// to 1 at x_k; Ipopt's convergence is the subproblem's; at most solver.ipopt.max_iter Ipopt
// iterations in all. Why a trust region: the comment of run_trust_region.
StartRun trust_region_start(const SmoothNlp& nlp, Ipopt::IpoptApplication& app,
                            const std::vector<double>& x0, const TuneProblem& p,
                            const SolverControl& control, const Stopwatch& clock,
                            const std::string& stage, long* gradient_evals, long* value_evals,
                            const BestTracker& tracker) {
  StartRun r;
  std::vector<double> x = x0;
  double f = 0, v = 0;
  if (!smooth_merit(nlp, x, f, v)) return r;
  TrustLoopOptions o;
  o.radius = p.solver.trust.radius;
  o.print_level = p.solver.print_level;  // with Ipopt's own output, on stdout
  auto solve = [&](const TrustBox& box, const std::vector<double>& xk, double fk, long budget) {
    Ipopt::SmartPtr<TuneTnlp> tnlp =
        new TuneTnlp(nlp, xk, control, clock, stage, gradient_evals, value_evals, tracker,
                     p.solver.ipopt.hessian == "exact_fd");
    tnlp->set_box(box.lo, box.hi);
    tnlp->set_objective_scale(1.0 / std::max(std::abs(fk), 1e-12));
    app.Options()->SetIntegerValue("max_iter", int(budget));
    {
      std::lock_guard<std::mutex> lock(ipopt_mutex());
      app.OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
    }
    r.iterations += std::max(1L, tnlp->iterations());
    r.value_evaluations += tnlp->value_evaluations();
    TrustSubproblem s;
    s.x = tnlp->x_final();
    s.met_tolerances = converged(tnlp->status());
    s.status = "Ipopt status " + std::to_string(int(tnlp->status()));
    return s;
  };
  const TrustRegionResult tr = run_trust_region(
      nlp, x, f, v, o, p.solver.trust.inner_iter, solve,
      [&] { return long(p.solver.ipopt.max_iter) - r.iterations; },
      [&] { return control.interrupted(); });
  r.x = x;
  r.status = tr.end == TrustRegionEnd::converged          ? Ipopt::SUCCESS
             : tr.end == TrustRegionEnd::interrupted      ? Ipopt::USER_REQUESTED_STOP
             : tr.end == TrustRegionEnd::radius_underflow ? Ipopt::STOP_AT_TINY_STEP
                                                          : Ipopt::MAXITER_EXCEEDED;
  r.note = tr.note();
  return r;
}

}  // namespace

struct IpoptLocalStage::Impl {
  const TuneProblem& p;
  const SmoothNlp nlp;
  std::mt19937_64 rng;
  std::uniform_real_distribution<double> uni{0.0, 1.0};
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  bool initialised = false;

  explicit Impl(const TuneProblem& problem)
      : p(problem), nlp(problem, objective_references(problem)), rng(problem.solver.seed) {}
  std::vector<double> random_u() {
    std::vector<double> u(static_cast<size_t>(p.design.num_free()));
    for (auto& v : u) v = uni(rng);
    return u;
  }
};

IpoptLocalStage::IpoptLocalStage(const TuneProblem& p) : impl_(std::make_unique<Impl>(p)) {
  const IpoptOptions& o = p.solver.ipopt;
  Ipopt::SmartPtr<Ipopt::IpoptApplication>& app = impl_->app;
  app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", std::clamp(p.solver.print_level, 0, 12));
  app->Options()->SetStringValue("hessian_approximation",
                                 o.hessian == "exact_fd" ? "exact" : "limited-memory");
  app->Options()->SetStringValue("mu_strategy", o.mu_strategy);
  // Hundreds of rows share each epigraph variable: with the default initial barrier
  // parameter (0.1) their barrier terms outweigh the objective and push the iterates away
  // to large s first; start with a small one.
  app->Options()->SetNumericValue("mu_init", o.mu_init);
  app->Options()->SetNumericValue("tol", o.tol);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-7);
  app->Options()->SetNumericValue("acceptable_tol", 1e-5);
  app->Options()->SetIntegerValue("max_iter", o.max_iter);
  if (p.solver.trust.radius > 0) {
    // Each subproblem starts at the current point: do not move it into the box's interior
    // by more than a sliver (the default push, 1e-2, is larger than the epigraph variable).
    app->Options()->SetNumericValue("bound_push", 1e-8);
    app->Options()->SetNumericValue("bound_frac", 1e-8);
  }
  std::lock_guard<std::mutex> lock(ipopt_mutex());
  impl_->initialised = app->Initialize() == Ipopt::Solve_Succeeded;
}

IpoptLocalStage::~IpoptLocalStage() = default;

bool IpoptLocalStage::initialised() const { return impl_->initialised; }

std::string IpoptLocalStage::settings() const {
  const SolverOptions& s = impl_->p.solver;
  std::ostringstream desc;
  desc << "ipopt (" << (s.ipopt.hessian == "exact_fd" ? "exact_fd" : "limited-memory")
       << " Hessian, mu_strategy " << s.ipopt.mu_strategy
       << ", forward-sensitivity gradients, RK4 dt = " << s.smooth.rk4_dt << " s";
  if (s.trust.radius > 0)
    desc << ", trust region from radius " << s.trust.radius << ", " << s.trust.inner_iter
         << " iterations per subproblem";
  desc << ")";
  return desc.str();
}

StageResult IpoptLocalStage::run(const StageContext& c, std::vector<std::vector<double>>& starts) {
  Impl& m = *impl_;
  const TuneProblem& p = m.p;
  const int nd = p.design.num_free();
  const bool trust = p.solver.trust.radius > 0;
  const bool exact_hessian = p.solver.ipopt.hessian == "exact_fd";
  while (int(starts.size()) < p.solver.ipopt.multistart) starts.push_back(m.random_u());
  StageResult out;
  std::ostringstream desc;
  bool any_converged = false;
  long value_evals = 0;
  for (size_t k = 0; k < starts.size() && !c.control.interrupted(); ++k) {
    std::vector<double> u = starts[k];
    std::vector<double> x0;
    int tries = 0;
    while (!m.nlp.start_point(u, x0) && ++tries < 20) u = m.random_u();
    if (tries >= 20) continue;
    std::ostringstream stage;
    stage << "ipopt start " << k + 1 << "/" << starts.size();
    const StartRun run =
        trust ? trust_region_start(m.nlp, *m.app, x0, p, c.control, c.clock, stage.str(),
                                   &out.gradient_evaluations, &value_evals, c.tracker)
              : plain_start(m.nlp, *m.app, x0, c.control, c.clock, stage.str(),
                            &out.gradient_evaluations, &value_evals, c.tracker, exact_hessian);
    value_evals += run.value_evaluations;
    out.iterations += run.iterations;
    desc << (k ? ", " : " ") << status_name(run.status) << " (" << run.iterations << " it";
    if (!run.note.empty()) desc << ", " << run.note;
    if (!run.x.empty()) {
      const DesignEvaluation& e = c.eval(run.x.data(), nd);
      any_converged |= converged(run.status);
      desc << ", " << (e.feasible ? "feasible " : "infeasible ") << e.objective;
    }
    desc << ")";
  }
  out.text = desc.str();
  out.evaluations = value_evals;
  out.interrupted = c.control.interrupted();
  if (!any_converged) {
    out.status = Status::not_converged;
    out.message = "no Ipopt start converged within solver.max_iter iterations";
  }
  return out;
}

}  // namespace gts
