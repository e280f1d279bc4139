// The uncertainty of identify/uncertainty.hpp against independent computations: the model
// covariance against (JᵀJ)⁻¹ of a finite-difference Jacobian on a tiny problem, and the
// robust sandwich against the model covariance when the noise model is exactly right.
#include <Eigen/Dense>
#include <cmath>

#include "identify/multiple_shooting.hpp"
#include "identify/uncertainty.hpp"
#include "support/identify_cases.hpp"
#include "support/small_shooting.hpp"
// Ceres brings glog, whose CHECK macros would replace Catch's: Catch must come last.
#undef CHECK
#undef CHECK_EQ
#undef CHECK_NE
#undef CHECK_LT
#undef CHECK_LE
#undef CHECK_GT
#undef CHECK_GE
#include <catch2/catch.hpp>

using namespace gts;

TEST_CASE("identify: covariance equals σ̂²(JᵀJ)⁻¹ of a finite-difference Jacobian", "[identify]") {
  const PlantParams truth;
  // Free: c_m, k_r, alpha_r (the gear is on the right flank within these 0.4 s), with a
  // non-diagonal continuity weight.
  const gts::test::SmallShootingCase c(2e3);
  MultipleShooting ms(c.ctx, c.segs, {truth.c_m * 1.1, truth.k_r * 0.97, truth.alpha_r * 1.2});
  for (int s = 0; s < ms.num_segments(); ++s)
    for (int q = 0; q < 4; ++q)
      ms.state(s)[q] = c.sim.traj.x[size_t(c.segs[s].first)][q] + 1e-4 * (q + 1);
  ms.build();
  UncertaintyOptions uo;
  uo.max_relative_std =
      1e3;  // 1 s of data determines alpha_r poorly: only the formulas matter here
  const UncertaintyResult u = parameter_uncertainty(ms, {"c_m", "k_r", "alpha_r"}, uo);
  INFO(u.note);
  REQUIRE(u.identifiable);
  REQUIRE(u.ceres_ok);
  CHECK(u.crosscheck < 1e-8);

  // Central differences of the whole residual vector w.r.t. every parameter.
  std::vector<double*> blocks = ms.parameter_blocks();
  std::vector<double*> params;
  for (size_t b = 0; b + 1 < blocks.size(); ++b)
    for (int q = 0; q < 4; ++q) params.push_back(blocks[b] + q);
  for (int i = 0; i < 3; ++i) params.push_back(blocks.back() + i);
  std::vector<double> r0;
  double cost = 0;
  REQUIRE(ms.evaluate(&cost, &r0, nullptr));
  const int m = int(r0.size()), p = int(params.size());
  Eigen::MatrixXd J(m, p);
  for (int j = 0; j < p; ++j) {
    const double x = *params[j], h = 1e-6 * std::max(std::abs(x), 1e-3);
    std::vector<double> rp, rm;
    *params[j] = x + h;
    REQUIRE(ms.evaluate(&cost, &rp, nullptr));
    *params[j] = x - h;
    REQUIRE(ms.evaluate(&cost, &rm, nullptr));
    *params[j] = x;
    for (int i = 0; i < m; ++i) J(i, j) = (rp[i] - rm[i]) / (2 * h);
  }
  double ssr = 0;
  for (double v : r0) ssr += v * v;
  const double sigma2 = ssr / double(m - p);
  CHECK(u.sigma2 == Approx(sigma2).epsilon(1e-12));
  const Eigen::MatrixXd C = sigma2 * (J.transpose() * J).inverse().bottomRightCorner(3, 3);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      INFO("entry " << a << "," << b << ": ceres " << u.covariance_model(a, b) << " fd "
                    << C(a, b));
      CHECK(std::abs(u.covariance_model(a, b) - C(a, b)) < 1e-4 * std::sqrt(C(a, a) * C(b, b)));
    }
  // The Schur complement is the inverse of that block.
  CHECK((u.information * C / sigma2 - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-4);
}

TEST_CASE("identify: robust and model standard errors agree when the noise model is exact",
          "[identify]") {
  const PlantParams truth;
  SensorOptions sn = gts::test::clean_sensors();
  sn.noise_theta_m = 3e-5;  // white encoder noise only, exact torque: weights are right
  sn.noise_theta_l = 1.5e-5;
  sn.seed = 21;
  const ExperimentLog log = gts::test::experiment(gts::test::paper_pd_sine(10.0), sn, "white");
  IdentifyOptions o =
      gts::test::free_options(truth, {"k_l", "k_r", "alpha_l", "alpha_r"}, {2.0, 0.5, 0.5, 2.0});
  o.torque_noise = 0;
  o.torque_noise_relative = 0;
  o.segment_time = 0.05;
  const IdentifyResult r = identify({log}, o);
  REQUIRE(r.status == Status::ok);
  REQUIRE(r.clusters >= 40);
  INFO("sigma2 " << r.sigma2);
  CHECK(r.sigma2 == Approx(1.0).margin(0.05));
  for (const auto& e : r.estimates) {
    INFO(e.name << ": robust " << e.std_robust << " model " << e.std_model);
    // Sampling spread of the sandwich: about 1/√(2G) in the std, G the clusters that carry
    // information on the parameter (for a flank's parameters only those in contact with it,
    // about a third of the 50 here: ≈ 17 %). Bounds at three times that.
    CHECK(e.std_robust / e.std_model > 0.5);
    CHECK(e.std_robust / e.std_model < 1.5);
  }
}
