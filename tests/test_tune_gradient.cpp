// Forward sensitivities of gts tune (tune/sensitivity.hpp, tune/smooth_nlp.hpp): the Jet
// derivatives of the sampled trajectory and of the Ipopt constraint rows must agree with
// central finite differences of the same double-precision computation to 1e-5 relative; and
// the fixed-step RK4 trajectory must agree with the adaptive DOPRI5 simulation.
//
// Where the comparison holds: plain RK4 on the hard plant is piecewise smooth, with a kink
// wherever a stage lands on a break point θ = α_r or -α_l; after the transient the slow
// crossings near rest move by ~50 s per unit of a design variable, so the kinks lie ~1e-5
// apart in the design and a difference quotient straddles them (4e-5 relative at t = 10 s
// with dt = 1 ms). The runs now use the event-splitting RK4 (sim/rk4_events.hpp, see
// tune/sensitivity.hpp), whose map is C¹ in the design: the trajectory comparison covers
// the transient and the rest phase up to t = 10 s. The Ipopt-row comparison covers the
// closed-form rest rows and the torque rows of the transient; the rest rows are held to
// 1e-5 against extended-precision differences in the last test.

// The rest analysis is also evaluated in long double below (extended-precision differences);
// value_of must know that scalar where the templates are defined, so before any gts header.
namespace gts {
inline double value_of(long double x) { return double(x); }
}  // namespace gts

#include <ceres/jet.h>

#include <catch2/catch.hpp>
#include <type_traits>

#include "analysis/rest_analysis.hpp"
#include "sim/simulate.hpp"
#include "support/tune_paper_like.hpp"
#include "tune/evaluate.hpp"
#include "tune/sensitivity.hpp"
#include "tune/smooth_nlp.hpp"

using namespace gts;
using gts::test::paper_like;

namespace {

// The FL law's parameters (k, k_g = k_1, ϱ) of the design point u, in the scalar T.
template <class T>
ControllerParamsT<T> fl_params(const TuneProblem& p, const T* u) {
  Eigen::Matrix<T, 4, 1> k;
  T rho;
  p.design.gains(u, k, rho);
  ControllerParamsT<T> c;
  c.rho = rho;
  c.k = k;
  c.k_g = k[0];
  c.kp = c.kd = c.ks = T(0.0);
  return c;
}

template <class T>
void run_design(const TuneProblem& p, const T* u, SampledRun<T>& run) {
  const ControllerParamsT<T> c = fl_params(p, u);
  ControllerSpec spec;
  simulate_sampled<T>(p.plant, p.plant, spec, c, p.scenarios[0].x0, p.reference, p.t_final,
                      p.solver.smooth.rk4_dt, 20, run);
}

}  // namespace

TEST_CASE("trajectory sensitivities agree with central differences", "[tune][gradient]") {
  const TuneProblem p = paper_like();
  constexpr int N = 5;
  using J = ceres::Jet<double, N>;
  const double u0[N] = {0.26, 0.29, 0.27, 0.28, 0.46};  // near the paper's: ω_n ≈ 3, ζ ≈ 1, ϱ ≈ 20
  J uj[N];
  for (int i = 0; i < N; ++i) uj[i] = J(u0[i], i);
  SampledRun<J> rj;
  run_design<J>(p, uj, rj);
  REQUIRE(rj.finite);
  REQUIRE_FALSE(rj.singular);
  const std::vector<size_t> samples = {3,   10,  25,  40,  60, 100,
                                       150, 200, 300, 400, 500};  // t = 0.06 … 10 s
  double worst = 0.0;
  int checked = 0, late = 0;
  for (int i = 0; i < N; ++i) {
    const double h = 1e-6;
    double up[N], um[N];
    for (int j = 0; j < N; ++j) up[j] = um[j] = u0[j];
    up[i] += h;
    um[i] -= h;
    SampledRun<double> rp, rm;
    run_design<double>(p, up, rp);
    run_design<double>(p, um, rm);
    for (size_t s : samples) {
      const double series[2][3] = {
          {rj.y[s].v[i], (rp.y[s] - rm.y[s]) / (2 * h), std::abs(rj.y[s].a - 2.0)},
          {rj.tau[s].v[i], (rp.tau[s] - rm.tau[s]) / (2 * h), std::abs(rj.tau[s].a)}};
      for (const auto& q : series) {
        const double jet = q[0], fd = q[1];
        // Rounding in the quotient: ~4e-10 absolute on the transient, ~2e-9 after 10^4 RK4
        // steps (accumulated), so late samples are compared where |jet| ≥ 1e-3.
        if (std::abs(jet) < (s > 200 ? 1e-3 : 1e-4)) continue;
        if (s > 200) ++late;
        worst = std::max(worst, std::abs(jet - fd) / std::abs(jet));
        ++checked;
        CHECK(fd == Approx(jet).epsilon(1e-5));
      }
    }
  }
  CHECK(checked > 40);
  CHECK(late > 10);  // the rest phase (t = 6, 8, 10 s) is compared too
  INFO("worst relative difference " << worst);
}

