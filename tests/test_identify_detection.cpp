// Detection and model choice of an identification (issue 16 item 4, identify/model_choice.hpp):
// "backlash detected" from the 95 % interval of the gap width α_l + α_r, and the fits with and
// without Coulomb friction compared by BIC; and the acceptance of item 5 on one realistic log
// (Coulomb friction, encoder offset, K_t 2 % off, counts, 1 % jitter, drive export read back).
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "identify/model_choice.hpp"
#include "support/cli_run.hpp"
#include "support/identify_cases.hpp"

using namespace gts;
namespace fs = std::filesystem;

namespace {

ExperimentLog log_of(const PlantParams& plant, double t_final, std::uint64_t seed) {
  SimulationProblem pb = test::paper_pd_sine(t_final);
  pb.plant = plant;
  return test::experiment(pb, test::acceptance_sensors(seed));
}

const std::vector<std::string> kGap = {"k_l", "k_r", "alpha_l", "alpha_r"};

// The experiment of results/identification/realistic (issue 16 item 5) with `plant_extra`
// appended to its plant block.
std::string realistic_experiment(const std::string& plant_extra) {
  return "name: realistic\n"
         "plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, " +
         plant_extra +
         "}\n"
         "reference: {type: sine, amplitude: 0.5, frequency: 0.25}\n"
         "controller: {type: pd, kp: 0.5, kd: 0.05}\n"
         "simulation: {t_final: 20, rtol: 1.0e-10, atol: 1.0e-12, output_dt: 1.0e-4}\n"
         "sensor: {rate: 1000, jitter: 0.01, export: drive, counts_motor: 65536, counts_load: "
         "262144, noise_theta_m: 1.0e-5, noise_theta_l: 1.0e-5, noise_tau_relative: 0.01, "
         "seed: 1}\n";
}

// An identify problem reading the drive export `log` through its mapping (the log's own
// metadata lines: io/sensor.hpp drive_export_mapping).
std::string drive_problem(const std::string& log, const std::string& free) {
  return "name: drive\n"
         "plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: "
         "0.002, alpha_r: 0.001, K_t: 1.0}\n"
         "identify:\n  logs: [" +
         log +
         "]\n"
         "  columns:\n"
         "    t: {column: time_ms, unit: ms}\n"
         "    tau: {column: iq_A, unit: A, scale: K_t}\n"
         "    theta_m: {column: motor_counts, unit: counts, counts_per_rev: 65536}\n"
         "    theta_l: {column: load_counts, unit: counts, counts_per_rev: 262144}\n"
         "  free: " +
         free + "\n";
}

}  // namespace

TEST_CASE("backlash detection: the width's interval from the covariance of the break points",
          "[identify][detection]") {
  IdentifyResult r;
  r.plant.alpha_l = 0.002, r.plant.alpha_r = 0.001;
  for (const char* n : {"k_l", "alpha_l", "alpha_r"}) {
    ParameterEstimate e;
    e.name = n;
    r.estimates.push_back(e);
  }
  r.covariance = Eigen::Matrix3d::Zero();
  r.covariance(1, 1) = 4e-8, r.covariance(2, 2) = 1e-8, r.covariance(1, 2) = -1e-8;
  r.covariance(2, 1) = -1e-8;
  BacklashDetection d = detect_backlash(r);
  CHECK(d.tested);
  CHECK(d.width == Approx(0.003));
  CHECK(d.std == Approx(std::sqrt(4e-8 + 1e-8 - 2e-8)));  // var(a + b) = Caa + Cbb + 2 Cab
  CHECK(d.ci_low == Approx(0.003 - 1.96 * std::sqrt(3e-8)));
  CHECK(d.detected);
  // A boundary estimate at 0 with a std: the interval reaches below 0 → not detected.
  r.plant.alpha_l = 0.0, r.plant.alpha_r = 1e-5;
  d = detect_backlash(r);
  CHECK_FALSE(d.detected);
  CHECK(d.note.rfind("no:", 0) == 0);
  // A break point not identifiable: not decided (never "yes").
  r.plant.alpha_l = 0.002;
  r.estimates[2].identifiable = false;
  d = detect_backlash(r);
  CHECK_FALSE(d.detected);
  CHECK(d.note.rfind("not decided", 0) == 0);
  // Both fixed: not tested.
  r.estimates.resize(1);
  r.covariance = Eigen::Matrix<double, 1, 1>::Constant(1e-6);
  CHECK_FALSE(detect_backlash(r).tested);
}

