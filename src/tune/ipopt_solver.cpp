#include "tune/ipopt_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cstdio>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "model/bytes.hpp"
#include "model/parallel.hpp"
#include "model/process_map.hpp"
#include "tune/lagrangian_hessian.hpp"
#include "tune/smooth_nlp.hpp"
#include "tune/trust_region.hpp"

namespace gts {

namespace {

using Ipopt::Index;
using Ipopt::Number;

// Ipopt 3.11's MUMPS interface is not thread-safe (MUMPS keeps Fortran globals; Ipopt 3.14
// put a mutex around it), so every call into Ipopt — creating, initialising and destroying an
// IpoptApplication, setting its options, OptimizeTNLP — holds this one lock: at most one
// thread is ever inside Ipopt or MUMPS. But a solve gives the lock up while Ipopt calls back
// TuneTnlp's evaluations (eval_f, eval_grad_f, eval_g, eval_jac_g, eval_h: the forward-
// sensitivity RK4 of the design, about 60 % of a solve's time; EvaluatingUnlocked below;
// not for the callbacks its cache answers, which would only hand the lock over for nothing),
// so the multistarts (IpoptLocalStage::run) and a Pareto front's sweeps side by side
// (model/parallel.hpp) evaluate on every core while their Ipopt steps take turns here.
// Interleaving the solves of different applications (each with its own MUMPS instance) is
// what a single thread running several solves one step at a time would do; MUMPS supports
// several instances in one process. Where the process allows it (`gts tune`), the multistarts
// run in processes of their own instead (model/process_map.hpp), which share no lock.
std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

// Releases the Ipopt lock of the solve running on this thread (`held`: its lock, or null
// outside a solve) for the scope of an evaluation callback, and takes it back when the scope
// ends — also when the evaluation throws, so Ipopt's own code (which catches the exception)
// runs holding the lock again.
class EvaluatingUnlocked {
 public:
  explicit EvaluatingUnlocked(std::unique_lock<std::mutex>* held)
      : held_(held && held->owns_lock() ? held : nullptr) {
    if (held_) held_->unlock();
  }
  ~EvaluatingUnlocked() {
    if (held_) held_->lock();
  }
  EvaluatingUnlocked(const EvaluatingUnlocked&) = delete;
  EvaluatingUnlocked& operator=(const EvaluatingUnlocked&) = delete;

 private:
  std::unique_lock<std::mutex>* held_;
};

class TuneTnlp : public Ipopt::TNLP {
 public:
  // `gradient_evals`: the start's counter of derivative evaluations (this solve adds to it);
  // `evals_before`: the start's value evaluations before this solve (for the progress).
  TuneTnlp(const SmoothNlp& nlp, std::vector<double> x0, const SolverControl& control,
           const Stopwatch& clock, std::string stage, long* gradient_evals, long evals_before,
           const BestTracker& tracker, bool exact_hessian)
      : nlp_(nlp),
        x0_(std::move(x0)),
        control_(control),
        clock_(clock),
        stage_(std::move(stage)),
        gradient_evals_(gradient_evals),
        evals_before_(evals_before),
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
  // The lock of the solve under way (optimize below), given up during evaluations; null after.
  void hold(std::unique_lock<std::mutex>* lock) { held_ = lock; }
  // With other solves running side by side: at a new point, evaluate the derivatives right
  // after the values, in the same unlocked stretch. Ipopt asks for them at nearly every
  // point whose values it asked for (the trial point accepted by the line search), but only
  // after a short step of its own in between: two stretches of evaluation per iteration, the
  // first short, leave another solve's long Ipopt step (factorisation and solves) too little
  // room and made the solves wait for each other. The speculative result is used exactly as
  // an evaluation made when Ipopt asks (derivatives() below; the same values, the same
  // count), and dropped, uncounted, when it asks for another point instead: the results and
  // counts do not depend on it.
  void set_speculate(bool on) { speculate_ = on; }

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
    EvaluatingUnlocked unlocked(held_);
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
  // Called inside Ipopt, so holding the Ipopt lock: the progress calls of starts on several
  // threads come one at a time. The tracker is only read (the starts' designs are offered to
  // it after the parallel part).
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj, Number inf_pr, Number,
                             Number, Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    if (control_.progress) {
      Progress pr;
      pr.stage = stage_;
      pr.iteration = iter;
      pr.evaluations = evals_before_ + value_evals_;  // this start's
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
    EvaluatingUnlocked unlocked(held_);
    ok_v_ = nlp_.eval(x, f_, g_.data());
    ++value_evals_;
    if (ok_v_ && speculate_) {
      sx_.assign(x, x + n);
      sg_.resize(size_t(nlp_.m()));
      sgrad_.resize(size_t(n));
      sjac_.resize(size_t(nlp_.m()) * size_t(n));
      ok_s_ = nlp_.eval_derivatives(x, sf_, sgrad_.data(), sg_.data(), sjac_.data());
    }
    return ok_v_;
  }
  bool derivatives(Index n, const Number* x) {
    if (same(xd_, n, x)) return ok_d_;
    xd_.assign(x, x + n);
    xv_.clear();
    g_.resize(size_t(nlp_.m()));
    grad_.resize(size_t(n));
    jac_.resize(size_t(nlp_.m()) * size_t(n));
    if (same(sx_, n, x)) {  // the speculative evaluation, as if made now
      f_ = sf_;
      g_.swap(sg_);
      grad_.swap(sgrad_);
      jac_.swap(sjac_);
      ok_d_ = ok_s_;
    } else {
      EvaluatingUnlocked unlocked(held_);
      ok_d_ = nlp_.eval_derivatives(x, f_, grad_.data(), g_.data(), jac_.data());
    }
    sx_.clear();
    ++*gradient_evals_;
    return ok_d_;
  }

