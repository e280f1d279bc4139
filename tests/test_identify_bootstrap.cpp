// The linearised parametric bootstrap of identify/bootstrap.hpp (identify.covariance:
// bootstrap): the count estimate, determinism over thread counts, agreement with σ̂²S⁻¹ for
// Gaussian noise (the asymptotic covariance it must reproduce), and honest intervals where
// the sandwich misses on coarsely, weakly dithered quantised encoders.
#include <cmath>

#include "identify/bootstrap.hpp"
#include "identify/uncertainty.hpp"
#include "io/identify_problem.hpp"
#include "io/yaml_util.hpp"
#include "model/errors.hpp"
#include "model/parallel.hpp"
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

namespace {

struct Workers {
  explicit Workers(int n) : was_(default_workers()) { set_default_workers(n); }
  ~Workers() { set_default_workers(was_); }
  int was_;
};

IdentifyOptions bootstrap_options(int samples) {
  const PlantParams truth;
  IdentifyOptions o =
      gts::test::free_options(truth, {"k_l", "k_r", "alpha_l", "alpha_r"}, {1.2, 0.8, 0.8, 1.2});
  o.covariance = CovarianceKind::bootstrap;
  o.bootstrap.samples = samples;
  return o;
}

}  // namespace

TEST_CASE("bootstrap: the encoder count from a log's steps", "[identify][bootstrap]") {
  const double q = 2.0 * M_PI / 65536.0, phase = 0.37 * q;
  std::vector<double> y, z;
  for (int k = 0; k < 2000; ++k) {
    const double truth = 0.3 * std::sin(0.01 * k) + 1e-6 * std::cos(7.0 * k);
    y.push_back(q * std::nearbyint((truth + phase) / q) - phase);
    z.push_back(truth);  // not quantised
  }
  CHECK(encoder_quantum(y) == Approx(q).epsilon(1e-9));
  CHECK(encoder_quantum(z) == 0.0);
  CHECK(encoder_quantum({1.0, 1.0, 1.0}) == 0.0);
}

TEST_CASE("bootstrap: bit-identical on one and two threads", "[identify][bootstrap]") {
  SensorOptions sn = gts::test::acceptance_sensors(3);
  const ExperimentLog log = gts::test::experiment(gts::test::paper_pd_sine(8.0), sn, "a");
  const IdentifyOptions o = bootstrap_options(40);
  IdentifyResult r1, r2;
  {
    Workers w(1);
    r1 = identify({log}, o);
  }
  {
    Workers w(2);
    r2 = identify({log}, o);
  }
  REQUIRE(r1.status == Status::ok);
  CHECK(r1.covariance_method == "bootstrap");
  CHECK(r1.bootstrap_samples == 40);
  CHECK(r1.bootstrap_failures == 0);
  for (size_t i = 0; i < r1.estimates.size(); ++i) {
    CHECK(r1.estimates[i].std == r2.estimates[i].std);  // bit for bit
    CHECK(r1.estimates[i].ci_low == r2.estimates[i].ci_low);
    CHECK(r1.estimates[i].ci_high == r2.estimates[i].ci_high);
    CHECK(std::isfinite(r1.estimates[i].std));
  }
  // The acceptance encoders' counts, found in the log.
  CHECK(r1.bootstrap_quantum_theta_m[0] == Approx(2.0 * M_PI / 65536).epsilon(1e-6));
  CHECK(r1.bootstrap_quantum_theta_l[0] == Approx(2.0 * M_PI / 262144).epsilon(1e-6));
}

