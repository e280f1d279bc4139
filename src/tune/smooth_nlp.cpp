#include "tune/smooth_nlp.hpp"

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/contact_stability.hpp"
#include "analysis/rest_analysis.hpp"
#include "model/errors.hpp"
#include "model/parallel.hpp"
#include "tune/evaluate.hpp"
#include "tune/sensitivity.hpp"

namespace gts {

namespace {
constexpr double kIaeEps = 1e-9;  // smoothing of |e| in the IAE [rad]
constexpr int kMaxVars = 16;

double settling_limit(const TuneProblem& p) {
  for (const auto& c : p.constraints)
    if (c.metric == TuneMetric::settling_time) return c.limit;
  return p.t_final;
}
}  // namespace

std::vector<double> objective_references(const TuneProblem& p) {
  const DesignEvaluation b = evaluate_design(p, baseline_design(p));
  std::vector<double> refs;
  for (const auto& t : p.objective) {
    const double v = b.metric(t.metric);
    refs.push_back(v > 0 && std::isfinite(v) ? v : 1.0);
  }
  return refs;
}

SmoothNlp::SmoothNlp(const TuneProblem& p, std::vector<double> refs)
    : p_(p), refs_(std::move(refs)) {
  n_design_ = p.design.num_free();
  n_epi_ = int(p.objective.size());
  if (n() > kMaxVars)
    throw InputError("design: " + std::to_string(n()) +
                     " variables (free design variables + one per "
                     "objective term); the Ipopt adapter handles at most " +
                     std::to_string(kMaxVars));
  sample_every_ =
      std::max(1L, long(std::llround(p.solver.smooth.sample_dt / p.solver.smooth.rk4_dt)));
  const long nsteps = std::max(1L, long(std::llround(p.t_final / p.solver.smooth.rk4_dt)));
  for (long i = 0; i <= nsteps; ++i)
    if (i % sample_every_ == 0 || i == nsteps)
      sample_t_.push_back(double(i) * p.solver.smooth.rk4_dt);
  const int ns = int(sample_t_.size());
  const double ts = settling_limit(p);
  int n_settle = 0, n_tail = 0;
  for (double t : sample_t_) {
    if (t >= ts) ++n_settle;
    if (t >= p.t_final - p.tail_window) ++n_tail;
  }
  const int nth = std::max(2, p.solver.theta_grid);
  int rows = 0;
  auto rows_of = [&](TuneMetric m) {
    switch (m) {
      case TuneMetric::steady_state_error_worst:
        return 2 * nth;
      case TuneMetric::final_error:
        return 1;
      case TuneMetric::torque_peak:
        return ns;
      case TuneMetric::overshoot:
        return ns;
      case TuneMetric::iae:
        return 1;
      case TuneMetric::settling_time:
        return n_settle;
      case TuneMetric::tail_motion:
        return n_tail;
      case TuneMetric::rest_decay_rate:
        return 2 * nth;
      case TuneMetric::contact_decay_rate:
        return nth;
      case TuneMetric::impacts:
        throw InputError(
            "constraints.impacts: the impact count is not differentiable; use solver nlopt");
      case TuneMetric::window_error:
      case TuneMetric::error_at:
      case TuneMetric::time_to_rest:
      case TuneMetric::rest_time_constant:  // rejected by validate() (smooth_program_lacks)
        throw InputError(std::string(to_string(m)) +
                         ": not in the smooth program; use solver nlopt "
                         "with a derivative-free local stage and no polish");
    }
    return 0;
  };
  for (const auto& t : p.objective) rows += rows_of(t.metric);
  for (const auto& c : p.constraints) rows += rows_of(c.metric);
  m_ = rows * int(p.scenarios.size());
}

std::vector<double> SmoothNlp::lower() const {
  std::vector<double> l(size_t(n()), 0.0);
  for (int j = 0; j < n_epi_; ++j) l[size_t(n_design_ + j)] = 1e-12;
  return l;
}
std::vector<double> SmoothNlp::upper() const {
  std::vector<double> u(size_t(n()), 1.0);
  for (int j = 0; j < n_epi_; ++j) u[size_t(n_design_ + j)] = 1e3;  // 1000 × the baseline
  return u;
}

template <class T>
bool SmoothNlp::assemble(const T* x, T& f, std::vector<T>& g,
                         std::vector<double>* term_values) const {
  using std::log;
  using std::sqrt;
  const TuneProblem& p = p_;
  g.clear();
  g.reserve(size_t(m_));
  Eigen::Matrix<T, 4, 1> k;
  T rho;
  p.design.gains(x, k, rho);
  ControllerSpec spec;
  spec.type = p.law;
  ControllerParamsT<T> c;
  c.rho = rho;
  c.k = k;
  c.k_g = k[0];
  c.kp = c.kd = c.ks = T(0.0);
  const T* s = x + n_design_;
  const double r = p.reference;
  const int nth = std::max(2, p.solver.theta_grid);
  const double ts = settling_limit(p);
  const double rho_max = std::pow(10.0, p.design.log10_rho().hi);
  if (term_values) term_values->assign(p.objective.size(), 0.0);
  bool need_rest = false, need_contact = false;
  for (const auto& t : p.objective) need_rest |= t.metric == TuneMetric::steady_state_error_worst;
  for (const auto& cn : p.constraints) {
    need_contact |= cn.metric == TuneMetric::contact_decay_rate;
    need_rest |= cn.metric == TuneMetric::steady_state_error_worst ||
                 cn.metric == TuneMetric::rest_decay_rate || need_contact;
  }
  // The costly parts are independent, so they run side by side (model/parallel.hpp): each
  // scenario's simulation first, then each point of each scenario's gap grid — its rest point
  // and, for contact_decay_rate, its contact decay rate (which with Jets searches the critical
  // contact stiffness: as long as a simulation). Each task writes its own slot; the rows below
  // are assembled in order, so the result does not depend on the thread count.
  const size_t nsc = p.scenarios.size(), ngrid = need_rest ? size_t(nth) : 0;
  std::vector<SampledRun<T>> runs(nsc);
  std::vector<RestPoint<T>> rests(nsc * ngrid);
  std::vector<T> contact_rates(need_contact ? nsc * ngrid : 0);
  parallel_for(nsc * (1 + ngrid), [&](size_t i) {
    if (i < nsc) {
      const Scenario& sc = p.scenarios[i];
      simulate_sampled<T>(sc.plant, p.plant, spec, c, sc.x0, r, p.t_final, p.solver.smooth.rk4_dt,
                          sample_every_, runs[i]);
      return;
    }
    const size_t k = i - nsc;
    const Scenario& sc = p.scenarios[k / ngrid];
    const int j = int(k % ngrid);
    RestPoint<T>& rp = rests[k];
    rp = rest_point<T>(gap_point(sc.plant, j, nth), r, sc.plant, p.plant, spec, c,
                       rest_theta_step(sc.plant, p.plant, rho_max));
    if (need_contact && !rp.singular) {
      const double kmax = std::max(sc.plant.k_l, sc.plant.k_r);
      contact_rates[k] = contact_decay_rate_t(contact_polynomial(rp, sc.plant), p.contact_lo * kmax,
                                              p.contact_hi * kmax);
    }
  });
  for (size_t si = 0; si < nsc; ++si) {
    const Scenario& sc = p.scenarios[si];
    const SampledRun<T>& run = runs[si];
    if (run.singular || !run.finite || run.t.size() != sample_t_.size()) return false;
    const RestPoint<T>* rest = rests.data() + si * ngrid;
    for (size_t j = 0; j < ngrid; ++j)
      if (rest[j].singular) return false;
    const size_t ns = run.t.size();
    const double delta = r - sc.x0[0];
    const bool step_metrics = std::abs(delta) > p.settling_band;
    const double sgn = delta >= 0 ? 1.0 : -1.0;
    const T y_end = run.y.back(), th_end = run.theta.back();
    auto iae = [&]() {
      T sum(0.0);
      for (size_t i = 0; i < ns; ++i) {
        const double w = (i == 0        ? run.t[1] - run.t[0]
                          : i + 1 == ns ? run.t[i] - run.t[i - 1]
                                        : run.t[i + 1] - run.t[i - 1]) *
                         0.5;
        const T e = T(r) - run.y[i];
        sum += w * (sqrt(e * e + T(kIaeEps * kIaeEps)) - T(kIaeEps));
      }
      return sum;
    };
    // Rows of one metric with scale `ref` and bound `b` (b = s_j, or 1 for a constraint);
    // `tv`: where to record the largest value part (objective terms).
    auto rows = [&](TuneMetric m, double ref, const T& b, double* tv) {
      auto note = [&](const T& v) {
        if (tv) *tv = std::max(*tv, value_of(v));
      };
      switch (m) {
        case TuneMetric::steady_state_error_worst:
          for (int j = 0; j < nth; ++j) {
            const T e = rest[size_t(j)].error / ref;
            note(e);
            note(-e);
            g.push_back(e - b);
            g.push_back(-e - b);
          }
          break;
        case TuneMetric::final_error: {
          const T e = (T(r) - y_end) / ref;
          note(e);
          note(-e);
          g.push_back(e * e - b * b);
          break;
        }
        case TuneMetric::torque_peak:
          for (size_t i = 0; i < ns; ++i) {
            const T q = run.tau[i] / ref;
            note(q);
            note(-q);
            g.push_back(q * q - b * b);
          }
          break;
        case TuneMetric::overshoot:
          for (size_t i = 0; i < ns; ++i) {
            const T o =
                step_metrics ? (run.y[i] - r) * (100.0 * sgn / (std::abs(delta) * ref)) : T(0.0);
            note(o);
            g.push_back(o - b);
          }
          break;
        case TuneMetric::iae: {
          const T v = iae() / ref;
          note(v);
          g.push_back(v - b);
          break;
        }
        default:
          break;
      }
    };
    for (size_t j = 0; j < p.objective.size(); ++j)
      rows(p.objective[j].metric, refs_[j], s[j], term_values ? &(*term_values)[j] : nullptr);
    for (const auto& cn : p.constraints) {
      const double L = cn.limit;
      switch (cn.metric) {
        case TuneMetric::settling_time:
          for (size_t i = 0; i < ns; ++i)
            if (run.t[i] >= ts) {
              // band × (1 - band_margin): room for the response between samples.
              const T e = (run.y[i] - r) / (p.settling_band * (1.0 - p.solver.smooth.band_margin));
              g.push_back(e * e - 1.0);
            }
          break;
        case TuneMetric::tail_motion:
          for (size_t i = 0; i < ns; ++i)
            if (run.t[i] >= p.t_final - p.tail_window) {
              // Linear growth (not squared) keeps the rows O(1) far from feasibility.
              const T dy = (run.y[i] - y_end) / L;
              const T dt = (run.theta[i] - th_end) / (sc.plant.N0 * L);
              g.push_back(sqrt(dy * dy + dt * dt + 1e-6) - 1.0);
            }
          break;
        case TuneMetric::rest_decay_rate:
          for (int j = 0; j < nth; ++j) {
            const RestPoint<T>& rp = rest[size_t(j)];
            g.push_back(-(rp.d - 2.0 * L) / (1.0 + 2.0 * L));
            g.push_back(-(L * L - rp.d * L + rp.q) / (1.0 + L * L));
          }
          break;
        case TuneMetric::contact_decay_rate:
          for (int j = 0; j < nth; ++j)
            g.push_back((L - contact_rates[si * ngrid + size_t(j)]) / contact_rate_scale(L));
          break;
        default:
          rows(cn.metric, L, T(1.0), nullptr);
      }
    }
  }
  // Linear in the epigraph variables, normalised to 1 at the baseline (s_j = 1).
  T sum(0.0);
  double norm = 0.0;
  for (size_t j = 0; j < p.objective.size(); ++j) {
    sum += p.objective[j].weight * refs_[j] * s[j];
    norm += p.objective[j].weight * refs_[j];
  }
  f = sum / norm;
  return int(g.size()) == m_;
}

bool SmoothNlp::eval(const double* x, double& f, double* g) const {
  std::vector<double> gv;
  if (!assemble<double>(x, f, gv)) return false;
  for (int i = 0; i < m_; ++i) {
    if (!std::isfinite(gv[size_t(i)])) return false;
    g[i] = gv[size_t(i)];
  }
  return std::isfinite(f);
}

namespace {
template <int N>
bool eval_jets(const SmoothNlp& nlp, const double* x, double& f, double* grad, double* g,
               double* jac) {
  using J = ceres::Jet<double, N>;
  const int n = nlp.n(), m = nlp.m();
  std::vector<J> xj(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) xj[size_t(i)] = J(x[i], i);
  J fj;
  std::vector<J> gj;
  if (!nlp.assemble<J>(xj.data(), fj, gj)) return false;
  f = fj.a;
  for (int i = 0; i < n; ++i) grad[i] = fj.v[i];
  for (int r = 0; r < m; ++r) {
    g[r] = gj[size_t(r)].a;
    if (!std::isfinite(g[r])) return false;
    for (int i = 0; i < n; ++i) jac[size_t(r) * size_t(n) + size_t(i)] = gj[size_t(r)].v[i];
  }
  return std::isfinite(f);
}

template <int N>
bool dispatch(const SmoothNlp& nlp, int n, const double* x, double& f, double* grad, double* g,
              double* jac) {
  if constexpr (N > kMaxVars) {
    return false;
  } else {
    if (n == N) return eval_jets<N>(nlp, x, f, grad, g, jac);
    return dispatch<N + 1>(nlp, n, x, f, grad, g, jac);
  }
}
}  // namespace

bool SmoothNlp::eval_derivatives(const double* x, double& f, double* grad, double* g,
                                 double* jac) const {
  return dispatch<1>(*this, n(), x, f, grad, g, jac);
}

bool SmoothNlp::start_point(const std::vector<double>& u, std::vector<double>& x) const {
  x.assign(size_t(n()), 1.0);
  for (int i = 0; i < n_design_; ++i) x[size_t(i)] = u[size_t(i)];
  double f = 0;
  std::vector<double> g, tv;
  if (!assemble<double>(x.data(), f, g, &tv)) return false;
  for (int j = 0; j < n_epi_; ++j) x[size_t(n_design_ + j)] = std::max(1.05 * tv[size_t(j)], 1e-9);
  return true;
}

// Explicit instantiation for double (the Jet ones come from eval_jets).
template bool SmoothNlp::assemble<double>(const double*, double&, std::vector<double>&,
                                          std::vector<double>*) const;

}  // namespace gts