TEST_CASE("backlash detection: yes on the paper gear, with the true width inside the interval",
          "[identify][detection]") {
  const PlantParams truth;  // Table I: α_l + α_r = 0.003 rad
  const IdentifyResult r =
      identify({log_of(truth, 10.0, 1)}, test::free_options(truth, kGap, {2.0, 0.5, 0.5, 2.0}));
  REQUIRE(r.status == Status::ok);
  CHECK(r.backlash.tested);
  CHECK(r.backlash.detected);
  CHECK(r.backlash.ci_low <= 0.003);
  CHECK(0.003 <= r.backlash.ci_high);
  CHECK(r.backlash.ci_low > 0.0025);  // far from 0: the gap is ~100 standard errors wide
}

TEST_CASE("covariance max: per parameter the larger standard error, the robust correlation",
          "[identify][covariance]") {
  const PlantParams truth;
  IdentifyOptions o = test::free_options(truth, kGap, {2.0, 0.5, 0.5, 2.0});
  o.covariance = CovarianceKind::max;
  const IdentifyResult r = identify({log_of(truth, 10.0, 3)}, o);
  REQUIRE(r.status == Status::ok);
  REQUIRE(r.covariance_method == "max");
  for (size_t i = 0; i < r.estimates.size(); ++i) {
    const auto& e = r.estimates[i];
    CHECK(e.std == Approx(std::max(e.std_model, e.std_robust)).epsilon(1e-12));
    CHECK(e.ci_high - e.ci_low == Approx(2 * 1.96 * e.std).epsilon(1e-9));
    for (size_t j = 0; j < r.estimates.size(); ++j) {
      const double robust = r.covariance_robust(i, j) /
                            std::sqrt(r.covariance_robust(i, i) * r.covariance_robust(j, j));
      CHECK(r.correlation(i, j) == Approx(robust).margin(1e-12));
    }
  }
}

TEST_CASE("backlash detection: a rigid drive (alpha = 0) reports no backlash and exits 0",
          "[identify][detection][cli]") {
  test::ScratchDir s("rigid");
  std::string exp = realistic_experiment("alpha_l: 0, alpha_r: 0");
  exp.replace(exp.find("t_final: 20"), 11, "t_final: 10");
  s.write("rigid.yaml", exp);
  const auto sim = test::run_cli("simulate rigid.yaml --log rigid.csv --out sim --no-plots", s);
  REQUIRE(sim.rc == 0);
  s.write("id.yaml", drive_problem("rigid.csv",
                                   "{k_l: {initial: 0.4}, k_r: {initial: 0.15}, alpha_l: "
                                   "{initial: 0.001}, alpha_r: {initial: 0.002}}"));
  const auto id = test::run_cli("identify id.yaml --out out --no-plots", s);
  INFO(id.err);
  CHECK(id.rc == 0);
  CHECK(id.err.find("backlash detected: no:") != std::string::npos);
  const auto j = nlohmann::json::parse(test::slurp(s.dir / "out" / "report.json"));
  CHECK(j["status"] == "ok");
  CHECK(j["backlash"]["detected"] == false);
  CHECK(j["backlash"]["ci95"][0].get<double>() <= 0.0);
  CHECK(j["backlash"]["width"].get<double>() < 1e-4);  // against 0.003 of the paper's gear
  CHECK(test::slurp(s.dir / "out" / "identified.yaml").find("# backlash detected: no:") !=
        std::string::npos);
}

