// Finite-time metrics on the integrator's per-step polynomials of θ_l
// (analysis/finite_time_metrics.hpp): against closed forms on hand-made segments, and against
// a brute-force scan of a 10 µs output grid of real runs (DOPRI5 and RK4), which can only
// under-estimate a window's maximum.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "analysis/finite_time_metrics.hpp"
#include "analysis/metrics.hpp"
#include "sim/simulate.hpp"
#include "support/paper_cases.hpp"

using namespace gts;

namespace {

// One segment holding y(t) = a + b (t - t0) + c (t - t0)² + d (t - t0)³ + e (t - t0)⁴ on [t0, t0 +
// h].
LoadSegment poly_segment(double t0, double h, double a, double b, double c, double d, double e) {
  LoadSegment g;
  g.t0 = t0;
  g.h = h;
  g.c = {a, b * h, c * h * h, d * h * h * h, e * h * h * h * h};
  return g;
}

// The paper's FL design (poles -3 ×4, ϱ = 20) from the real move x0 = (1.5, -0.3, 7.5, -1).
SimulationProblem move_problem(double t_final, double output_dt) {
  SimulationProblem pb = test::paper_problem(ControllerType::fl, 20.0, t_final);
  pb.x0 = {1.5, -0.3, 7.5, -1.0};
  pb.t_final = t_final;
  pb.integrator.output_dt = output_dt;
  return pb;
}

}  // namespace

TEST_CASE("load_range: the extremes of a quartic inside a step, from the roots of y'",
          "[metrics][finite_time]") {
  // y = (t - 0.3)² (t - 0.8)² on [0, 1]: minima 0 at 0.3 and 0.8, a local maximum at 0.55
  // of 0.25⁴ = 0.00390625, y(0) = 0.0576, y(1) = 0.0196.
  // Expanded: t⁴ - 2.2 t³ + 1.69 t² - 0.528 t + 0.0576.
  const std::vector<LoadSegment> segs{poly_segment(0.0, 1.0, 0.0576, -0.528, 1.69, -2.2, 1.0)};
  const LoadRange all = load_range(segs, 0.0, 1.0);
  CHECK(all.lo == Approx(0.0).margin(1e-14));
  CHECK(all.hi == Approx(0.0576).epsilon(1e-12));
  const LoadRange mid = load_range(segs, 0.4, 0.7);  // holds the interior maximum only
  CHECK(mid.hi == Approx(std::pow(0.25, 4)).epsilon(1e-10));
  CHECK(mid.lo ==
        Approx(std::pow(0.1, 2) * std::pow(0.4, 2)).epsilon(1e-10));  // at t = 0.4 and 0.7
  CHECK(load_range(segs, 2.0, 3.0).empty);
  // |r - y| with r = 0.01: largest at t = 0 (0.0476) over [0, 1], at t = 0.3 (0.01) over [0.29,
  // 0.31].
  CHECK(*window_error(segs, 0.01, 0.0, 1.0) == Approx(0.0476).epsilon(1e-12));
  CHECK(*window_error(segs, 0.01, 0.29, 0.31) == Approx(0.01).epsilon(1e-9));
}

TEST_CASE("last_time_outside: the last crossing into the band, exact on the polynomial",
          "[metrics][finite_time]") {
  // y = 1 - (1 - t)² on [0, 1], then constant 1 on [1, 2] (two segments).
  std::vector<LoadSegment> segs{poly_segment(0.0, 1.0, 0.0, 2.0, -1.0, 0.0, 0.0),
                                poly_segment(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0)};
  // |y - 1| = (1 - t)² ≤ 0.01 from t = 0.9 on.
  CHECK(*last_time_outside(segs, 1.0, 0.01) == Approx(0.9).epsilon(1e-12));
  CHECK(*last_time_outside(segs, 1.0, 2.0) == 0.0);  // never outside
  CHECK_FALSE(last_time_outside(segs, 0.0, 0.5));    // still outside at the end
  CHECK(*load_at(segs, 0.5) == Approx(0.75).epsilon(1e-15));
  CHECK(*load_at(segs, 5.0) == Approx(1.0));  // clipped to the run
}

TEST_CASE("window_error on real runs bounds the 10 us grid from above and agrees with it",
          "[metrics][finite_time]") {
  for (IntegrationMethod method : {IntegrationMethod::dopri5, IntegrationMethod::rk4}) {
    INFO((method == IntegrationMethod::dopri5 ? "dopri5" : "rk4"));
    SimulationProblem pb = move_problem(12.0, 1e-5);
    pb.method = method;
    pb.rk4_dt = 1e-3;
    const SimulationResult res = simulate(pb);
    REQUIRE(res.stats.status == Status::ok);
    const auto& tr = res.traj;
    REQUIRE(!tr.y_segments.empty());
    for (const auto& w : std::vector<std::array<double, 2>>{{4, 10}, {0.5, 3}, {2.5, 2.6}}) {
      double grid = 0.0;
      for (size_t i = 0; i < tr.t.size(); ++i)
        if (tr.t[i] >= w[0] && tr.t[i] <= w[1]) grid = std::max(grid, std::abs(2.0 - tr.x[i][0]));
      const double exact = *window_error(tr.y_segments, 2.0, w[0], w[1]);
      INFO("window [" << w[0] << ", " << w[1] << "]: exact " << exact << ", grid " << grid);
      CHECK(exact >= grid * (1 - 1e-12));
      // RK4's Hermite cubic is 3rd order: its interpolant may differ from the samples, which
      // RK4 records only at step ends (every sample is a step end here).
      CHECK(exact == Approx(grid).epsilon(method == IntegrationMethod::dopri5 ? 1e-6 : 1e-4));
    }
    // y at the grid's times equals the recorded samples (the same dense output).
    for (size_t i = 0; i < tr.t.size(); i += 99991)
      CHECK(*load_at(tr.y_segments, tr.t[i]) == Approx(tr.x[i][0]).epsilon(1e-9));
  }
}