TEST_CASE("Ipopt rows: Jacobian agrees with central differences", "[tune][gradient]") {
  const TuneProblem p = paper_like();
  const SmoothNlp nlp(p, objective_references(p));
  std::vector<double> x;
  REQUIRE(nlp.start_point({0.26, 0.29, 0.27, 0.28, 0.46}, x));
  const int n = nlp.n(), m = nlp.m();
  double f = 0;
  std::vector<double> g(static_cast<size_t>(m)), grad(static_cast<size_t>(n)),
      jac(static_cast<size_t>(m * n));
  REQUIRE(nlp.eval_derivatives(x.data(), f, grad.data(), g.data(), jac.data()));
  // Values agree with the double-precision evaluation.
  std::vector<double> g0(static_cast<size_t>(m));
  double f0 = 0;
  REQUIRE(nlp.eval(x.data(), f0, g0.data()));
  CHECK(f == Approx(f0).epsilon(1e-14));
  for (int r = 0; r < m; r += 37)
    CHECK(g[size_t(r)] == Approx(g0[size_t(r)]).epsilon(1e-9).margin(1e-12));
  // Row layout (smooth_nlp.cpp): 2·41 steady-state rows, one torque row per 20 ms sample,
  // settling rows (t ≥ 4 s), 2·41 rest-decay rows. Compare the closed-form rows and the torque
  // rows of the transient (t ≤ 2 s), see the header.
  const int nth = 41, ns = 501;
  std::vector<int> rows;
  for (int r = 0; r < 2 * nth; ++r) rows.push_back(r);
  for (int i = 0; i <= 200; ++i) rows.push_back(2 * nth + i);
  for (int r = m - 2 * nth; r < m; ++r) rows.push_back(r);
  REQUIRE(m == 2 * nth + ns + 301 + 2 * nth);
  // Step of the quotient: 1e-5 on the trajectory rows; 1e-4 on the rest rows, whose values
  // carry the rounding of an inner difference quotient in θ (noise ~1e-9 of the row; the
  // truncation at 1e-4 is below 1e-7 relative).
  int checked = 0;
  for (int i = 0; i < nlp.n_design(); ++i) {
    std::vector<double> fd_of_h[2];
    const double hs[2] = {1e-5, 1e-4};
    for (int k = 0; k < 2; ++k) {
      const double h = hs[k];
      std::vector<double> xp = x, xm = x;
      xp[size_t(i)] += h;
      xm[size_t(i)] -= h;
      std::vector<double> gp(static_cast<size_t>(m)), gm(static_cast<size_t>(m));
      double fp, fm;
      REQUIRE(nlp.eval(xp.data(), fp, gp.data()));
      REQUIRE(nlp.eval(xm.data(), fm, gm.data()));
      if (k == 0) CHECK((fp - fm) / (2 * h) == Approx(grad[size_t(i)]).margin(1e-12));
      fd_of_h[k].resize(size_t(m));
      for (int r = 0; r < m; ++r) fd_of_h[k][size_t(r)] = (gp[size_t(r)] - gm[size_t(r)]) / (2 * h);
    }
    for (int r : rows) {
      const double jet = jac[size_t(r) * size_t(n) + size_t(i)];
      if (std::abs(jet) < 1e-3) continue;  // rows barely moved by this variable
      const bool trajectory_row = r >= 2 * nth && r < 2 * nth + ns;
      const double fd = fd_of_h[trajectory_row ? 0 : 1][size_t(r)];
      INFO("row " << r << ", variable " << i);
      // Rest rows: the noise of their inner quotient in θ (~1e-9 absolute on rows ~10) limits
      // a double-precision outer quotient to ~1e-5; they are held to 1e-4 here and to 1e-5
      // against extended-precision differences in the next test.
      CHECK(fd == Approx(jet).epsilon(trajectory_row ? 1e-5 : 1e-4));
      ++checked;
    }
  }
  CHECK(checked > 300);
}