TEST_CASE("bootstrap: Gaussian noise gives the asymptotic covariance S⁻¹ J̃ᵀΣJ̃ S⁻¹",
          "[identify][bootstrap]") {
  // A multiple-shooting problem (paper plant, 1 s, c_m, k_r, alpha_r free), white encoder
  // noise of std σ = 1/w, no quantisation, exact torque: the parametric bootstrap's Δθ =
  // −S⁻¹J̃ᵀr* has the covariance S⁻¹ (J̃_measᵀ J̃_meas) S⁻¹ (the measurement rows carry
  // noise of unit variance, the continuity rows none), computed here from the Jacobian.
  const PlantParams truth;
  const gts::test::SmallShootingCase c;
  MultipleShooting ms(c.ctx, c.segs, {truth.c_m, truth.k_r, truth.alpha_r});
  for (int s = 0; s < ms.num_segments(); ++s)
    for (int q = 0; q < 4; ++q) ms.state(s)[q] = c.sim.traj.x[size_t(c.segs[s].first)][q];
  ms.build();
  UncertaintyOptions uo;
  uo.max_relative_std = 1e3;  // 1 s determines alpha_r poorly: only the formulas matter here
  const UncertaintyResult u = parameter_uncertainty(ms, {"c_m", "k_r", "alpha_r"}, uo);
  REQUIRE(u.identifiable);
  // The expectation from the measurement rows of J̃.
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(3, 3);
  long row = 0;
  for (const SegmentSpec& sp : ms.segments()) {
    for (int i = 0; i < sp.count * sp.channels(); ++i, ++row)
      M += u.projected_jacobian.row(row).transpose() * u.projected_jacobian.row(row);
    row += sp.has_next ? 4 : 0;
  }
  const Eigen::MatrixXd C = u.information_inverse * M * u.information_inverse;
  BootstrapLogNoise nz;
  nz.log = &c.log;
  nz.dither_theta_m = nz.dither_theta_l = 3e-5;
  const BootstrapResult b =
      linearised_bootstrap(ms, u.projected_jacobian, u.information_inverse, u.keep, {nz}, 400, 5);
  CHECK(b.failures == 0);
  for (int i = 0; i < 3; ++i) {
    INFO("parameter " << i << ": bootstrap std " << std::sqrt(b.covariance(i, i)) << ", expected "
                      << std::sqrt(C(i, i)) << ", model " << std::sqrt(u.covariance_model(i, i)));
    // 400 samples: the std's sampling error is ≈ 1/√800 = 3.5 %; bounds at 3.5 of it.
    CHECK(std::sqrt(b.covariance(i, i) / C(i, i)) == Approx(1.0).margin(0.12));
    // The basic interval is about ± 1.96 std (Gaussian).
    CHECK((b.upper_offset[i] - b.lower_offset[i]) / (2 * 1.96 * std::sqrt(C(i, i))) ==
          Approx(1.0).margin(0.15));
  }
}

TEST_CASE("bootstrap: near the model covariance for Gaussian noise", "[identify][bootstrap]") {
  // White encoder noise, no quantisation, exact torque, through identify: σ̂²S⁻¹ counts the
  // continuity floor (1 % of the encoder noise, identify.cpp) as process noise that the data
  // does not have, so the bootstrap (and the sandwich) come out somewhat below it: measured
  // 0.82–0.91 of it here (200 samples: ± 5 % sampling error).
  SensorOptions sn = gts::test::clean_sensors();
  sn.noise_theta_m = 3e-5;
  sn.noise_theta_l = 1.5e-5;
  sn.seed = 21;
  const ExperimentLog log = gts::test::experiment(gts::test::paper_pd_sine(10.0), sn, "white");
  IdentifyOptions o = bootstrap_options(200);
  o.torque_noise = 0;
  o.torque_noise_relative = 0;
  o.segment_time = 0.05;
  const IdentifyResult r = identify({log}, o);
  REQUIRE(r.status == Status::ok);
  CHECK(r.bootstrap_quantum_theta_m[0] == 0.0);
  CHECK(r.bootstrap_quantum_theta_l[0] == 0.0);
  for (const auto& e : r.estimates) {
    INFO(e.name << ": bootstrap " << e.std << " model " << e.std_model << " robust " << e.std_robust
                << " sigma2 " << r.sigma2);
    CHECK(e.std / e.std_model > 0.7);
    CHECK(e.std / e.std_model < 1.1);
    // Gaussian: the basic bootstrap interval is about ± 1.96 std.
    CHECK((e.ci_basic_high - e.ci_basic_low) / (e.ci_high - e.ci_low) == Approx(1.0).margin(0.15));
  }
}

