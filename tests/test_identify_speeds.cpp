// Identification with the logged speeds (identify.use_speeds: true, issue 5: "logs may
// carry the speeds"): the speed residuals of segment_cost.hpp with their noise estimated
// from the data, on synthetic logs whose speed channel is the true speed plus independent
// Gaussian noise (the sensor model of `gts simulate --log`).
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "io/csv.hpp"
#include "support/cli_run.hpp"
#include "support/identify_cases.hpp"

using namespace gts;
using gts::test::acceptance_sensors;
using gts::test::free_options;
using gts::test::paper_pd_sine;

namespace {

using gts::test::kBacklash;
using gts::test::kFactor2;

// The paper experiment logged with speeds: omega_m, omega_l = true speed + N(0, sigma_w²)
// (the encoder and torque channels get the same noise draws whatever sigma_w is:
// io/sensor.hpp draws six numbers per sample in a fixed order).
ExperimentLog speed_log(double t_final, std::uint64_t seed, double sigma_w) {
  SensorOptions s = acceptance_sensors(seed);
  s.noise_omega_m = sigma_w;
  s.noise_omega_l = sigma_w;
  SimulationProblem pb = paper_pd_sine(t_final);
  pb.integrator.output_dt = 1.0 / s.rate;
  const SimulationResult res = simulate(pb);
  ExperimentLog e = experiment_from_sensor_log(sample_sensor(res.traj, s), true);
  e.name = "speeds";
  return e;
}

ExperimentLog positions_only(ExperimentLog e) {
  e.omega_m.clear();
  e.omega_l.clear();
  e.name = "positions";
  return e;
}

double truth_of(const ParameterEstimate& e) {
  return plant_param(PlantParams{}, plant_param_index(e.name));
}

// Noise std of the encoders of acceptance_sensors(): 1e-5 rad ⊕ quantisation q/√12.
double encoder_noise(long counts) {
  return std::hypot(1e-5, 2 * M_PI / double(counts) / std::sqrt(12.0));
}

// The weights fixed at the sensor's truth (no re-estimation): the fits with and without
// speeds then differ only by the speed residuals, so the information on the parameters can
// only grow when they are added (Schur complements are monotone in the Loewner order).
IdentifyOptions fixed_weights(double sigma_w) {
  IdentifyOptions o = free_options(PlantParams{}, kBacklash, kFactor2);
  o.noise_theta_m = encoder_noise(65536);
  o.noise_theta_l = encoder_noise(262144);
  o.noise_omega_m = o.noise_omega_l = sigma_w;
  o.torque_noise = 0.0;
  o.torque_noise_relative = 0.01;
  o.reweight = false;
  return o;
}

// Predicted std without the residual-variance factor: sqrt(S⁻¹_ii).
double unscaled_std(const IdentifyResult& r, int i) {
  return std::sqrt(r.covariance_model(i, i) / r.sigma2);
}

void check_within_intervals(const IdentifyResult& r) {
  REQUIRE(r.status == Status::ok);
  for (const auto& e : r.estimates) {
    INFO(e.name << " = " << e.value << " ± " << e.std);
    CHECK(e.identifiable);
    CHECK(std::isfinite(e.std));
    CHECK(std::abs(e.value - truth_of(e)) < 3.0 * e.std);
  }
}

}  // namespace

TEST_CASE("identify speeds: information invariant: the predicted std never grows with speeds",
          "[identify][speeds]") {
  // σ_ω = 1e-2, 1e-3, 1e-4 rad/s on both speeds, then the positions only. Adding a channel
  // of independent information cannot increase sqrt(S⁻¹_ii); less speed noise, more
  // information. The fits end at slightly different optima (the continuity weights depend
  // on the estimated state), hence a tolerance of 0.5 %.
  const std::vector<double> sw = {1e-2, 1e-3, 1e-4};
  std::vector<IdentifyResult> r;
  for (double s : sw) r.push_back(identify({speed_log(10.0, 2, s)}, fixed_weights(s)));
  const IdentifyResult none =
      identify({positions_only(speed_log(10.0, 2, 1e-2))}, fixed_weights(0));
  check_within_intervals(none);
  for (size_t j = 0; j < r.size(); ++j) {
    INFO("sigma_w " << sw[j] << ": " << r[j].message);
    check_within_intervals(r[j]);
    for (int i = 0; i < 4; ++i) {
      INFO(r[j].estimates[i].name);
      const double prev = j == 0 ? unscaled_std(none, i) : unscaled_std(r[j - 1], i);
      CHECK(unscaled_std(r[j], i) <= 1.005 * prev);
    }
  }
  // And the information of the accurate speeds is not negligible.
  for (int i = 0; i < 4; ++i) CHECK(unscaled_std(r.back(), i) < 0.95 * unscaled_std(none, i));
}