TEST_CASE("Coulomb model choice: BIC keeps Coulomb friction at 7 % and drops it at 0",
          "[identify][model_choice]") {
  const std::vector<std::string> names = {"k_l", "k_r", "alpha_l", "alpha_r", "T_cm", "T_cl"};
  PlantParams coulomb;
  coulomb.T_cm = 0.02;  // ≈ 7.5 % of the peak motor torque
  coulomb.T_cl = 0.03;
  {
    IdentifyOptions o = test::free_options(coulomb, names, {2.0, 0.5, 0.5, 2.0, 1.5, 0.7});
    o.compare_coulomb = true;
    const IdentifyResult r = identify({log_of(coulomb, 10.0, 2)}, o);
    INFO(r.coulomb_comparison.note);
    REQUIRE(r.coulomb_comparison.performed);
    CHECK(r.coulomb_comparison.chosen == "coulomb");
    CHECK(r.coulomb_comparison.delta_bic > 100.0);  // decisive
    CHECK(r.status == Status::ok);
    CHECK(r.estimates.size() == names.size());  // the result is the Coulomb fit's
    CHECK(r.coulomb_comparison.coulomb.parameters ==
          r.coulomb_comparison.no_coulomb.parameters + 2);
  }
  {
    const PlantParams plain;
    IdentifyOptions o = test::free_options(plain, names, {2.0, 0.5, 0.5, 2.0, 0.0, 0.0});
    o.free[4].initial = 0.02, o.free[5].initial = 0.03;  // guesses as if it had friction
    o.compare_coulomb = true;
    const IdentifyResult r = identify({log_of(plain, 10.0, 2)}, o);
    INFO(r.coulomb_comparison.note);
    REQUIRE(r.coulomb_comparison.performed);
    CHECK(r.coulomb_comparison.chosen == "no_coulomb");
    CHECK(r.status == Status::ok);
    CHECK(r.estimates.size() == 4);  // the chosen model has no T_cm, T_cl
    CHECK(r.plant.T_cm == 0.0);
    // The richer model fits at least as well, but by less than its BIC penalty 2 ln n.
    const auto& c = r.coulomb_comparison;
    CHECK(c.coulomb.neg2_log_likelihood <= c.no_coulomb.neg2_log_likelihood + 1.0);
    CHECK(c.delta_bic < 0.0);
  }
}

TEST_CASE("realistic log acceptance (one seed): drive export with jitter, guesses off by 2x",
          "[identify][realistic][cli]") {
  // Issue 16 item 5: Coulomb 7.5 % of the peak torques, δ = 0.05 rad, true K_t = 0.98 against
  // the nominal 1, encoders in counts, 1 % timestamp jitter, the torque logged as a current;
  // `gts simulate --log` writes the drive export and `gts identify` reads it back through
  // identify.columns (scale: K_t). α_r fixed (δ and the gap's centre are one direction).
  test::ScratchDir s("realistic");
  s.write("exp.yaml", realistic_experiment("alpha_l: 0.002, alpha_r: 0.001, T_cm: 0.02, T_cl: "
                                           "0.03, delta: 0.05, K_t: 0.98"));
  REQUIRE(test::run_cli("simulate exp.yaml --log real.csv --out sim --no-plots", s).rc == 0);
  s.write("id.yaml",
          drive_problem("real.csv",
                        "{k_l: {initial: 0.4}, k_r: {initial: 0.15}, alpha_l: {initial: 0.001}, "
                        "T_cm: {initial: 0.03}, T_cl: {initial: 0.021}, delta: {initial: 0}, "
                        "K_t: {initial: 1.0}, tau_bias: {initial: 0}}"));
  const auto id = test::run_cli("identify id.yaml --out out --no-plots", s);
  INFO(id.err);
  REQUIRE(id.rc == 0);
  const auto j = nlohmann::json::parse(test::slurp(s.dir / "out" / "report.json"));
  CHECK(j["backlash"]["detected"] == true);
  CHECK(j["coulomb_comparison"]["chosen"] == "coulomb");
  const std::map<std::string, double> truth = {{"k_l", 0.2},   {"k_r", 0.3},     {"alpha_l", 0.002},
                                               {"T_cm", 0.02}, {"T_cl", 0.03},   {"delta", 0.05},
                                               {"K_t", 0.98},  {"tau_bias", 0.0}};
  for (const auto& [name, t] : truth) {
    const auto& e = j["estimates"][name];
    const double v = e["value"].get<double>();
    INFO(name << " = " << v << " ± " << e["std"].get<double>() << " (truth " << t << ")");
    CHECK(e["ci95"][0].get<double>() <= t);
    CHECK(t <= e["ci95"][1].get<double>());
    if (name[0] == 'k') CHECK(std::abs(v - t) < 0.01 * t);
    if (name == "alpha_l") CHECK(std::abs(v - t) < 0.03 * t);
  }
}
