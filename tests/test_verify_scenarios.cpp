// The scenario set of `gts verify` (analysis/verification_scenarios.hpp): a fixed, seeded
// subset must never exceed the corrected Theorem-4 bounds, while the paper's (22) read with
// |σ*| is exceeded on the same subset (the check has teeth); the exact linear response
// against an independent numerical integration.
#include <catch2/catch.hpp>
#include <cmath>

#include "analysis/linear_response.hpp"
#include "analysis/verification_run.hpp"
#include "control/pole_placement.hpp"
#include "sim/rk4.hpp"

using namespace gts;

TEST_CASE("a seeded subset of the scenario set never exceeds the corrected bounds",
          "[verify][scenarios]") {
  const auto all = default_scenario_set();
  REQUIRE(all.size() >= 1000);
  const auto sub = scenario_subset(all, 30, 5);
  REQUIRE(sub.size() == 30);
  const ScenarioSetResult R = run_scenario_set(sub, ScenarioSimOptions{}, 2);
  int checked = 0, ok = 0, paper_viol = 0;
  double max_ratio = 0;
  for (size_t i = 0; i < sub.size(); ++i) {
    const ScenarioOutcome& o = R.outcomes[i];
    const Theorem4Bound& b = R.bounds[i];
    CAPTURE(sub[i].id, sub[i].plant_name, sub[i].pole_set, sub[i].rho, sub[i].x0_name,
            sub[i].reference_name, to_string(o.status), o.deviation_inf, b.deviation_bound, o.y_inf,
            b.output_bound);
    REQUIRE(b.applicable);
    if (o.samples == 0) continue;
    ++checked;
    ok += o.status == Status::ok;
    // Direct comparisons (not only the flags): simulated ≤ bound up to integration error.
    CHECK(o.deviation_inf <= b.deviation_bound * (1 + 1e-6) + 1e-8);
    CHECK(o.y_inf <= b.output_bound * (1 + 1e-6) + 1e-8);
    CHECK_FALSE(o.violates_deviation);
    CHECK_FALSE(o.violates_output);
    // The measured σ never exceeds its state-independent supremum.
    CHECK(o.sigma_measured_norm_sup <= b.sigma_norm_sup + 1e-9 * std::max(1.0, o.zdot_scale));
    paper_viol += o.violates_paper_22_abs;
    max_ratio = std::max(max_ratio, o.ratio_deviation);
  }
  CHECK(checked == 30);
  CHECK(ok >= 20);
  CHECK(paper_viol >= 1);  // the same test would catch a wrong bound
  CHECK(max_ratio > 0.1);  // and the corrected bound is not vacuous
}

TEST_CASE("design scenarios start from the problem's x0 and reference", "[verify][scenarios]") {
  VerifyInputs in;
  in.x0 = PlantState<double>(0.1, 0.2, 0.6, 1.1);
  in.reference.type = Reference::Type::step;
  in.reference.value = 1.5;
  in.design.rho = 300.0;
  const auto ds = design_scenarios(in, 4, 9);
  REQUIRE(ds.size() == 5 * 3);
  CHECK(ds[0].x0 == in.x0);
  CHECK(ds[0].reference.value == 1.5);
  CHECK(ds[0].rho == 300.0);
  CHECK(ds[0].gains.k == in.design.gains.k);
  // The same seed gives the same states.
  CHECK(design_scenarios(in, 4, 9)[4].x0 == ds[4].x0);
}

TEST_CASE("linear_response is the exact solution of ż = A_c z + b k_g r (square wave)",
          "[verify][scenarios]") {
  const StateFeedbackGains g =
      place_poles({std::complex<double>(-1, 2), std::complex<double>(-1, -2), -3.0, -0.7});
  Reference r;
  r.type = Reference::Type::square;
  r.amplitude = 1.3;
  r.offset = 0.2;
  r.period = 3.0;
  const Eigen::Vector4d z0(0.5, -1.0, 2.0, 0.3);
  std::vector<double> t;
  for (int i = 0; i <= 9000; ++i) t.push_back(i * 1e-3);
  const std::vector<double> y = linear_response(g.k, g.k_g, z0, r, t);
  // Independent: RK4 with a 1e-5 s step that lands on every edge (period/2 = 1.5 s).
  const Eigen::Matrix4d Ac = closed_loop_matrix(g.k);
  Eigen::Matrix<double, 4, 1> z = z0;
  double rv = 0;  // r held over each RK4 step (its value at the step's midpoint)
  auto f = [&](double, const Eigen::Matrix<double, 4, 1>& zz, Eigen::Matrix<double, 4, 1>& dz) {
    dz = Ac * zz + chain_b() * g.k_g * rv;
  };
  double err = 0;
  const double h = 1e-5;
  for (long i = 0; i < 900000; ++i) {
    rv = r((double(i) + 0.5) * h);
    rk4_step<double, 4>(f, i * h, z, h);
    if ((i + 1) % 100 == 0) err = std::max(err, std::abs(z[0] - y[size_t((i + 1) / 100)]));
  }
  CHECK(err < 1e-9);
  Reference sine;
  sine.type = Reference::Type::sine;
  CHECK_THROWS(linear_response(g.k, g.k_g, z0, sine, t));
}