  const SmoothNlp& nlp_;
  std::vector<double> x0_;
  const SolverControl& control_;
  const Stopwatch& clock_;
  std::string stage_;
  long* gradient_evals_;
  long evals_before_ = 0;
  const BestTracker& tracker_;
  bool exact_hessian_ = false;
  std::unique_lock<std::mutex>* held_ = nullptr;
  bool speculate_ = false;
  std::vector<double> sx_, sg_, sgrad_, sjac_;  // the speculative derivatives at sx_
  double sf_ = 0;
  bool ok_s_ = false;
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
  bool ran = false;  // false: skipped (the interrupt came before it)
  Ipopt::SolverReturn status = Ipopt::UNASSIGNED;
  std::vector<double> x;  // final point (empty: none)
  long iterations = 0;
  long value_evaluations = 0;
  long gradient_evaluations = 0;
  std::string note;  // trust-region summary
};

// A StartRun as bytes and back, for a start run in a process of its own (process_map): its
// fields in one order for both.
template <class F>
void for_each_field(StartRun& r, F&& f) {
  f(r.ran);
  f(r.status);
  f(r.x);
  f(r.iterations);
  f(r.value_evaluations);
  f(r.gradient_evaluations);
  f(r.note);
}

std::string encode(StartRun r) {
  Bytes b;
  for_each_field(r, [&](auto& v) { b.put(v); });
  return std::move(b).str();
}

StartRun decode(const std::string& s) {
  StartRun r;
  BytesReader in(s);
  for_each_field(r, [&](auto& v) { in.get(v); });
  return r;
}

// An IpoptApplication with the problem's options (solver.ipopt.*), created, initialised and
// destroyed holding ipopt_mutex(). One per start: the starts on several threads share no
// Ipopt state, and the trust region's max_iter per subproblem is the start's own.
class IpoptApp {
 public:
  // `concurrent`: other solves may run side by side (TuneTnlp::set_speculate).
  explicit IpoptApp(const TuneProblem& p, bool concurrent = false) : concurrent_(concurrent) {
    const IpoptOptions& o = p.solver.ipopt;
    std::lock_guard<std::mutex> lock(ipopt_mutex());
    app_ = IpoptApplicationFactory();
    Ipopt::SmartPtr<Ipopt::OptionsList> opt = app_->Options();
    opt->SetStringValue("sb", "yes");
    opt->SetIntegerValue("print_level", std::clamp(p.solver.print_level, 0, 12));
    opt->SetStringValue("hessian_approximation",
                        o.hessian == "exact_fd" ? "exact" : "limited-memory");
    opt->SetStringValue("mu_strategy", o.mu_strategy);
    // Hundreds of rows share each epigraph variable: with the default initial barrier
    // parameter (0.1) their barrier terms outweigh the objective and push the iterates away
    // to large s first; start with a small one.
    opt->SetNumericValue("mu_init", o.mu_init);
    opt->SetNumericValue("tol", o.tol);
    opt->SetNumericValue("constr_viol_tol", 1e-7);
    opt->SetNumericValue("acceptable_tol", 1e-5);
    opt->SetIntegerValue("max_iter", o.max_iter);
    if (p.solver.trust.radius > 0) {
      // Each subproblem starts at the current point: do not move it into the box's interior
      // by more than a sliver (the default push, 1e-2, is larger than the epigraph variable).
      opt->SetNumericValue("bound_push", 1e-8);
      opt->SetNumericValue("bound_frac", 1e-8);
    }
    initialised_ = app_->Initialize() == Ipopt::Solve_Succeeded;
  }
  ~IpoptApp() {
    std::lock_guard<std::mutex> lock(ipopt_mutex());
    app_ = nullptr;  // (with it the last solve's TNLP and MUMPS instance)
  }
  IpoptApp(const IpoptApp&) = delete;
  IpoptApp& operator=(const IpoptApp&) = delete;