TEST_CASE("RK4 sensitivity run agrees with the adaptive simulation", "[tune][gradient]") {
  const TuneProblem p = paper_like();
  const std::vector<double> u = {0.3, 0.3, 0.4, 0.1, 0.35};
  SampledRun<double> run;
  run_design<double>(p, u.data(), run);
  const Design d = p.design.decode_unit(u);
  const SimulationResult res = simulate(scenario_problem(p, p.scenarios[0], d));
  // Same output grid: DOPRI5 samples every 1 ms, RK4 records every 20 ms.
  double worst_y = 0.0, worst_tau = 0.0;
  for (size_t i = 0; i < run.t.size(); ++i) {
    const size_t j = size_t(std::llround(run.t[i] / 1e-3));
    REQUIRE(res.traj.t[j] == Approx(run.t[i]).margin(1e-12));
    worst_y = std::max(worst_y, std::abs(res.traj.x[j][0] - run.y[i]));
    worst_tau = std::max(worst_tau, std::abs(res.traj.tau[j] - run.tau[i]));
  }
  CHECK(worst_y < 1e-6);    // rad
  CHECK(worst_tau < 1e-5);  // N·m
}

TEST_CASE("rest rows: Jet derivatives agree with extended-precision central differences",
          "[tune][gradient]") {
  // The rest rows (steady-state error e(θ) and the rest-decay coefficients d, q of
  // rest_analysis.hpp) carry an inner difference quotient in θ whose rounding (~1e-8 of the
  // row in double) a double-precision outer quotient would magnify to ~1e-4. The same
  // templated formula evaluated in long double (64-bit mantissa) brings the quotient's
  // rounding below 1e-9, so the comparison holds to 1e-5 relative.
  const TuneProblem p = paper_like();
  constexpr int N = 5;
  using J = ceres::Jet<double, N>;
  const double rho_max = std::pow(10.0, p.design.log10_rho().hi);
  const double ht = rest_theta_step(p.plant, p.plant, rho_max);
  ControllerSpec spec;
  auto rest_of = [&](auto* u, double theta) {
    using T = std::remove_pointer_t<decltype(u)>;
    const ControllerParamsT<T> c = fl_params(p, u);
    return rest_point<T>(theta, p.reference, p.plant, p.plant, spec, c, ht);
  };
  const double starts[2][N] = {{0.26, 0.29, 0.27, 0.28, 0.46},   // near the paper's design
                               {0.20, 0.20, 0.13, 0.60, 0.20}};  // small ϱ, a fast real pair
  int checked = 0;
  double worst = 0.0;
  for (const auto& u0 : starts) {
    J uj[N];
    for (int i = 0; i < N; ++i) uj[i] = J(u0[i], i);
    for (int j = 0; j < 9; ++j) {
      const double theta = gap_point(p.plant, j, 9);
      const RestPoint<J> rj = rest_of(uj, theta);
      REQUIRE_FALSE(rj.singular);
      for (int i = 0; i < N; ++i) {
        const long double h = 1e-5L;
        long double up[N], um[N];
        for (int m = 0; m < N; ++m) up[m] = um[m] = u0[m];
        up[i] += h;
        um[i] -= h;
        const RestPoint<long double> rp = rest_of(up, theta), rm = rest_of(um, theta);
        const double fd[3] = {double((rp.error - rm.error) / (2 * h)),
                              double((rp.d - rm.d) / (2 * h)), double((rp.q - rm.q) / (2 * h))};
        const double jet[3] = {rj.error.v[i], rj.d.v[i], rj.q.v[i]};
        const double scale[3] = {std::abs(rj.error.a), std::abs(rj.d.a), std::abs(rj.q.a)};
        for (int r = 0; r < 3; ++r) {
          if (std::abs(jet[r]) < 1e-3 * scale[r]) continue;  // a row this variable barely moves
          INFO("start " << &u0 - starts << ", θ = " << theta << ", variable " << i << ", row "
                        << r);
          CHECK(fd[r] == Approx(jet[r]).epsilon(1e-5));
          worst = std::max(worst, std::abs(fd[r] - jet[r]) / std::abs(jet[r]));
          ++checked;
        }
      }
    }
  }
  INFO("worst relative difference " << worst);
  CHECK(checked > 150);
  CHECK(worst < 1e-5);
}
