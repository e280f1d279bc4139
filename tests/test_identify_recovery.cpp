// Identification recovers the truth of synthetic logs (issue 5): the paper's plant under PD
// with a sine reference engaging both flanks, logged by the sensor model of
// `gts simulate --log`, identified from initial guesses off by a factor of 2.
#include <catch2/catch.hpp>
#include <cmath>

#include "identify/equation_error.hpp"
#include "support/identify_cases.hpp"

using namespace gts;
using gts::test::acceptance_sensors;
using gts::test::clean_sensors;
using gts::test::experiment;
using gts::test::free_options;
using gts::test::paper_pd_sine;

namespace {
using gts::test::kBacklash;
using gts::test::kFactor2;

double rel_err(const IdentifyResult& r, int i, const PlantParams& truth) {
  const double t = plant_param(truth, plant_param_index(r.estimates[i].name));
  return (r.estimates[i].value - t) / t;
}
}  // namespace

TEST_CASE("identify: clean 5 s log, backlash parameters recovered tightly", "[identify]") {
  const PlantParams truth;
  const ExperimentLog log = experiment(paper_pd_sine(5.0), clean_sensors(), "clean");
  const IdentifyResult r = identify({log}, free_options(truth, kBacklash, kFactor2));
  REQUIRE(r.status == Status::ok);
  // Without noise the only error is the model's discretisation (RK4 through the kinks at
  // 1 kHz and linear interpolation of the torque): far below any noise floor.
  CHECK(std::abs(rel_err(r, 0, truth)) < 5e-6);
  CHECK(std::abs(rel_err(r, 1, truth)) < 5e-6);
  CHECK(std::abs(rel_err(r, 2, truth)) < 1e-3);
  CHECK(std::abs(rel_err(r, 3, truth)) < 1e-3);
  // The continuation ended on a model indistinguishable from the hard deadzone (2).
  CHECK(r.stages.back().mismatch < 0.1);
  CHECK(r.rms_hard == Approx(r.rms_smooth).epsilon(0.01));
  // Free-run simulation of the identified plant reproduces the log.
  CHECK(r.fits[0].fit_theta > 99.99);
}

TEST_CASE("identify: acceptance log (20 s, encoders, 1 % torque noise) within tolerance",
          "[identify]") {
  const PlantParams truth;
  const ExperimentLog log = experiment(paper_pd_sine(20.0), acceptance_sensors(1), "seed1");
  const IdentifyResult r = identify({log}, free_options(truth, kBacklash, kFactor2));
  REQUIRE(r.status == Status::ok);
  REQUIRE(r.estimates.size() == 4);
  // Issue 5 acceptance: k within 0.5 %, alpha within 2 %.
  CHECK(std::abs(rel_err(r, 0, truth)) < 0.005);
  CHECK(std::abs(rel_err(r, 1, truth)) < 0.005);
  CHECK(std::abs(rel_err(r, 2, truth)) < 0.02);
  CHECK(std::abs(rel_err(r, 3, truth)) < 0.02);
  for (const auto& e : r.estimates) {
    const double t = plant_param(truth, plant_param_index(e.name));
    INFO(e.name << " = " << e.value << " ± " << e.std);
    CHECK(std::isfinite(e.std));
    CHECK(e.std > 0);
    CHECK(e.identifiable);
    CHECK(std::abs(e.value - t) < 3.0 * e.std);  // |z| < 3 (the Monte Carlo checks coverage)
    CHECK(e.ci_low == Approx(e.value - 1.96 * e.std));
  }
  CHECK(r.covariance_method == "robust");
  // The two computations of (JᵀJ)⁻¹ (ceres::Covariance and the Schur complement) agree.
  CHECK(r.covariance_crosscheck >= 0);
  CHECK(r.covariance_crosscheck < 1e-6);
  // Weighted residuals have unit variance when the noise model is right.
  CHECK(r.sigma2 == Approx(1.0).margin(0.15));
  CHECK(r.fits[0].fit_theta_l > 99.0);
  CHECK(r.fits[0].fit_theta_m > 99.0);
  // The noise estimates match the sensor model: encoder noise ⊕ quantisation q/√12.
  const double q_m = 2 * M_PI / 65536, q_l = 2 * M_PI / 262144;
  CHECK(r.fits[0].noise_theta_m == Approx(std::hypot(1e-5, q_m / std::sqrt(12.0))).epsilon(0.1));
  CHECK(r.fits[0].noise_theta_l == Approx(std::hypot(1e-5, q_l / std::sqrt(12.0))).epsilon(0.1));
  CHECK(r.fits[0].torque_noise_relative == Approx(0.01).epsilon(0.15));
}

