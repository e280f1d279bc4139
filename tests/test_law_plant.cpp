// The `law_plant:` block of `gts simulate` problems (the control law's model of the plant,
// SimulationProblem::law_plant) and the per-scenario recheck files of a robust `gts tune`
// (DIR/scenarios/<name>.yaml: true plant as plant:, nominal plant as law_plant:).
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/metrics.hpp"
#include "io/csv.hpp"
#include "io/problem.hpp"
#include "support/cli_run.hpp"
#include "support/paper_cases.hpp"

using namespace gts;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kPlantBlock = test::plant_block_yaml(test::paper_plant());
const char* kLoop =
    "reference: {type: step, value: 2.0}\n"
    "controller: {type: fl, rho: 20}\n"
    "simulation: {t_final: 3, rtol: 1.0e-9, atol: 1.0e-11, output_dt: 0.001}\n";

json read_json(const fs::path& p) { return json::parse(test::slurp(p)); }

// trajectory.csv as numbers, every column.
CsvTable read_trajectory(const fs::path& p) {
  CsvReadOptions o;
  o.required = {"t", "tau", "theta_l", "theta_m"};
  o.read_all = true;
  return read_csv(p.string(), o);
}

}  // namespace

TEST_CASE("gts simulate law_plant: bad input exits 2 naming the key, writes nothing",
          "[cli][law_plant][errors]") {
  test::ScratchDir s("law_plant_bad");
  struct Case {
    std::string yaml, sets, needle;
  };
  const std::vector<Case> cases = {
      {"law_plant: {k_x: 0.2}\n", "", "law_plant.k_x: unknown key 'k_x'"},
      {"law_plant: {k_l: -0.2}\n", "", "law_plant.k_l"},
      {"law_plant: {alpha_r: .nan}\n", "", "law_plant.alpha_r"},
      {"law_plant: 3\n", "", "law_plant"},
      {"", " --set law_plant.J_m=0", "law_plant.J_m"},
      {"", " --set law_plant.N0=-5", "law_plant.N0"},
      {"", " --set law_plant.kl=0.2", "law_plant.kl: unknown key"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const std::string file = "bad" + std::to_string(i++) + ".yaml";
    s.write(file, kPlantBlock + c.yaml + kLoop);
    const test::CliRun r = test::run_cli("simulate " + file + " --no-plots --out out" + c.sets, s);
    INFO(c.yaml << c.sets << "\n" << r.err);
    CHECK(r.rc == 2);
    CHECK(r.err.find(c.needle) != std::string::npos);
    CHECK_FALSE(fs::exists(s.dir / "out"));
  }
}

TEST_CASE(
    "gts simulate law_plant: equal to plant changes nothing; a mismatch equals the "
    "library run with SimulationProblem::law_plant",
    "[cli][law_plant]") {
  test::ScratchDir s("law_plant");
  s.write("plain.yaml", kPlantBlock + kLoop);
  s.write("same.yaml",
          kPlantBlock + test::plant_block_yaml(test::paper_plant(), "law_plant") + kLoop);
  for (const char* f : {"plain", "same"}) {
    const test::CliRun r =
        test::run_cli(std::string("simulate ") + f + ".yaml --no-plots --out " + f, s);
    INFO(r.err);
    REQUIRE(r.rc == 0);
  }
  // Same law model → the same trajectory, to the last digit.
  const std::string plain = test::slurp(s.dir / "plain" / "trajectory.csv");
  CHECK(plain.size() > 1000);
  CHECK(plain == test::slurp(s.dir / "same" / "trajectory.csv"));

  // The law believes k_l = 0.25 and alpha_l = 0.003 (a partial block: the rest is `plant`).
  const test::CliRun r = test::run_cli(
      "simulate plain.yaml --no-plots --out mis --set law_plant.k_l=0.25 --set "
      "law_plant.alpha_l=0.003",
      s);
  INFO(r.err);
  REQUIRE(r.rc == 0);
  ProblemFile pf = load_problem_text(kPlantBlock + kLoop, "plain.yaml");
  REQUIRE_FALSE(pf.sim.law_plant);
  PlantParams law = pf.sim.plant;
  law.k_l = 0.25;
  law.alpha_l = 0.003;
  pf.sim.law_plant = law;
  const SimulationResult lib = simulate(pf.sim);
  REQUIRE(lib.stats.status == Status::ok);
  const CsvTable mis = read_trajectory(s.dir / "mis" / "trajectory.csv");
  const CsvTable ref = read_trajectory(s.dir / "plain" / "trajectory.csv");
  REQUIRE(mis.rows() == lib.traj.t.size());
  double d_lib = 0.0, d_plain = 0.0;
  for (size_t k = 0; k < mis.rows(); ++k) {
    d_lib = std::max({d_lib, std::abs(mis.column("theta_l")[k] - lib.traj.x[k][0]),
                      std::abs(mis.column("theta_m")[k] - lib.traj.x[k][2]),
                      std::abs(mis.column("tau")[k] - lib.traj.tau[k])});
    d_plain = std::max(d_plain, std::abs(mis.column("theta_l")[k] - ref.column("theta_l")[k]));
  }
  INFO("CLI vs library with law_plant: " << d_lib << "; vs the matched law: " << d_plain << " rad");
  CHECK(d_lib == 0.0);    // the same computation, written with %.17g
  CHECK(d_plain > 1e-4);  // the mismatch is visible
  // The metrics use the law's model too (the equilibrium set of the mismatched law).
  const Metrics m = compute_metrics(pf.sim, lib, pf.metrics);
  const json mj = read_json(s.dir / "mis" / "metrics.json");
  CHECK(mj["steady_state_error_worst"].get<double>() ==
        Approx(m.steady_state_error_worst.value()).epsilon(1e-15));
  CHECK(mj["final_error"].get<double>() == Approx(m.final_error).epsilon(1e-15));
  CHECK(mj["law_plant"]["alpha_l"].get<double>() == 0.003);
  const json pj = read_json(s.dir / "plain" / "metrics.json");
  CHECK_FALSE(pj.contains("law_plant"));
  CHECK(std::abs(mj["steady_state_error_worst"].get<double>() -
                 pj["steady_state_error_worst"].get<double>()) > 1e-6);
}

TEST_CASE(
    "gts tune, robust problem: gts simulate of every scenarios/<name>.yaml reproduces "
    "report.json's per-scenario metrics",
    "[cli][law_plant][tune]") {
  test::ScratchDir s("robust_scenarios");
  // tune_robust with three of its scenarios (nominal, a worn plant, another initial state)
  // and small budgets: a few seconds.
  const std::string sets =
      " --set 'scenarios=[{name: nominal}, {name: worn_alpha_x2, plant_scale: {alpha_l: 2.0, "
      "alpha_r: 2.0}}, {name: soft_k_x0.8, plant_scale: {k_l: 0.8, k_r: 0.8}}, {name: "
      "step_from_rest, "
      "initial_state: {theta_l: 1.8, omega_l: 0.0, theta_m: 9.0, omega_m: 0.0}}]'"
      " --set solver.global_max_evals=40 --set solver.local_max_evals=40"
      " --set 'design.poles=[{type: real, multiplicity: 4, rate: [1, 5]}]'";
  const test::CliRun t =
      test::run_cli("tune embedded:tune_robust --no-plots --out tuned" + sets, s);
  INFO(t.err);
  REQUIRE((t.rc == 0 || t.rc == 3));  // a small budget may end not_converged / infeasible
  const json rep = read_json(s.dir / "tuned" / "report.json");
  const json& sc = rep["tuned"]["scenarios"];
  REQUIRE(sc.size() == 4);
  const PlantParams nominal = test::paper_plant();  // tune_robust's plant: Table I
  int checked = 0;
  for (const auto& scen : sc) {
    const std::string name = scen["name"].get<std::string>();
    const fs::path file = s.dir / "tuned" / "scenarios" / (name + ".yaml");
    INFO("scenario " << name);
    REQUIRE(fs::exists(file));
    // The file's plants: the scenario's true plant, and the nominal plant for the law.
    const ProblemFile pf = load_problem(file.string());
    REQUIRE(pf.sim.law_plant);
    for (int i = 0; i < kNumPlantParams; ++i) {
      const std::string& key = plant_param_names()[i];
      CHECK(plant_param(pf.sim.plant, i) == scen["plant"][key].get<double>());
      CHECK(plant_param(*pf.sim.law_plant, i) == plant_param(nominal, i));
    }
    for (int i = 0; i < 4; ++i) CHECK(pf.sim.x0[i] == scen["initial_state"][i].get<double>());
    const test::CliRun r =
        test::run_cli("simulate '" + file.string() + "' --no-plots --out sim_" + name, s);
    INFO(r.err);
    REQUIRE(r.rc == 0);
    const json m = read_json(s.dir / ("sim_" + name) / "metrics.json");
    const json& want = scen["metrics"];
    for (const char* k : {"steady_state_error_worst", "final_error", "torque_peak", "iae",
                          "peak_deviation", "contact_switches", "impact_speed_max"}) {
      INFO(k << ": simulate " << m[k] << ", report " << want[k]);
      CHECK(m[k].get<double>() == Approx(want[k].get<double>()).epsilon(1e-9).margin(1e-300));
    }
    if (want["settling_time"].is_null())
      CHECK(m["settling_time"].is_null());
    else
      CHECK(m["settling_time"].get<double>() ==
            Approx(want["settling_time"].get<double>()).epsilon(1e-9));
    ++checked;
  }
  CHECK(checked == 4);
  // A single-scenario problem writes no scenarios folder.
  const test::CliRun one = test::run_cli(
      "tune embedded:tune_robust --no-plots --out single --set 'scenarios=[{name: nominal}]'"
      " --set solver.global_max_evals=10 --set solver.local_max_evals=10",
      s);
  INFO(one.err);
  REQUIRE((one.rc == 0 || one.rc == 3));
  CHECK_FALSE(fs::exists(s.dir / "single" / "scenarios"));
}
