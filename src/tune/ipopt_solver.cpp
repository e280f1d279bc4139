#include "tune/ipopt_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <random>
#include <sstream>

#include "tune/smooth_nlp.hpp"

namespace gts::tune {

namespace {

using Ipopt::Index;
using Ipopt::Number;

class TuneTnlp : public Ipopt::TNLP {
 public:
  TuneTnlp(const SmoothNlp& nlp, std::vector<double> x0, const SolverControl& control,
           const Stopwatch& clock, std::string stage, long* gradient_evals, long* evals_so_far,
           const BestTracker& tracker)
      : nlp_(nlp), x0_(std::move(x0)), control_(control), clock_(clock), stage_(std::move(stage)),
        gradient_evals_(gradient_evals), evals_(evals_so_far), tracker_(tracker) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = nlp_.n();
    m = nlp_.m();
    nnz_jac_g = n * m;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    const auto lo = nlp_.lower(), hi = nlp_.upper();
    for (Index i = 0; i < n; ++i) {
      x_l[i] = lo[size_t(i)];
      x_u[i] = hi[size_t(i)];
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
    f = f_;
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    if (!derivatives(n, x)) return false;
    std::copy(grad_.begin(), grad_.end(), grad);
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
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    x_final_.assign(x, x + n);
    obj_final_ = obj;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj, Number inf_pr, Number,
                             Number, Number, Number, Number, Number, Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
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
    case Ipopt::SUCCESS: return "success";
    case Ipopt::MAXITER_EXCEEDED: return "max_iter";
    case Ipopt::CPUTIME_EXCEEDED: return "cpu_time";
    case Ipopt::STOP_AT_TINY_STEP: return "tiny_step";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return "acceptable";
    case Ipopt::LOCAL_INFEASIBILITY: return "local_infeasibility";
    case Ipopt::USER_REQUESTED_STOP: return "user_stop";
    case Ipopt::DIVERGING_ITERATES: return "diverging";
    case Ipopt::RESTORATION_FAILURE: return "restoration_failure";
    case Ipopt::ERROR_IN_STEP_COMPUTATION: return "error_in_step";
    case Ipopt::INVALID_NUMBER_DETECTED: return "invalid_number";
    case Ipopt::TOO_FEW_DEGREES_OF_FREEDOM: return "too_few_dof";
    case Ipopt::INTERNAL_ERROR: return "internal_error";
    default: return "unassigned";
  }
}

}  // namespace

SolverOutcome solve_ipopt(const TuneProblem& p, const SolverControl& control, BestTracker& tracker,
                          const std::vector<double>* start) {
  SolverOutcome out;
  Stopwatch clock;
  const SmoothNlp nlp(p, objective_references(p));
  UnitEvaluator eval(p, tracker);
  const int nd = p.design.num_free();
  std::mt19937_64 rng(p.solver.seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  auto random_u = [&]() {
    std::vector<double> u(static_cast<size_t>(nd));
    for (auto& v : u) v = uni(rng);
    return u;
  };
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", std::clamp(p.solver.print_level, 0, 12));
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetStringValue("mu_strategy", p.solver.mu_strategy);
  // Hundreds of rows share each epigraph variable: with the default initial barrier
  // parameter (0.1) their barrier terms outweigh the objective and push the iterates away
  // to large s first; start with a small one.
  app->Options()->SetNumericValue("mu_init", 1e-4);
  app->Options()->SetNumericValue("tol", p.solver.tol);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-7);
  app->Options()->SetNumericValue("acceptable_tol", 1e-5);
  app->Options()->SetIntegerValue("max_iter", p.solver.max_iter);
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    out.status = Status::not_converged;
    out.message = "Ipopt could not be initialised";
    return out;
  }
  // Starting points: the warm start (or design.initial) first; then the best distinct points
  // of the screening of the box, or seeded random points without screening.
  std::vector<std::vector<double>> starts;
  const bool explicit_start = start || p.initial_values;
  if (explicit_start || p.solver.screen_points <= 0)
    starts.push_back(p.design.unit_from_values(start ? *start
                                               : p.initial_values ? *p.initial_values
                                                                  : p.design.center_values()));
  // The screening has its own tracker: the result is the best of Ipopt's final points only.
  BestTracker screen_tracker;
  UnitEvaluator screen(p, screen_tracker);
  if (p.solver.screen_points > 0 && nd > 0) {
    screen_unit_box(screen, nd, p.solver.screen_points, p.solver.seed, control);
    for (auto& u : best_distinct(screen.archive(), p.solver.multistart - int(starts.size()), 0.1))
      starts.push_back(std::move(u));
  }
  while (int(starts.size()) < p.solver.multistart) starts.push_back(random_u());
  const long screen_evals = screen.evaluations();
  std::ostringstream desc;
  desc << "ipopt (limited-memory Hessian, mu_strategy " << p.solver.mu_strategy
       << ", forward-sensitivity gradients, RK4 dt = " << p.solver.rk4_dt << " s) × "
       << starts.size() << " starts";
  if (p.solver.screen_points > 0) {
    long nf = 0;
    for (const auto& a : screen.archive()) nf += a.feasible ? 1 : 0;
    desc << " from a screening of " << screen_evals << " designs (" << nf << " feasible";
    if (screen_tracker.best_feasible()) desc << ", best " << screen_tracker.best_feasible()->objective;
    desc << ")";
  }
  desc << "; status per start:";
  bool any_converged = false;
  long value_evals = 0;
  for (size_t k = 0; k < starts.size() && !control.interrupted(); ++k) {
    std::vector<double> u = starts[k];
    std::vector<double> x0;
    int tries = 0;
    while (!nlp.start_point(u, x0) && ++tries < 20) u = random_u();
    if (tries >= 20) continue;
    std::ostringstream stage;
    stage << "ipopt start " << k + 1 << "/" << starts.size();
    Ipopt::SmartPtr<TuneTnlp> tnlp = new TuneTnlp(nlp, x0, control, clock, stage.str(),
                                                  &out.gradient_evaluations, &value_evals, tracker);
    app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
    value_evals += tnlp->value_evaluations();
    out.iterations += tnlp->iterations();
    desc << (k ? ", " : " ") << status_name(tnlp->status()) << " (" << tnlp->iterations() << " it";
    if (!tnlp->x_final().empty()) {
      const DesignEvaluation& e = eval(tnlp->x_final().data(), nd);
      any_converged |= converged(tnlp->status());
      desc << ", " << (e.feasible ? "feasible " : "infeasible ") << e.objective;
    }
    desc << ")";
  }
  out.solver = desc.str();
  out.evaluations = screen_evals + eval.evaluations() + value_evals;
  if (control.interrupted()) {
    out.status = Status::interrupted;
    out.message = "interrupted; the best design so far is kept";
  } else if (!any_converged) {
    out.status = Status::not_converged;
    out.message = "no Ipopt start converged within solver.max_iter iterations";
  }
  if (const DesignEvaluation* b = tracker.best()) out.values = b->design.values;
  return out;
}

}  // namespace gts::tune