  bool initialised() const { return initialised_; }

  // Solves `tnlp` (max_iter > 0: that iteration limit from now on) holding ipopt_mutex() but
  // while tnlp evaluates.
  void optimize(const Ipopt::SmartPtr<TuneTnlp>& tnlp, int max_iter = 0) {
    std::unique_lock<std::mutex> lock(ipopt_mutex());
    struct Hold {
      TuneTnlp& t;
      Hold(TuneTnlp& tt, std::unique_lock<std::mutex>* l) : t(tt) { t.hold(l); }
      ~Hold() { t.hold(nullptr); }
    } hold(*tnlp, &lock);
    tnlp->set_speculate(concurrent_);
    if (max_iter > 0) app_->Options()->SetIntegerValue("max_iter", max_iter);
    app_->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
  }

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  bool initialised_ = false;
  bool concurrent_ = false;
};

// One Ipopt solve from x0 on the whole box.
StartRun plain_start(const SmoothNlp& nlp, IpoptApp& app, const std::vector<double>& x0,
                     const SolverControl& control, const Stopwatch& clock, const std::string& stage,
                     const BestTracker& tracker, bool exact_hessian) {
  StartRun r;
  Ipopt::SmartPtr<TuneTnlp> tnlp = new TuneTnlp(nlp, x0, control, clock, stage,
                                                &r.gradient_evaluations, 0, tracker, exact_hessian);
  app.optimize(tnlp);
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
StartRun trust_region_start(const SmoothNlp& nlp, IpoptApp& app, const std::vector<double>& x0,
                            const TuneProblem& p, const SolverControl& control,
                            const Stopwatch& clock, const std::string& stage,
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
        new TuneTnlp(nlp, xk, control, clock, stage, &r.gradient_evaluations, r.value_evaluations,
                     tracker, p.solver.ipopt.hessian == "exact_fd");
    tnlp->set_box(box.lo, box.hi);
    tnlp->set_objective_scale(1.0 / std::max(std::abs(fk), 1e-12));
    app.optimize(tnlp, int(budget));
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
  impl_->initialised = IpoptApp(p).initialised();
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

// The starts on the cores (model/parallel.hpp): everything sequential first — the random
// points completing `starts`, then each start's point for the smooth program, with the
// random redraws where a start cannot be evaluated, in the order the serial loop drew them —
// then one Ipopt solve (or trust region) per start, each on an application of its own and
// into its own slot (its counters; its progress shows its own evaluations), and last the
// slots combined in start order as the serial loop did: the counts summed, the text, the
// re-evaluation of each final design (c.eval, feeding the tracker, which the starts only
// read). So the result does not depend on the thread count. With solver.print_level > 0 the
// starts run one after another (Ipopt's iteration logs would interleave).
StageResult IpoptLocalStage::run(const StageContext& c, std::vector<std::vector<double>>& starts) {
  Impl& m = *impl_;
  const TuneProblem& p = m.p;
  const int nd = p.design.num_free();
  const bool trust = p.solver.trust.radius > 0;
  const bool exact_hessian = p.solver.ipopt.hessian == "exact_fd";
  while (int(starts.size()) < p.solver.ipopt.multistart) starts.push_back(m.random_u());
  const size_t ns = starts.size();
  // Each start's point x0 (one value evaluation each, side by side), then the redraws.
  std::vector<std::vector<double>> x0(ns);
  std::vector<char> have_x0(ns, 0);
  // (None once interrupted: the stage then stops at once.)
  parallel_for(ns, [&](size_t k) {
    if (!c.control.interrupted()) have_x0[k] = m.nlp.start_point(starts[k], x0[k]);
  });
  for (size_t k = 0; k < ns; ++k) {
    if (have_x0[k] || c.control.interrupted()) continue;
    int tries = 1;  // the first, above
    std::vector<double> u;
    do u = m.random_u();
    while (!(have_x0[k] = m.nlp.start_point(u, x0[k])) && ++tries < 20);
  }
  const int workers = p.solver.print_level > 0 ? 1 : default_workers();
  std::vector<StartRun> runs(ns);
  // One start, on an application of its own; `concurrent`: other solves run side by side in
  // this process (TuneTnlp::set_speculate); in a child of process_map the start keeps quiet.
  auto run_start = [&](size_t k, bool concurrent) {
    StartRun r;
    if (!have_x0[k] || c.control.interrupted()) return r;
    std::ostringstream stage;
    stage << "ipopt start " << k + 1 << "/" << ns;
    SolverControl control = c.control;
    if (in_process_task()) control.progress = nullptr;
    IpoptApp app(p, concurrent);
    r = trust ? trust_region_start(m.nlp, app, x0[k], p, control, c.clock, stage.str(), c.tracker)
              : plain_start(m.nlp, app, x0[k], control, c.clock, stage.str(), c.tracker,
                            exact_hessian);
    r.ran = true;
    return r;
  };
  // The starts in processes of their own where the process allows it (model/process_map.hpp:
  // `gts tune`): MUMPS takes one lock per process, so on threads their Ipopt steps take turns.
  // Else on threads: their evaluations side by side, their Ipopt steps under the lock (other
  // solves side by side: this stage's on several threads, or another run's, a Pareto front's
  // sweeps).
  const std::optional<std::vector<std::string>> in_processes = process_map(
      ns, [&](size_t k) { return encode(run_start(k, false)); }, workers);
  if (in_processes) {
    for (size_t k = 0; k < ns; ++k) runs[k] = decode((*in_processes)[k]);
  } else {
    const bool concurrent = (workers > 1 && ns > 1) || in_parallel_region();
    parallel_for(
        ns, [&](size_t k) { runs[k] = run_start(k, concurrent); }, workers);
  }
  StageResult out;
  std::ostringstream desc;
  bool any_converged = false;
  long value_evals = 0;
  for (size_t k = 0; k < ns; ++k) {
    if (!have_x0[k]) continue;  // no evaluable point in 20 tries
    const StartRun& run = runs[k];
    if (!run.ran) break;  // the interrupt came before it (and stops the later ones)
    value_evals += run.value_evaluations;
    out.gradient_evaluations += run.gradient_evaluations;
    out.iterations += run.iterations;
    desc << (k ? ", " : " ") << status_name(run.status) << " (" << run.iterations << " it";
    if (!run.note.empty()) desc << ", " << run.note;
    if (!run.x.empty()) {
      const DesignEvaluation& e = c.eval(run.x.data(), nd);
      any_converged |= converged(run.status);
      desc << ", " << (e.feasible ? "feasible " : "infeasible ") << e.objective;
    }
    desc << ")";
    if (run.status == Ipopt::USER_REQUESTED_STOP) break;  // interrupted: the serial loop's end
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