TEST_CASE("identify speeds: exact and accurate speeds recover the truth with smaller std",
          "[identify][speeds]") {
  const IdentifyOptions o = free_options(PlantParams{}, kBacklash, kFactor2);
  const ExperimentLog accurate = speed_log(10.0, 3, 1e-4);
  const IdentifyResult none = identify({positions_only(accurate)}, o);
  check_within_intervals(none);

  // Exact speeds (no speed noise): their third-difference noise estimate is ~1e-9 rad/s;
  // without the floor at the model's own speed error these weights ended not_identifiable
  // after 412 iterations (k_l, k_r 5000× their std off). The load speed is then nearly
  // exact information: the standard errors drop to 0.41–0.64 of the positions-only ones
  // (the 30-seed Monte Carlo of the README confirms the smaller spread).
  const IdentifyResult exact = identify({speed_log(10.0, 3, 0.0)}, o);
  check_within_intervals(exact);
  for (int i = 0; i < 4; ++i) CHECK(exact.estimates[i].std < 0.75 * none.estimates[i].std);

  // The load speed alone, 1e-4 rad/s noise: its residual is white at the sensor's noise
  // (the load, behind the soft gear, barely feels the torque noise within a segment).
  // Whether its std is smaller depends on the seed (0.77–0.97 of positions-only here, but
  // over 30 seeds the mean std is ×1.01–1.07 and the spread ×0.87–1.10:
  // results/identification/README.md, "Speeds"), so it is not asserted.
  ExperimentLog load = accurate;
  load.omega_m.clear();
  const IdentifyResult rl = identify({load}, o);
  check_within_intervals(rl);
  CHECK(rl.fits[0].noise_omega_l == Approx(1e-4).epsilon(0.05));
  CHECK(rl.fits[0].noise_omega_m == 0.0);  // not fitted

  // Both speeds: the motor speed's residual is its sensor noise plus the model's own speed
  // error, the logged torque's noise σ_τ integrated by 1/J_m over the segment with the
  // segment's fitted initial state removing its mean: a Brownian motion minus its mean
  // over [0, L] has mean square σ_τ² h L/6 / J_m² (h the sample interval). Closed form
  // against the noise re-estimated from the residuals.
  const IdentifyResult both = identify({accurate}, o);
  check_within_intervals(both);
  double v = 0;
  for (double tau : accurate.tau) v += std::pow(0.01 * tau, 2);  // 1 % torque noise
  const double sig_tau2 = v / double(accurate.size()), h = 1e-3, J_m = PlantParams{}.J_m;
  const double L = both.fits[0].samples_per_segment * h;
  const double expected = std::sqrt(1e-8 + sig_tau2 * h * L / 6.0 / (J_m * J_m));
  CHECK(both.fits[0].noise_omega_m == Approx(expected).epsilon(0.15));
  CHECK(both.fits[0].noise_omega_m > 3e-4);  // the model error dominates the 1e-4 sensor noise
  CHECK(both.fits[0].noise_omega_l == Approx(1e-4).epsilon(0.05));
}

// ---- through the binary ------------------------------------------------------------------

namespace {
const std::string kPlantYaml =
    "plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, "
    "alpha_l: 0.002, alpha_r: 0.001}\n";
}  // namespace