TEST_CASE("bootstrap: samples below 10 is bad input naming the key", "[identify][bootstrap]") {
  const std::string text =
      "plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, "
      "alpha_l: 0.002, alpha_r: 0.001}\n"
      "identify:\n  logs: [a.csv]\n  free: [k_l]\n  covariance: bootstrap\n";
  const auto parse = [&](const std::string& extra) {
    return parse_identify_problem(load_yaml_text(text + extra, "p.yaml"), "p", ".").options;
  };
  const IdentifyOptions o = parse("  bootstrap: {samples: 50, seed: 7}\n");
  CHECK(o.covariance == CovarianceKind::bootstrap);
  CHECK(o.bootstrap.samples == 50);
  CHECK(o.bootstrap.seed == 7u);
  CHECK(o.bootstrap.quantum_theta_m < 0);  // estimated
  try {
    parse("  bootstrap: {samples: 1}\n");
    FAIL("no InputError");
  } catch (const InputError& e) {
    const std::string msg = e.what();
    INFO(msg);
    CHECK(msg.find("p.yaml") != std::string::npos);
    CHECK(msg.find("bootstrap.samples") != std::string::npos);
    CHECK(msg.find("1") != std::string::npos);
  }
  CHECK_THROWS_AS(parse("  bootstrap: {quantum_theta_m: -1}\n"), InputError);
  CHECK_THROWS_AS(parse("  bootstrap: {sample: 20}\n"), InputError);  // unknown key
  // The library checks it too.
  IdentifyOptions bad = bootstrap_options(1);
  const ExperimentLog log =
      gts::test::experiment(gts::test::paper_pd_sine(2.0), gts::test::acceptance_sensors(1), "a");
  CHECK_THROWS_WITH(identify({log}, bad), Catch::Contains("bootstrap.samples = 1"));
}

TEST_CASE("bootstrap: covers where the sandwich misses on coarse, weakly dithered encoders",
          "[identify][bootstrap]") {
  // The paper plant, 8 s of the PD sine, encoders of 2^13 / 2^15 counts/rev (q = 7.7e-4 and
  // 1.9e-4 rad) with 1e-5 rad of noise (0.01 count of dither), each seed its own grid offset:
  // the quantisation error is a signal-locked pattern that repeats every period. Over seeds
  // 1..30 (the CLI's Monte Carlo of this case, results/identification/bootstrap/README.md)
  // the sandwich's 95 % intervals cover 80–83 %, the model's 50–80 %, the bootstrap's 87–97 %.
  // Seeds 3, 4, 5, 10, 22: the sandwich misses k_l on 3, 4, 5, alpha_l on 3, k_r and alpha_r
  // on 10 and 22.
  int sandwich_misses = 0, bootstrap_misses_there = 0;
  double ratio = 0;
  int n = 0;
  for (const std::uint64_t seed : {3, 4, 5, 10, 22}) {
    SensorOptions sn = gts::test::acceptance_sensors(seed);
    sn.counts_motor = 8192;
    sn.counts_load = 32768;
    sn.random_encoder_phase = true;
    const ExperimentLog log = gts::test::experiment(gts::test::paper_pd_sine(8.0), sn, "q");
    IdentifyOptions o = bootstrap_options(200);
    o.cluster_segments = 1;  // long segments here (σ_m ≈ q/√12): enough clusters for the sandwich
    const IdentifyResult r = identify({log}, o);
    REQUIRE(r.status == Status::ok);
    CHECK(r.bootstrap_quantum_theta_m[0] == Approx(2 * M_PI / 8192).epsilon(1e-6));
    for (const auto& e : r.estimates) {
      const double t = plant_param(PlantParams{}, plant_param_index(e.name));
      INFO("seed " << seed << " " << e.name << " error " << e.value - t << " robust "
                   << e.std_robust << " model " << e.std_model << " bootstrap " << e.std << " ["
                   << e.ci_low << ", " << e.ci_high << "]");
      REQUIRE(std::isfinite(e.std_robust));
      ratio += e.std / std::max(e.std_robust, e.std_model);
      ++n;
      if (std::abs(e.value - t) <= 1.96 * e.std_robust) continue;
      ++sandwich_misses;
      const bool covers = e.ci_low <= t && t <= e.ci_high;
      CHECK(covers);
      bootstrap_misses_there += !covers;
    }
  }
  CHECK(sandwich_misses >= 6);
  CHECK(bootstrap_misses_there == 0);
  // The bootstrap's intervals are wider than either covariance's: measured 1.9× on average.
  CHECK(ratio / n > 1.3);
}
