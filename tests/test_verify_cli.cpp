// `gts verify` through the real binary: a short run (seeded subset of the scenario set)
// writes the verdict table and a JSON whose design bound equals the library's; --design
// verifies a design.yaml; bad input exits 2 and writes nothing.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "analysis/theorem4_bounds.hpp"
#include "control/pole_placement.hpp"
#include "support/cli_run.hpp"
#include "support/file_formats.hpp"
#include "support/paper_cases.hpp"

using namespace gts;
namespace fs = std::filesystem;

TEST_CASE("gts verify: a short run writes the verdict table and a consistent JSON",
          "[verify][cli]") {
  test::ScratchDir s("verify_short");
  const test::CliRun r = test::run_cli("verify --scenarios 12 --no-plots --out out", s);
  INFO(r.err);
  REQUIRE(r.rc == 0);
  const std::string md = test::slurp(s.dir / "out" / "README.md");
  CHECK(md.find("| 1.4 | (8) as printed") != std::string::npos);
  CHECK(md.find("**Status: ok**") != std::string::npos);
  const auto j = nlohmann::json::parse(test::slurp(s.dir / "out" / "verification.json"));
  CHECK(j["status"] == "ok");
  CHECK(j["must_hold_failed"] == 0);
  CHECK(j["scenario_set"]["count"] == 12);
  CHECK(j["scenario_set"]["violations_of_corrected_bounds"] == 0);
  // Every claim row has a verdict; the paper's (8) fails, the corrected Theorem 4 holds.
  int n = 0;
  for (const auto& c : j["claims"]) {
    ++n;
    CHECK_FALSE(c["verdict"].get<std::string>().empty());
    if (c["id"] == "1.4") CHECK(c["verdict"] == "fails");
    if (c["id"] == "7.4") CHECK(c["passed"] == true);
  }
  CHECK(n >= 30);
  // The design bound in the JSON is the library's bound for the paper's design.
  ControllerSpec c;
  c.rho = 20.0;
  c.gains = place_poles({-3.0, -3.0, -3.0, -3.0});
  const Theorem4Bound b =
      evaluate_bound(test::paper_plant(), c, PlantState<double>(2.0, 0.5, 10.0, 1.0), 2.0);
  CHECK(j["design_bound"]["deviation_bound"].get<double>() ==
        Approx(b.deviation_bound).epsilon(1e-12));
  CHECK(j["design_bound"]["output_bound"].get<double>() == Approx(b.output_bound).epsilon(1e-12));
  // The CSV behind each plot is there (plots were skipped).
  CHECK(fs::exists(s.dir / "out" / "scenario_bounds.csv"));
  CHECK_FALSE(fs::exists(s.dir / "out" / "scenario_bounds.gp"));
  CHECK(test::check_file_formats(s.dir / "out") >= 10);  // units lines, schema_version
}

TEST_CASE("gts verify --design verifies a design.yaml with its own plant and gains",
          "[verify][cli]") {
  test::ScratchDir s("verify_design");
  const PlantParams p = test::generic_plant();
  s.write("design.yaml",
          "name: tuned\n"
          "plant: {J_m: 0.013, J_l: 0.73, c_m: 0.085, c_l: 0.155, N0: 3.7, k_l: 0.27, k_r: 0.41,\n"
          "        alpha_l: 0.0031, alpha_r: 0.0014}\n"
          "controller: {type: fl, rho: 150, k: [24, 50, 35, 10]}\n"
          "tune: {solver: nlopt, objective: 0.123}\n");
  const test::CliRun r =
      test::run_cli("verify --design design.yaml --scenarios 6 --no-plots --out out", s);
  INFO(r.err);
  REQUIRE(r.rc == 0);
  const auto j = nlohmann::json::parse(test::slurp(s.dir / "out" / "verification.json"));
  CHECK(j["design_source"] == "design.yaml");
  CHECK(j["design_bound"]["rho"] == 150.0);
  CHECK(j["design_bound"]["k"][3] == 10.0);
  ControllerSpec c;
  c.rho = 150.0;
  c.gains.k = Eigen::Vector4d(24, 50, 35, 10);
  c.gains.k_g = feedforward_gain(c.gains.k);
  const Theorem4Bound b = evaluate_bound(p, c, PlantState<double>(2.0, 0.5, 10.0, 1.0), 2.0);
  CHECK(j["design_bound"]["sup_eta"].get<double>() == Approx(b.sup_eta).epsilon(1e-12));
  CHECK(j["design_bound"]["deviation_bound"].get<double>() ==
        Approx(b.deviation_bound).epsilon(1e-12));
  CHECK(j["design_set"]["violations_of_corrected_bounds"] == 0);
  CHECK(j["design_set"]["count"].get<int>() == 33);
}

TEST_CASE("gts verify: bad input exits 2, names the problem and writes nothing", "[verify][cli]") {
  test::ScratchDir s("verify_bad");
  s.write("typo.yaml", "controller: {type: fl, rho: 20, poles: [-3, -3, -3, -3]}\ncontroler: {}\n");
  s.write("pd.yaml", "controller: {type: pd, kp: 0.5, kd: 0.05}\n");
  s.write("nokey.yaml", "name: x\n");
  s.write("badsim.yaml",
          "controller: {type: fl, rho: 20, poles: [-3, -3, -3, -3]}\n"
          "simulation: {t_final: -5}\n");
  struct Case {
    std::string args, expect;
  };
  const Case cases[] = {
      {"verify --design typo.yaml --out out", "unknown key 'controler'"},
      {"verify --design pd.yaml --out out", "controller.type = pd"},
      {"verify --design nokey.yaml --out out", "missing required block 'controller'"},
      {"verify --design missing.yaml --out out", "missing.yaml"},
      {"verify --design badsim.yaml --out out", "t_final"},
      {"verify --scenarios -3 --out out", "--scenarios"},
      {"verify --set controller.rhoo=3 --out out", "controller.rhoo: unknown key"},
      {"verify --set controller.rho=-1 --out out", "controller.rho"},
  };
  for (const auto& c : cases) {
    const test::CliRun r = test::run_cli(c.args, s);
    CAPTURE(c.args, r.err);
    CHECK(r.rc == 2);
    CHECK(r.err.find(c.expect) != std::string::npos);
    CHECK_FALSE(fs::exists(s.dir / "out"));
  }
}