TEST_CASE("gts identify: use_speeds with a log lacking a speed column exits 2 naming it",
          "[identify][speeds][cli]") {
  gts::test::ScratchDir s("identify_speeds_missing");
  s.write("plant.yaml", kPlantYaml);
  const ExperimentLog e = speed_log(0.5, 1, 1e-3);
  const std::vector<CsvColumn> four = {{"t", "s", e.t},
                                       {"tau", "N*m", e.tau},
                                       {"theta_m", "rad", e.theta_m},
                                       {"theta_l", "rad", e.theta_l}};
  std::vector<CsvColumn> five = four;
  five.emplace_back("omega_m", "rad/s", e.omega_m);
  s.write("none.csv", csv_text(four));
  s.write("motor.csv", csv_text(five));
  struct Case {
    const char* file;
    const char* column;
  };
  for (const Case c : {Case{"none.csv", "'omega_m'"}, Case{"motor.csv", "'omega_l'"}}) {
    INFO(c.file);
    const auto r = gts::test::run_cli(std::string("identify --log ") + c.file +
                                          " --plant plant.yaml --free k_l,k_r "
                                          "--set identify.use_speeds=true --out out",
                                      s);
    INFO(r.err);
    CHECK(r.rc == 2);
    CHECK(r.err.find(c.file) != std::string::npos);
    CHECK(r.err.find(c.column) != std::string::npos);
    CHECK(r.err.find("use_speeds") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(s.dir / "out"));
  }
  // A problem file says the same, for one requested column too; a value that is none of
  // true, false, omega_m, omega_l is named.
  struct P {
    const char* use;
    const char* file;
    std::vector<std::string> expect;
  };
  for (const P& c : {P{"true", "none.csv", {"none.csv", "'omega_m'"}},
                     P{"omega_l", "motor.csv", {"motor.csv", "'omega_l'"}},
                     P{"maybe", "motor.csv", {"use_speeds", "maybe", "omega_l"}}}) {
    INFO(c.use << " on " << c.file);
    s.write("p.yaml", kPlantYaml + "identify: {logs: [" + c.file +
                          "], free: [k_l], use_speeds: " + c.use + "}\n");
    const auto r = gts::test::run_cli("identify p.yaml --out out", s);
    INFO(r.err);
    CHECK(r.rc == 2);
    for (const auto& e : c.expect) CHECK(r.err.find(e) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(s.dir / "out"));
  }
}

TEST_CASE("gts identify: a synthetic study with use_speeds fits the sensor's speed columns",
          "[identify][speeds][cli]") {
  gts::test::ScratchDir s("identify_speeds_synthetic");
  // The experiment of problems/identify_paper_pd_sine.yaml, 5 s, with speed sensors: the
  // load speed with 1e-3 rad/s noise, the motor speed with 0.05 rad/s (about a differentiated
  // encoder's; an accurate motor speed is not better information when the torque is noisy:
  // README, "Speeds").
  s.write("exp.yaml", kPlantYaml +
                          "initial_state: {theta_l: 0, omega_l: 0, theta_m: 0, omega_m: 0}\n"
                          "reference: {type: sine, amplitude: 0.5, frequency: 0.25}\n"
                          "controller: {type: pd, kp: 0.5, kd: 0.05}\n"
                          "simulation: {t_final: 5, rtol: 1.0e-10, atol: 1.0e-12, output_dt: "
                          "0.001}\n"
                          "sensor: {rate: 1000, counts_motor: 65536, counts_load: 262144, "
                          "noise_theta_m: 1.0e-5, noise_theta_l: 1.0e-5, noise_omega_m: 5.0e-2, "
                          "noise_omega_l: 1.0e-3, noise_tau_relative: 0.01, seed: 1}\n");
  for (const std::string use : {"true", "omega_l", "false"}) {
    INFO("use_speeds " << use);
    s.write("id.yaml", kPlantYaml + "identify:\n  synthetic: {problem: exp.yaml}\n  use_speeds: " +
                           use + "\n  free: {k_l: {initial: 0.4}, k_r: {initial: 0.15}}\n");
    const auto r = gts::test::run_cli("identify id.yaml --out out --no-plots", s);
    INFO(r.err);
    REQUIRE(r.rc == 0);
    const auto j = nlohmann::json::parse(gts::test::slurp(s.dir / "out" / "report.json"));
    const auto& f = j["fit_percent"][0];
    CHECK(f.contains("noise_omega_l") == (use != "false"));
    if (use == "omega_l") CHECK_FALSE(f.contains("noise_omega_m"));
    if (use == "true") {
      // The speed noise estimated from the fit's residuals: the sensors' (the model's own
      // speed error inside a segment, ≈ 5e-4 rad/s for ω_m, is negligible beside 0.05).
      REQUIRE(f.contains("noise_omega_m"));
      CHECK(f["noise_omega_m"].get<double>() == Approx(5e-2).epsilon(0.05));
      CHECK(f["noise_omega_l"].get<double>() == Approx(1e-3).epsilon(0.05));
      // The log written beside the report carries the speed columns that were fitted.
      const CsvTable t = read_csv((s.dir / "out" / "logs" / "train.csv").string(),
                                  CsvReadOptions{{"omega_m", "omega_l"}, {}, false, 1, ""});
      CHECK(t.rows() == 5001);
    }
    if (use == "false") CHECK_FALSE(f.contains("noise_omega_m"));
    for (const char* n : {"k_l", "k_r"}) {
      const auto& e = j["estimates"][n];
      INFO(n << " z = " << e["z"]);
      CHECK(std::abs(e["z"].get<double>()) < 3.0);
    }
  }
}