TEST_CASE(
    "metrics.json's finite-time metrics: settling on the dense output agrees with a fine grid",
    "[metrics][finite_time]") {
  // The same run recorded at 1 ms and at 10 µs: the exact settling time, window error and
  // time to rest do not depend on the grid; the 10 µs grid's interpolated crossing agrees.
  SimulationProblem fine = move_problem(60.0, 1e-5), coarse = move_problem(60.0, 0.5);
  MetricsOptions mo;
  mo.windows = {{4.0, 10.0}, {4.0, 60.0}};
  mo.error_times = {10.0, 60.0, 100.0};  // 100 s lies beyond the run: not reported
  mo.rest_tol = 1e-6;
  const SimulationResult rf = simulate(fine), rc = simulate(coarse);
  const Metrics mf = compute_metrics(fine, rf, mo), mc = compute_metrics(coarse, rc, mo);
  REQUIRE(mf.settling_time);
  REQUIRE(mc.settling_time);
  CHECK(*mc.settling_time == Approx(*mf.settling_time).epsilon(1e-12));
  REQUIRE(mc.window_error.size() == 2);
  CHECK(mc.window_error[0].value == Approx(mf.window_error[0].value).epsilon(1e-12));
  // The load comes to rest: the error over [4, 60] is the error over [4, 10].
  CHECK(mc.window_error[1].value == Approx(mc.window_error[0].value).epsilon(1e-9));
  REQUIRE(mc.error_at.size() == 2);
  CHECK(mc.error_at[1].value == Approx(std::abs(mc.final_error)).epsilon(1e-12));
  // The grid-scan settling time: the last 10 µs sample outside the band, interpolated.
  const auto& tr = rf.traj;
  size_t last = 0;
  for (size_t i = 0; i < tr.t.size(); ++i)
    if (std::abs(tr.x[i][0] - 2.0) > mo.settling_band) last = i;
  CHECK(*mf.settling_time == Approx(tr.t[last]).margin(1e-5));
  // Time to rest: after it every sample is within rest_tol of y(t_final), before it one is not.
  REQUIRE(mc.time_to_rest);
  const double y_end = tr.x.back()[0];
  double after = 0.0, before = 0.0;
  for (size_t i = 0; i < tr.t.size(); ++i) {
    const double d = std::abs(tr.x[i][0] - y_end);
    if (tr.t[i] > *mc.time_to_rest + 1e-9)
      after = std::max(after, d);
    else if (tr.t[i] > *mc.time_to_rest - 1e-3)
      before = std::max(before, d);
  }
  CHECK(after <= mo.rest_tol);
  CHECK(before >= mo.rest_tol * (1 - 1e-3));
  CHECK(*mc.time_to_rest >
        10.0);  // the paper design from the move takes ~24 s to come within 1 µrad
}

TEST_CASE("load_range: Newton-located extremes equal a bisection reference on random quartics",
          "[finite_time]") {
  // The extremes of y(s) = Σ c_i s^i on [0, 1] by an independent route: a 4001-point scan,
  // each interior local extremum of the scan refined by bisection of y' to 1e-16.
  unsigned long long state = 12345;
  auto uniform = [&]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(state >> 11) / double(1ULL << 53) * 2.0 - 1.0;
  };
  for (int k = 0; k < 300; ++k) {
    LoadSegment g;
    g.t0 = 0.0;
    g.h = 1.0;
    g.s_end = 1.0;
    for (double& c : g.c) c = uniform() * std::pow(10.0, 3.0 * uniform());
    double lo = std::min(g.y(0.0), g.y(1.0)), hi = std::max(g.y(0.0), g.y(1.0));
    const int n = 4000;
    for (int i = 1; i < n; ++i) {
      const double a = double(i - 1) / n, b = double(i + 1) / n;
      if ((g.dy_ds(a) < 0) == (g.dy_ds(b) < 0)) continue;
      double l = a, r = b;
      for (int it = 0; it < 200 && r - l > 1e-16; ++it) {
        const double m = 0.5 * (l + r);
        if ((g.dy_ds(m) < 0) == (g.dy_ds(l) < 0))
          l = m;
        else
          r = m;
      }
      lo = std::min(lo, g.y(0.5 * (l + r)));
      hi = std::max(hi, g.y(0.5 * (l + r)));
    }
    const LoadRange lr = load_range({g}, 0.0, 1.0);
    const double scale = std::abs(g.c[0]) + std::abs(g.c[1]) + std::abs(g.c[2]) + std::abs(g.c[3]) +
                         std::abs(g.c[4]);
    INFO("segment " << k);
    CHECK(lr.lo == Approx(lo).margin(1e-14 * scale));
    CHECK(lr.hi == Approx(hi).margin(1e-14 * scale));
  }
}
