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

const std::vector<std::string> kBacklash = {"k_l", "k_r", "alpha_l", "alpha_r"};
const std::vector<double> kFactor2 = {2.0, 0.5, 0.5, 2.0};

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

}  // namespace

TEST_CASE("identify speeds: explore", "[identify][speeds]") {
  for (double sw : {1e-1, 1e-2, 1e-3, 1e-4, 0.0}) {
    const ExperimentLog with = speed_log(20.0, 1, sw);
    const IdentifyResult a = identify({with}, free_options(PlantParams{}, kBacklash, kFactor2));
    const IdentifyResult b =
        identify({positions_only(with)}, free_options(PlantParams{}, kBacklash, kFactor2));
    WARN("sw " << sw << " status " << to_string(a.status) << " it " << a.iterations << " t "
               << a.wall_time << " noise_w " << a.fits[0].noise_omega_m << " "
               << a.fits[0].noise_omega_l << " sigma2 " << a.sigma2);
    for (int i = 0; i < 4; ++i) {
      const auto& e = a.estimates[i];
      const auto& f = b.estimates[i];
      WARN(e.name << " z " << (e.value - truth_of(e)) / e.std << " std " << e.std << " / "
                  << f.std << " = " << e.std / f.std << " model " << e.std_model / f.std_model
                  << " unscaled "
                  << std::sqrt(a.covariance_model(i, i) / a.sigma2) /
                         std::sqrt(b.covariance_model(i, i) / b.sigma2));
    }
  }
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
  s.write("none.csv",
          csv_text({{"t", e.t}, {"tau", e.tau}, {"theta_m", e.theta_m}, {"theta_l", e.theta_l}}));
  s.write("motor.csv", csv_text({{"t", e.t},
                                 {"tau", e.tau},
                                 {"theta_m", e.theta_m},
                                 {"theta_l", e.theta_l},
                                 {"omega_m", e.omega_m}}));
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
  // A problem file with use_speeds: true says the same.
  s.write("p.yaml", kPlantYaml + "identify: {logs: [none.csv], free: [k_l], use_speeds: true}\n");
  const auto r = gts::test::run_cli("identify p.yaml --out out", s);
  CHECK(r.rc == 2);
  CHECK(r.err.find("none.csv") != std::string::npos);
  CHECK(r.err.find("'omega_m'") != std::string::npos);
}

TEST_CASE("gts identify: a synthetic study with use_speeds fits the sensor's speed columns",
          "[identify][speeds][cli]") {
  gts::test::ScratchDir s("identify_speeds_synthetic");
  // The experiment of problems/identify_paper_pd_sine.yaml, 5 s, with a speed sensor
  // (1e-3 rad/s noise on both speeds).
  s.write("exp.yaml", kPlantYaml +
                          "initial_state: {theta_l: 0, omega_l: 0, theta_m: 0, omega_m: 0}\n"
                          "reference: {type: sine, amplitude: 0.5, frequency: 0.25}\n"
                          "controller: {type: pd, kp: 0.5, kd: 0.05}\n"
                          "simulation: {t_final: 5, rtol: 1.0e-10, atol: 1.0e-12, output_dt: "
                          "0.001}\n"
                          "sensor: {rate: 1000, counts_motor: 65536, counts_load: 262144, "
                          "noise_theta_m: 1.0e-5, noise_theta_l: 1.0e-5, noise_omega_m: 1.0e-3, "
                          "noise_omega_l: 1.0e-3, noise_tau_relative: 0.01, seed: 1}\n");
  for (const bool speeds : {true, false}) {
    INFO("use_speeds " << speeds);
    s.write("id.yaml", kPlantYaml + "identify:\n  synthetic: {problem: exp.yaml}\n  use_speeds: " +
                           (speeds ? "true" : "false") +
                           "\n  free: {k_l: {initial: 0.4}, k_r: {initial: 0.15}}\n");
    const auto r = gts::test::run_cli("identify id.yaml --out out --no-plots", s);
    INFO(r.err);
    REQUIRE(r.rc == 0);
    const auto j = nlohmann::json::parse(gts::test::slurp(s.dir / "out" / "report.json"));
    const auto& f = j["fit_percent"][0];
    if (speeds) {
      // The speed noise estimated from the fit's residuals: the sensor's 1e-3 rad/s plus the
      // model's own speed error inside a segment (the logged torque's noise integrated).
      REQUIRE(f.contains("noise_omega_m"));
      CHECK(f["noise_omega_m"].get<double>() > 0.9e-3);
      CHECK(f["noise_omega_m"].get<double>() < 2e-3);
      CHECK(f["noise_omega_l"].get<double>() == Approx(1e-3).epsilon(0.1));
    } else {
      CHECK_FALSE(f.contains("noise_omega_m"));
    }
    for (const char* n : {"k_l", "k_r"}) {
      const auto& e = j["estimates"][n];
      CHECK(std::abs(e["z"].get<double>()) < 3.0);
    }
  }
}
