// Problem files, CSV reading/writing: fields against the YAML text read independently,
// and every kind of bad input raising an InputError that names the place.
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>

#include "control/pole_placement.hpp"
#include "io/csv.hpp"
#include "io/embedded_problems.hpp"
#include "io/problem.hpp"
#include "model/errors.hpp"

using namespace gts;
namespace fs = std::filesystem;

namespace {

const char* kPlant = R"(plant:
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2
  k_r: 0.3
  alpha_l: 0.002
  alpha_r: 0.001
)";

std::string with_plant(const std::string& rest) { return std::string(kPlant) + rest; }

// The InputError message of loading `text`, or "" when it loads.
std::string error_of(const std::string& text, const std::vector<std::string>& sets = {},
                     const std::string& base_dir = ".") {
  try {
    load_problem_text(text, "bad.yaml", sets, base_dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string csv_error(const std::string& text, const CsvReadOptions& opt) {
  try {
    parse_csv(text, "x.csv", opt);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

fs::path temp_dir(const std::string& tag) {
  fs::path d = fs::temp_directory_path() / ("gts_test_" + tag + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST_CASE("embedded paper problems parse to the values of their YAML text", "[io]") {
  REQUIRE(embedded_problems().size() >= 8);
  for (const auto& ep : embedded_problems()) {
    if (ep.name.rfind("paper_", 0) != 0) continue;  // other commands' problems (tune_*, identify_*)
    INFO(ep.name);
    const ProblemFile pf = load_problem("embedded:" + ep.name);
    const YAML::Node raw = YAML::Load(ep.yaml);  // independent reading of the same text
    CHECK(pf.name == raw["name"].as<std::string>());
    for (int i = 0; i < kNumPlantParams; ++i) {
      const std::string& k = plant_param_names()[i];
      CHECK(plant_param(pf.sim.plant, i) == raw["plant"][k].as<double>());
    }
    const char* xs[4] = {"theta_l", "omega_l", "theta_m", "omega_m"};
    for (int i = 0; i < 4; ++i) CHECK(pf.sim.x0[i] == raw["initial_state"][xs[i]].as<double>());
    CHECK(pf.sim.t_final == raw["simulation"]["t_final"].as<double>());
    CHECK(pf.sim.integrator.rtol == raw["simulation"]["rtol"].as<double>());
    CHECK(pf.sim.integrator.atol == raw["simulation"]["atol"].as<double>());
    CHECK(pf.sim.integrator.output_dt == raw["simulation"]["output_dt"].as<double>());
    CHECK(std::string(to_string(pf.sim.controller.type)) ==
          raw["controller"]["type"].as<std::string>());
    CHECK(std::string(to_string(pf.sim.reference.type)) ==
          raw["reference"]["type"].as<std::string>());
    if (raw["controller"]["rho"])
      CHECK(pf.sim.controller.rho == raw["controller"]["rho"].as<double>());
    for (const char* g : {"kp", "kd", "ko", "ks"}) {
      if (!raw["controller"][g]) continue;
      const double v = raw["controller"][g].as<double>();
      const std::string s = g;
      CHECK((s == "kp"   ? pf.sim.controller.kp
             : s == "kd" ? pf.sim.controller.kd
             : s == "ko" ? pf.sim.controller.ko
                         : pf.sim.controller.ks) == v);
    }
    if (pf.sim.reference.type == Reference::Type::step)
      CHECK(pf.sim.reference.value == raw["reference"]["value"].as<double>());
    if (pf.sim.reference.type == Reference::Type::square) {
      CHECK(pf.sim.reference.amplitude == raw["reference"]["amplitude"].as<double>());
      CHECK(pf.sim.reference.period == raw["reference"]["period"].as<double>());
    }
    CHECK(pf.sim.plant_model.kind == DeadzoneKind::hard);
    CHECK_FALSE(pf.has_sensor);
  }
  // Poles at -3 (four times): (s+3)^4 = s^4 + 12 s^3 + 54 s^2 + 108 s + 81.
  const ProblemFile fl = load_problem("embedded:paper_fl_step_rho20");
  CHECK(fl.sim.controller.gains.k[0] == Approx(81).epsilon(1e-14));
  CHECK(fl.sim.controller.gains.k[1] == Approx(108).epsilon(1e-14));
  CHECK(fl.sim.controller.gains.k[2] == Approx(54).epsilon(1e-14));
  CHECK(fl.sim.controller.gains.k[3] == Approx(12).epsilon(1e-14));
  CHECK(fl.sim.controller.gains.k_g == Approx(81).epsilon(1e-12));
}

TEST_CASE("the key table's defaults are the defaults the parser applies", "[io]") {
  const ProblemFile pf = load_problem_text(kPlant, "minimal.yaml");
  CHECK(pf.name == "minimal");
  const SimulationProblem& pb = pf.sim;
  const std::map<std::string, double> applied = {
      {"initial_state.theta_l", pb.x0[0]},
      {"initial_state.omega_l", pb.x0[1]},
      {"initial_state.theta_m", pb.x0[2]},
      {"initial_state.omega_m", pb.x0[3]},
      {"reference.value", pb.reference.value},
      {"reference.initial", pb.reference.initial},
      {"reference.time", pb.reference.time},
      {"reference.amplitude", pb.reference.amplitude},
      {"reference.offset", pb.reference.offset},
      {"reference.period", pb.reference.period},
      {"reference.frequency", pb.reference.frequency},
      {"reference.phase", pb.reference.phase},
      {"reference.slope", pb.reference.slope},
      {"controller.rho", pb.controller.rho},
      {"controller.kp", pb.controller.kp},
      {"controller.kd", pb.controller.kd},
      {"controller.ko", pb.controller.ko},
      {"controller.ks", pb.controller.ks},
      {"controller.sample_time", pb.controller.sample_time},
      {"controller.iota_min", pb.controller.iota_min},
      {"simulation.t_final", pb.t_final},
      {"simulation.rtol", pb.integrator.rtol},
      {"simulation.atol", pb.integrator.atol},
      {"simulation.h_init", pb.integrator.h_init},
      {"simulation.h_min", pb.integrator.h_min},
      {"simulation.max_steps", double(pb.integrator.max_steps)},
      {"simulation.output_dt", pb.integrator.output_dt},
      {"simulation.event_tol", pb.integrator.event_tol},
      {"simulation.event_probes", double(pb.integrator.event_probes)},
      {"simulation.rk4_dt", pb.rk4_dt},
      {"metrics.settling_band", pf.metrics.settling_band},
      {"metrics.tail_fraction", pf.metrics.tail_fraction},
      {"metrics.limit_cycle_tol", pf.metrics.limit_cycle_tol},
      {"metrics.impact_speed_tol", pf.metrics.impact_speed_tol},
      {"metrics.rest_tol", pf.metrics.rest_tol},
      {"sensor.rate", pf.sensor.rate},
      {"sensor.counts_motor", double(pf.sensor.counts_motor)},
      {"sensor.counts_load", double(pf.sensor.counts_load)},
      {"sensor.noise_theta_m", pf.sensor.noise_theta_m},
      {"sensor.noise_theta_l", pf.sensor.noise_theta_l},
      {"sensor.noise_omega_m", pf.sensor.noise_omega_m},
      {"sensor.noise_omega_l", pf.sensor.noise_omega_l},
      {"sensor.noise_tau", pf.sensor.noise_tau},
      {"sensor.noise_tau_relative", pf.sensor.noise_tau_relative},
      {"sensor.seed", double(pf.sensor.seed)},
      {"sensor.jitter", pf.sensor.jitter},
      {"plant.T_cm", pb.plant.T_cm},
      {"plant.T_cl", pb.plant.T_cl},
      {"plant.coulomb_speed", pb.plant.coulomb_speed},
      {"plant.delta", pb.plant.delta},
      {"plant.K_t", pb.plant.K_t},
      {"plant.tau_bias", pb.plant.tau_bias},
  };
  int numeric_defaults = 0;
  for (const auto& k : problem_keys()) {
    if (k.type != KeyType::number && k.type != KeyType::integer) continue;
    char* end = nullptr;
    const double d = std::strtod(k.def, &end);
    if (end == k.def || *end) continue;  // "required", "none", "from poles", ...
    ++numeric_defaults;
    INFO(k.path);
    const auto it = applied.find(k.path);
    REQUIRE(it != applied.end());
    CHECK(it->second == d);
  }
  CHECK(numeric_defaults == int(applied.size()));
  CHECK(std::isinf(pb.controller.torque_limit));  // "none"
  CHECK(std::isinf(pb.integrator.h_max));         // "none"
  // The help text documents every key of the table.
  const std::string help = problem_keys_help();
  for (const auto& k : problem_keys()) {
    const std::string p = k.path;
    const auto dot = p.find('.');
    CHECK(help.find(dot == std::string::npos ? p : p.substr(dot + 1)) != std::string::npos);
  }
}

TEST_CASE("bad problem files name the file, line and key", "[io]") {
  // YAML syntax error: file, line and column.
  std::string e = error_of(with_plant("controller: {type: fl, rho: [1, 2}\n"));
  INFO(e);
  CHECK(e.find("bad.yaml:11:") != std::string::npos);
  CHECK(e.find("syntax") != std::string::npos);
  // Unknown key, with its line (line 13 of the text).
  e = error_of(with_plant("controller:\n  type: fl\n  rhoo: 3\n"));
  CHECK(e.find("bad.yaml:13: controller.rhoo: unknown key") != std::string::npos);
  e = error_of(with_plant("controler: {type: fl}\n"));
  CHECK(e.find("controler") != std::string::npos);
  // Wrong type.
  e = error_of(with_plant("controller: {rho: twenty}\n"));
  CHECK(e.find("controller.rho: expected a number, got 'twenty'") != std::string::npos);
  e = error_of(with_plant("simulation: {max_steps: 1.5}\n"));
  CHECK(e.find("simulation.max_steps: expected an integer") != std::string::npos);
  // Non-finite numbers.
  e = error_of(with_plant("simulation: {t_final: .inf}\n"));
  CHECK(e.find("simulation.t_final: expected a finite number") != std::string::npos);
  e = error_of(with_plant("initial_state: {theta_l: .nan}\n"));
  CHECK(e.find("initial_state.theta_l") != std::string::npos);
  // Non-physical plant.
  e = error_of(std::string(kPlant).replace(std::string(kPlant).find("J_m: 0.01"), 9, "J_m: 0"));
  CHECK(e.find("bad.yaml:2: plant.J_m: got 0 kg·m²: must be > 0") != std::string::npos);
  e = error_of(std::string(kPlant).replace(std::string(kPlant).find("alpha_l: 0.002"), 14,
                                           "alpha_l: -0.002"));
  CHECK(e.find("plant.alpha_l: got -0.002 rad: must be >= 0") != std::string::npos);
  e = error_of("plant: {J_m: 0.01}\n");
  CHECK(e.find("plant: missing required key 'J_l'") != std::string::npos);
  e = error_of("controller: {type: fl}\n");
  CHECK(e.find("plant: missing required block") != std::string::npos);
  // Controller rules.
  e = error_of(with_plant("controller: {rho: 0}\n"));
  CHECK(e.find("controller.rho: got 0 1/(N·m): must be > 0") != std::string::npos);
  e = error_of(with_plant("controller: {rho: -2}\n"));
  CHECK(e.find("controller.rho") != std::string::npos);
  e = error_of(with_plant("controller: {poles: []}\n"));
  CHECK(e.find("controller.poles: need exactly 4 closed-loop poles") != std::string::npos);
  e = error_of(with_plant("controller: {poles: [-3, -3, -3, 0.5]}\n"));
  CHECK(e.find("controller.poles: pole 0.5+0i is not in the open left half-plane") !=
        std::string::npos);
  e = error_of(with_plant("controller: {poles: [-3, -3, -3, \"-2+1i\"]}\n"));
  CHECK(e.find("controller.poles: complex pole without its conjugate") != std::string::npos);
  e = error_of(with_plant("controller: {poles: [-3, {re: -2, im: 0}, -1]}\n"));
  CHECK(e.find("controller.poles[1].im: got 0 1/s: must be > 0") != std::string::npos);
  e = error_of(with_plant("controller: {poles: [-3, -3, -3, -3], k: [81, 108, 54, 13]}\n"));
  CHECK(e.find("controller.k: k4 = 13 disagrees with the poles, which give 12") !=
        std::string::npos);
  e = error_of(with_plant("controller: {k: [81, 108, 54]}\n"));
  CHECK(e.find("controller.k: expected 4 gains") != std::string::npos);
  e = error_of(with_plant(
      "controller: {k: [1, 1, 1, 1]}\n"));  // s^4+s^3+s^2+s+1: roots on |s|=1, Re>0 for two
  CHECK(e.find("controller.k: A_c = A - b k' is not Hurwitz") != std::string::npos);
  e = error_of(with_plant("controller: {type: lqr}\n"));
  CHECK(e.find("controller.type: unknown value 'lqr'") != std::string::npos);
  e = error_of(with_plant("controller: {ks: 1.5}\n"));
  CHECK(e.find("controller.ks: got 1.5: must be in [0, 1]") != std::string::npos);
  e = error_of(with_plant("controller: {torque_limit: 0}\n"));
  CHECK(e.find("controller.torque_limit") != std::string::npos);
  e = error_of(with_plant("controller: {sample_time: -0.001}\n"));
  CHECK(e.find("controller.sample_time") != std::string::npos);
  // Simulation rules.
  for (const char* k : {"t_final", "rtol", "atol", "output_dt", "h_min", "event_tol", "rk4_dt"}) {
    e = error_of(with_plant(std::string("simulation: {") + k + ": 0}\n"));
    CHECK(e.find(std::string("simulation.") + k + ": got 0") != std::string::npos);
  }
  e = error_of(with_plant("simulation: {method: euler}\n"));
  CHECK(e.find("simulation.method: unknown value 'euler'") != std::string::npos);
  e = error_of(with_plant("simulation: {method: rk4, rk4_dt: 0.0003, output_dt: 0.001}\n"));
  CHECK(e.find("whole multiple of rk4_dt") != std::string::npos);
  // Reference keys of another type are rejected.
  e = error_of(with_plant("reference: {type: step, period: 3}\n"));
  CHECK(e.find("reference.period: unknown key") != std::string::npos);
  e = error_of(with_plant("reference: {type: square, period: -1}\n"));
  CHECK(e.find("reference.period: got -1 s: must be > 0") != std::string::npos);
  // Duplicates and bad names.
  e = error_of(with_plant("controller: {rho: 2, rho: 3}\n"));
  CHECK(e.find("controller.rho: key 'rho' appears twice") != std::string::npos);
  e = error_of(with_plant("name: ../../etc\n"));
  CHECK(e.find("name: problem name '../../etc' is not usable") != std::string::npos);
  e = error_of(with_plant("metrics: {tail_fraction: 0}\n"));
  CHECK(e.find("metrics.tail_fraction") != std::string::npos);
  e = error_of(with_plant("sensor: {counts_motor: -1}\n"));
  CHECK(e.find("sensor.counts_motor: got -1: must be >= 0") != std::string::npos);
  e = error_of(with_plant("sensor: {rate: 2000}\nsimulation: {output_dt: 0.001}\n"));
  CHECK(e.find("sensor.rate: sensor rate 2000 Hz is faster than the trajectory grid") !=
        std::string::npos);
  e = error_of(with_plant("plant_model: {deadzone: soft}\n"));
  CHECK(e.find("plant_model.deadzone: unknown value 'soft'") != std::string::npos);
  e = error_of("- just\n- a list\n");
  CHECK(e.find("expected a mapping of top-level keys") != std::string::npos);
}

TEST_CASE("a sensor block sets a trajectory grid that divides the sensor period", "[io]") {
  // No output_dt given: the grid is 1/(rate·m), the coarsest not above 1 ms.
  CHECK(
      load_problem_text(with_plant("sensor: {rate: 1000}\n"), "s.yaml").sim.integrator.output_dt ==
      Approx(1e-3).epsilon(1e-15));
  CHECK(
      load_problem_text(with_plant("sensor: {rate: 2000}\n"), "s.yaml").sim.integrator.output_dt ==
      Approx(5e-4).epsilon(1e-15));
  CHECK(load_problem_text(with_plant("sensor: {rate: 300}\n"), "s.yaml").sim.integrator.output_dt ==
        Approx(1.0 / 1200).epsilon(1e-15));
  CHECK(load_problem_text(with_plant("sensor: {rate: 10}\n"), "s.yaml").sim.integrator.output_dt ==
        Approx(1e-3).epsilon(1e-12));
  // Given explicitly, it is kept, and must not be coarser than the sensor.
  CHECK(load_problem_text(with_plant("sensor: {rate: 100}\nsimulation: {output_dt: 0.01}\n"),
                          "s.yaml")
            .sim.integrator.output_dt == 0.01);
  CHECK_THROWS_AS(load_problem_text(
                      with_plant("sensor: {rate: 101}\nsimulation: {output_dt: 0.01}\n"), "s.yaml"),
                  InputError);
  // Without a sensor block the grid is the simulation's.
  CHECK(load_problem_text(with_plant("simulation: {output_dt: 0.02}\n"), "s.yaml")
            .sim.integrator.output_dt == 0.02);
}

TEST_CASE("pole lists: real, {re, im} pairs and complex strings", "[io]") {
  const ProblemFile pf =
      load_problem_text(with_plant("controller: {poles: [-3, {re: -2, im: 1.5}, -4]}\n"), "p.yaml");
  const auto& c = pf.sim.controller;
  REQUIRE(c.poles.size() == 4);
  // (s+3)(s+4)((s+2)^2 + 2.25) = (s^2+7s+12)(s^2+4s+6.25)
  // = s^4 + 11 s^3 + 46.25 s^2 + 91.75 s + 75
  CHECK(c.gains.k[0] == Approx(75).epsilon(1e-13));
  CHECK(c.gains.k[1] == Approx(91.75).epsilon(1e-13));
  CHECK(c.gains.k[2] == Approx(46.25).epsilon(1e-13));
  CHECK(c.gains.k[3] == Approx(11).epsilon(1e-13));
  const ProblemFile ps = load_problem_text(
      with_plant("controller: {poles: [-3, \"-2+1.5i\", \"-2-1.5i\", -4]}\n"), "p.yaml");
  for (int i = 0; i < 4; ++i)
    CHECK(ps.sim.controller.gains.k[i] == Approx(c.gains.k[i]).epsilon(1e-14));
  // Gains given directly: k_g defaults to feedforward_gain(k) = k1; poles are A_c's.
  const ProblemFile pk =
      load_problem_text(with_plant("controller: {k: [81, 108, 54, 12]}\n"), "k.yaml");
  CHECK(pk.sim.controller.gains.k_g == Approx(81).epsilon(1e-12));
  for (const auto& p : pk.sim.controller.poles) CHECK(std::abs(p + 3.0) < 1e-3);  // 4-fold root
  const ProblemFile pg =
      load_problem_text(with_plant("controller: {k: [81, 108, 54, 12], k_g: 70}\n"), "k.yaml");
  CHECK(pg.sim.controller.gains.k_g == 70);
  // Both poles and k (as `gts tune` writes a design) are accepted when they agree.
  const ProblemFile pb = load_problem_text(
      with_plant("controller: {poles: [-3, -3, -3, -3], k: [81, 108, 54, 12], k_g: 81}\n"),
      "d.yaml");
  CHECK(pb.sim.controller.gains.k[3] == 12);
  CHECK(pb.sim.controller.gains.k_g == 81);
}

TEST_CASE("overrides (--set) apply before the strict parse", "[io]") {
  const std::string text = with_plant("controller: {type: fl, rho: 20}\n");
  const ProblemFile a = load_problem_text(
      text, "o.yaml",
      {"controller.rho=2", "controller.poles=[-2,-2,-3,-3]", "simulation.t_final=3"});
  CHECK(a.sim.controller.rho == 2);
  CHECK(a.sim.t_final == 3);
  CHECK(a.sim.controller.gains.k[0] == Approx(36).epsilon(1e-14));  // 2·2·3·3
  const ProblemFile b = load_problem_text(text, "o.yaml", {"plant.alpha_l=0.004"});
  CHECK(b.sim.plant.alpha_l == 0.004);
  // A mistyped key is an unknown-key error that points at the --set.
  std::string e = error_of(text, {"controller.rhoo=2"});
  CHECK(e.find("controller.rhoo: unknown key 'rhoo'") != std::string::npos);
  CHECK(e.find("[from --set controller.rhoo=2]") != std::string::npos);
  e = error_of(text, {"controller.rho=abc"});
  CHECK(e.find("bad.yaml: controller.rho: expected a number, got 'abc' [from --set") !=
        std::string::npos);
  e = error_of(text, {"controller.rho"});
  CHECK(e.find("expected key.path=value") != std::string::npos);
  // Removing a key with ~ restores its default.
  const ProblemFile c = load_problem_text(text, "o.yaml", {"controller.rho=~"});
  CHECK(c.sim.controller.rho == ControllerSpec{}.rho);
}

TEST_CASE("piecewise-linear reference from a CSV next to the problem file", "[io]") {
  const fs::path dir = temp_dir("pwl");
  { std::ofstream(dir / "ref.csv") << "# a ramp then hold\nt,ref\n0,0\n1,2\n3,2\n"; }
  const ProblemFile pf = load_problem_text(with_plant("reference: {type: pwl, file: ref.csv}\n"),
                                           (dir / "p.yaml").string(), {}, dir.string());
  CHECK(pf.sim.reference(0.5) == Approx(1.0).epsilon(1e-15));
  CHECK(pf.sim.reference(2.0) == 2.0);
  { std::ofstream(dir / "bad.csv") << "t,ref\n0,0\n1,2\n1,3\n"; }
  std::string e = error_of(with_plant("reference: {type: pwl, file: bad.csv}\n"), {}, dir.string());
  CHECK(e.find("reference.file: piecewise-linear reference:") != std::string::npos);
  CHECK(e.find("bad.csv:4: row 3, column 't' (1): 1 is not greater") != std::string::npos);
  e = error_of(with_plant("reference: {type: pwl, file: missing.csv}\n"), {}, dir.string());
  CHECK(e.find("missing.csv: cannot open") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("CSV reader errors name the row and the column", "[io]") {
  CsvReadOptions log;
  log.required = {"t", "tau", "theta_m", "theta_l"};
  log.optional = {"omega_m", "omega_l"};
  log.increasing = "t";
  log.min_rows = 2;
  std::string e = csv_error("t,tau,theta_m\n0,0,0\n1,0,0\n", log);
  CHECK(e.find("x.csv:1: missing required column 'theta_l'") != std::string::npos);
  e = csv_error("t,tau,theta_m,theta_l\n0,0,0,0\n0.001,0,abc,0\n", log);
  CHECK(e.find("x.csv:3: row 2, column 'theta_m' (3): not a number: 'abc'") != std::string::npos);
  e = csv_error("# meta\nt,tau,theta_m,theta_l\n0,0,0,0\n0.001,nan,0,0\n", log);
  CHECK(e.find("x.csv:4: row 2, column 'tau' (2): non-finite value 'nan'") != std::string::npos);
  e = csv_error("t,tau,theta_m,theta_l\n0,0,0,0\n0.001,0,0,-inf\n", log);
  CHECK(e.find("row 2, column 'theta_l' (4): non-finite") != std::string::npos);
  e = csv_error("t,tau,theta_m,theta_l\n0,0,0,0\n0.002,0,0,0\n0.002,0,0,0\n", log);
  CHECK(e.find(
            "x.csv:4: row 3, column 't' (1): 0.002 is not greater than the previous row's 0.002") !=
        std::string::npos);
  e = csv_error("t,tau,theta_m,theta_l\n0,0,0,0\n", log);
  CHECK(e.find("1 data rows, need at least 2") != std::string::npos);
  e = csv_error("t,tau,theta_m,theta_l\n0,0,0,0\n1,0,0\n", log);
  CHECK(e.find("x.csv:3: row 2: 3 cells, but the header has 4 columns") != std::string::npos);
  e = csv_error("t,tau,theta_m,theta_l\n0,0,,0\n1,0,0,0\n", log);
  CHECK(e.find("row 1, column 'theta_m' (3): empty cell") != std::string::npos);
  e = csv_error("t,tau,t,theta_l\n", log);
  CHECK(e.find("column 't' appears twice") != std::string::npos);
  CHECK(csv_error("", log).find("empty CSV") != std::string::npos);
  // A good log with comments, metadata, blank lines, CRLF and an extra ignored column.
  const SensorLog l = parse_log(
      "# gts sensor log\r\n# plant.k_l = 0.2\r\nt,tau,theta_m,theta_l,omega_l,label\r\n"
      "0,1,2,3,4,x\r\n\r\n0.5,1.5,2.5,3.5,4.5,y\r\n",
      "good.csv");
  REQUIRE(l.size() == 2);
  CHECK(l.tau[1] == 1.5);
  CHECK(l.theta_l[1] == 3.5);
  CHECK(l.has_omega_l());
  CHECK_FALSE(l.has_omega_m());
  CHECK(l.lines[1] == 6);
  REQUIRE(l.metadata.size() == 1);
  CHECK(l.metadata[0].first == "plant.k_l");
  CHECK(l.metadata[0].second == "0.2");
}

TEST_CASE("CSV writer round-trips doubles exactly (shortest text)", "[io]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  CsvColumn a{"t", "s"}, b{"x", "rad"};
  for (int i = 0; i < 1000; ++i) {
    a.values.push_back(i * 0.001);
    b.values.push_back(u(rng) * std::pow(10.0, (i % 41) - 20));
  }
  CsvReadOptions opt;
  opt.read_all = true;
  const CsvTable t = parse_csv(csv_text({a, b}, {"comment"}), "rt.csv", opt);
  REQUIRE(t.rows() == 1000);
  CHECK(t.comments.at(0) == "comment");
  for (size_t i = 0; i < 1000; ++i) {
    CHECK(t.column("t")[i] == a.values[i]);
    CHECK(t.column("x")[i] == b.values[i]);
  }
  CHECK(t.units == std::vector<std::string>{"s", "rad"});
  CHECK_THROWS_AS(csv_text({a, CsvColumn{"short", "1", {1.0}}}), std::invalid_argument);
}