TEST_CASE("identify: equation-error guesses, and the same optimum from two starts", "[identify]") {
  const PlantParams truth;
  const ExperimentLog log = experiment(paper_pd_sine(20.0), acceptance_sensors(3), "seed3");
  std::array<bool, kNumAllPlantParams> free{};
  for (const auto& n : kBacklash) free[plant_param_index(n)] = true;
  PlantParams given = truth;  // the values the fit would fall back to: deliberately off
  given.k_l *= 2, given.k_r *= 0.5, given.alpha_l *= 0.5, given.alpha_r *= 2;
  const EquationErrorFit ee = equation_error_fit({log}, given, free);
  for (const auto& n : kBacklash) CHECK(ee.estimated[plant_param_index(n)]);
  CHECK(ee.plant.k_l == Approx(truth.k_l).epsilon(0.02));
  CHECK(ee.plant.k_r == Approx(truth.k_r).epsilon(0.02));
  CHECK(ee.plant.alpha_l == Approx(truth.alpha_l).epsilon(0.25));
  CHECK(ee.plant.alpha_r == Approx(truth.alpha_r).epsilon(0.25));

  IdentifyOptions from_ee = free_options(truth, kBacklash, kFactor2);
  from_ee.plant = given;
  for (auto& f : from_ee.free) f.initial.reset();  // → equation-error guesses
  const IdentifyResult a = identify({log}, from_ee);
  const IdentifyResult b = identify({log}, free_options(truth, kBacklash, kFactor2));
  REQUIRE(a.status == Status::ok);
  REQUIRE(b.status == Status::ok);
  for (int i = 0; i < 4; ++i) {
    CHECK(a.estimates[i].initial_source == "equation_error");
    CHECK(b.estimates[i].initial_source == "given");
    CHECK(std::abs(a.estimates[i].value - b.estimates[i].value) < 0.05 * b.estimates[i].std);
  }
}

TEST_CASE("identify: two logs as experiments sharing the plant", "[identify]") {
  const PlantParams truth;
  const ExperimentLog a = experiment(paper_pd_sine(10.0, 0.5, 0.25), acceptance_sensors(11), "a");
  const ExperimentLog b = experiment(paper_pd_sine(10.0, 0.3, 0.4), acceptance_sensors(12), "b");
  const IdentifyResult ra = identify({a}, free_options(truth, kBacklash, kFactor2));
  const IdentifyResult rab = identify({a, b}, free_options(truth, kBacklash, kFactor2), {b});
  REQUIRE(rab.status == Status::ok);
  REQUIRE(rab.fits.size() == 3);  // two fitted, one held out
  CHECK_FALSE(rab.fits[1].held_out);
  CHECK(rab.fits[2].held_out);
  // The held-out fit of a log equals the fit of the same data when it was fitted.
  CHECK(rab.fits[2].fit_theta_l == Approx(rab.fits[1].fit_theta_l).margin(0.05));
  for (int i = 0; i < 4; ++i) {
    const double t = plant_param(truth, plant_param_index(rab.estimates[i].name));
    CHECK(std::abs(rab.estimates[i].value - t) < 3.0 * rab.estimates[i].std);
    // More data, smaller standard errors.
    CHECK(rab.estimates[i].std < ra.estimates[i].std);
  }
}

TEST_CASE("identify: encoder glitches move the Cauchy-loss fit less than the plain one",
          "[identify]") {
  const PlantParams truth;
  const ExperimentLog clean = experiment(paper_pd_sine(20.0), acceptance_sensors(8), "clean");
  ExperimentLog spiked = clean;
  // 40 single-sample glitches of ±2e-3 rad (≈ 70 noise std) on the motor encoder.
  for (size_t k = 250, i = 0; k < spiked.size(); k += 500, ++i)
    spiked.theta_m[k] += (i % 2 ? -2e-3 : 2e-3);
  const IdentifyOptions plain = free_options(truth, kBacklash, kFactor2);
  IdentifyOptions robust = plain;
  robust.loss = LossType::cauchy;
  robust.loss_scale = 3.0;
  const IdentifyResult pc = identify({clean}, plain), ps = identify({spiked}, plain);
  const IdentifyResult rc = identify({clean}, robust), rs = identify({spiked}, robust);
  REQUIRE(rs.status == Status::ok);
  double moved_plain = 0, moved_robust = 0;  // Σ |shift caused by the glitches| / std
  for (int i = 0; i < 4; ++i) {
    const double sd = pc.estimates[i].std;
    INFO(rs.estimates[i].name << ": plain " << pc.estimates[i].value << " → "
                              << ps.estimates[i].value << ", cauchy " << rc.estimates[i].value
                              << " → " << rs.estimates[i].value << " (std " << sd << ")");
    moved_plain += std::abs(ps.estimates[i].value - pc.estimates[i].value) / sd;
    moved_robust += std::abs(rs.estimates[i].value - rc.estimates[i].value) / sd;
    CHECK(std::abs(rs.estimates[i].value - rc.estimates[i].value) < 0.3 * sd);
    const double t = plant_param(truth, plant_param_index(rs.estimates[i].name));
    CHECK(std::abs(rs.estimates[i].value - t) < 3.0 * rs.estimates[i].std);
  }
  CHECK(moved_robust < 0.5 * moved_plain);
  // Without the loss the glitches inflate the motor-encoder noise estimate
  // (√(σ² + 40·(2e-3)²/n) ≈ 9.4e-5 rad); the robust (MAD) estimate does not notice them.
  CHECK(ps.fits[0].noise_theta_m > 2.5 * pc.fits[0].noise_theta_m);
  CHECK(rs.fits[0].noise_theta_m == Approx(rc.fits[0].noise_theta_m).epsilon(0.05));
}
