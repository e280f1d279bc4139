// `gts identify` through the real binary (GTS_CLI): bad logs and problems → exit 2 with a
// message naming row/line and column (or key), nothing written; a good run → exit 0 with
// report.json and an identified.yaml that `gts simulate` accepts; a log that never engages
// one flank → exit 3, status not_identifiable, the parameters named.
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/csv.hpp"
#include "support/cli_run.hpp"
#include "support/file_formats.hpp"
#include "support/identify_cases.hpp"
#include "support/paper_cases.hpp"

using namespace gts;
using gts::test::run_cli;
using gts::test::ScratchDir;
namespace fs = std::filesystem;

namespace {

std::string log_csv(const ExperimentLog& e) {
  return csv_text({{"t", "s", e.t},
                   {"tau", "N*m", e.tau},
                   {"theta_m", "rad", e.theta_m},
                   {"theta_l", "rad", e.theta_l}});
}

// Line `line` (1-based: the units line is 1, the header 2) of a CSV text replaced.
std::string replace_line(const std::string& text, int line, const std::string& with) {
  std::stringstream in(text);
  std::string out, l;
  for (int i = 1; std::getline(in, l); ++i) out += (i == line ? with : l) + "\n";
  return out;
}

const std::string kPlantYaml = gts::test::plant_block_yaml(gts::test::paper_plant());

}  // namespace

TEST_CASE("gts identify: bad logs exit 2 naming row and column, nothing written",
          "[identify][cli]") {
  ScratchDir s("identify_badlogs");
  s.write("plant.yaml", kPlantYaml);
  const ExperimentLog good =
      gts::test::experiment(gts::test::paper_pd_sine(0.2), gts::test::clean_sensors(), "good");
  const std::string text = log_csv(good);
  std::ostringstream row7;
  row7.precision(17);
  row7 << good.t[5] << "," << good.tau[5] << "," << good.theta_m[5] << "," << good.theta_l[5];
  struct Case {
    const char* what;
    std::string csv;
    std::vector<std::string> expect;  // substrings of the message
  };
  std::string constant = "t,tau,theta_m,theta_l\n";
  for (size_t k = 0; k < 50; ++k)
    constant += std::to_string(k * 1e-3) + ",0.25," + std::to_string(1e-4 * k) + ",0\n";
  const std::vector<Case> cases = {
      {"missing column", replace_line(text, 2, "t,tau,theta_m,theta_x"), {"theta_l"}},
      {"non-numeric cell",
       replace_line(text, 11, "0.008,abc,0,0"),
       {"bad.csv:11", "row 9", "'tau'"}},
      {"NaN", replace_line(text, 13, "0.010,0.1,nan,0"), {"bad.csv:13", "row 11", "'theta_m'"}},
      {"time not increasing", replace_line(text, 9, row7.str()), {"bad.csv:9", "row 7", "'t'"}},
      {"too short",
       "t,tau,theta_m,theta_l\n0,0.1,0,0\n0.001,0.2,0,0\n0.002,0.3,0,0\n",
       {"too short", "3 samples"}},
      {"constant torque", constant, {"'tau'", "constant"}},
  };
  for (const auto& c : cases) {
    INFO(c.what);
    s.write("bad.csv", c.csv);
    const auto r = run_cli("identify --log bad.csv --plant plant.yaml --free k_l,k_r --out out", s);
    INFO(r.err);
    CHECK(r.rc == 2);
    CHECK(r.err.find("bad.csv") != std::string::npos);
    for (const auto& e : c.expect) CHECK(r.err.find(e) != std::string::npos);
    CHECK_FALSE(fs::exists(s.dir / "out"));
  }
}

TEST_CASE("gts identify: bad problem keys and options exit 2", "[identify][cli]") {
  ScratchDir s("identify_badkeys");
  s.write("plant.yaml", kPlantYaml);
  const ExperimentLog good =
      gts::test::experiment(gts::test::paper_pd_sine(0.5), gts::test::clean_sensors(), "good");
  s.write("a.csv", log_csv(good));
  s.write("p.yaml", kPlantYaml + "identify: {logs: [a.csv], free: [k_l], segmnet_time: 0.1}\n");
  auto r = run_cli("identify p.yaml --out out", s);
  CHECK(r.rc == 2);
  CHECK(r.err.find("segmnet_time") != std::string::npos);
  s.write("q.yaml", kPlantYaml + "identify: {logs: [a.csv], free: {k_q: {}}}\n");
  r = run_cli("identify q.yaml --out out", s);
  CHECK(r.rc == 2);
  CHECK(r.err.find("k_q") != std::string::npos);
  r = run_cli("identify --log a.csv --plant plant.yaml --free k_l,kappa --out out", s);
  CHECK(r.rc == 2);
  CHECK(r.err.find("kappa") != std::string::npos);
  r = run_cli("identify --log missing.csv --plant plant.yaml --free k_l --out out", s);
  CHECK(r.rc == 2);
  CHECK(r.err.find("missing.csv") != std::string::npos);
  CHECK_FALSE(fs::exists(s.dir / "out"));
}

TEST_CASE("gts identify: a run writes report.json and an identified.yaml gts simulate reads",
          "[identify][cli]") {
  ScratchDir s("identify_good");
  s.write("plant.yaml", kPlantYaml);
  const ExperimentLog good =
      gts::test::experiment(gts::test::paper_pd_sine(5.0), gts::test::clean_sensors(), "good");
  s.write("a.csv", log_csv(good));
  auto r = run_cli(
      "identify --log a.csv --validate a.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r "
      "--set identify.free.k_l.initial=0.4 --set identify.free.k_r.initial=0.15 "
      "--set identify.free.alpha_l.initial=0.001 --set identify.free.alpha_r.initial=0.002 "
      "--out out",
      s);
  INFO(r.err);
  REQUIRE(r.rc == 0);
  // Progress on stderr (throttled: the first event, the default input_hold auto's first fit).
  CHECK(r.err.find("identify: input_hold auto: fit with linear") != std::string::npos);
  const auto j = nlohmann::json::parse(gts::test::slurp(s.dir / "out" / "report.json"));
  CHECK(j["status"] == "ok");
  for (const char* n : {"k_l", "k_r", "alpha_l", "alpha_r"}) {
    const auto& e = j["estimates"][n];
    const double truth = plant_param(PlantParams{}, plant_param_index(n));
    CHECK(e["value"].get<double>() == Approx(truth).epsilon(1e-3));
    CHECK(e["std"].get<double>() > 0);
    CHECK(e["ci95"][0].get<double>() < e["value"].get<double>());
    CHECK(e["ci95"][1].get<double>() > e["value"].get<double>());
  }
  CHECK(j["correlation"]["matrix"].size() == 4);
  CHECK(j["correlation"]["matrix"][1][1].get<double>() == Approx(1.0));
  CHECK(j["fit_percent"].size() == 2);
  CHECK(j["fit_percent"][0]["theta"].get<double>() > 99.9);
  CHECK(j["fit_percent"][1]["held_out"] == true);
  CHECK(j["iterations"].get<int>() > 0);
  CHECK(j["wall_time"].get<double>() > 0);
  CHECK(fs::exists(s.dir / "out" / "fit_1.csv"));
  // The fit plot's legend gives report.json's fit % of each channel, and sits below the
  // panels (not on the data).
  const std::string gp = gts::test::slurp(s.dir / "out" / "fit_1.gp");
  for (const auto& [ch, name] :
       std::vector<std::pair<std::string, std::string>>{{"theta_l", "θ_l"}, {"theta", "θ"}}) {
    char want[96];
    std::snprintf(want, sizeof want, "simulated %s (fit %.2f %%)", name.c_str(),
                  j["fit_percent"][0][ch].get<double>());
    INFO(want);
    CHECK(gp.find(want) != std::string::npos);
  }
  CHECK(gp.find("set key below horizontal") != std::string::npos);
  CHECK(gp.find("set key top right") == std::string::npos);
  CHECK(gp.find("zoom on the first crossing of the gap") != std::string::npos);
  // identified.yaml is a problem `gts simulate` accepts, with the identified plant.
  r = run_cli("simulate out/identified.yaml --out sim --no-plots", s);
  INFO(r.err);
  CHECK(r.rc == 0);
  const auto m = nlohmann::json::parse(gts::test::slurp(s.dir / "sim" / "metrics.json"));
  CHECK(m["status"] == "ok");
}

TEST_CASE("gts identify: one flank never engaged → exit 3, not_identifiable", "[identify][cli]") {
  ScratchDir s("identify_notid");
  s.write("plant.yaml", kPlantYaml);
  SimulationProblem pb = gts::test::paper_pd_sine(4.0);
  pb.reference = Reference{};
  pb.reference.type = Reference::Type::ramp;  // r = 1 rad/s · t: right flank only
  pb.reference.slope = 1.0;
  pb.reference.offset = 0.0;
  pb.reference.time = 0.0;
  const ExperimentLog e = gts::test::experiment(pb, gts::test::acceptance_sensors(4), "ramp");
  s.write("ramp.csv", log_csv(e));
  const auto r = run_cli(
      "identify --log ramp.csv --plant plant.yaml --free k_l,k_r,alpha_l,alpha_r --out out "
      "--no-plots",
      s);
  INFO(r.err);
  CHECK(r.rc == 3);
  const auto j = nlohmann::json::parse(gts::test::slurp(s.dir / "out" / "report.json"));
  CHECK(j["status"] == "not_identifiable");
  const auto names = j["not_identifiable"].get<std::vector<std::string>>();
  CHECK(std::find(names.begin(), names.end(), "k_l") != names.end());
  CHECK(std::find(names.begin(), names.end(), "alpha_l") != names.end());
  CHECK(j["estimates"]["alpha_l"]["std"].is_null());
  CHECK(j["estimates"]["k_r"]["std"].get<double>() > 0);
  CHECK(fs::exists(s.dir / "out" / "identified.yaml"));
}

TEST_CASE("identify: validate_log names the row and column of the first bad value", "[identify]") {
  ExperimentLog e;
  e.name = "x.csv";
  for (int k = 0; k < 30; ++k) {
    e.t.push_back(1e-3 * k);
    e.tau.push_back(0.1 * k);
    e.theta_m.push_back(0);
    e.theta_l.push_back(0);
    e.line.push_back(k + 2);
  }
  CHECK_NOTHROW(validate_log(e));
  ExperimentLog bad = e;
  bad.theta_l[4] = NAN;
  CHECK_THROWS_WITH(validate_log(bad), Catch::Contains("x.csv:6: row 5, column 'theta_l'"));
  bad = e;
  bad.t[9] = bad.t[8];
  CHECK_THROWS_WITH(validate_log(bad), Catch::Contains("x.csv:11: row 10, column 't'"));
  bad = e;
  bad.omega_m.assign(29, 0.0);
  CHECK_THROWS_WITH(validate_log(bad), Catch::Contains("column 'omega_m' has 29 values"));
  bad = e;
  bad.tau.assign(30, 0.3);
  CHECK_THROWS_WITH(validate_log(bad), Catch::Contains("torque is constant"));
  bad = e;
  for (auto* c : {&bad.t, &bad.tau, &bad.theta_m, &bad.theta_l}) c->resize(kMinLogSamples - 1);
  CHECK_THROWS_WITH(validate_log(bad), Catch::Contains("too short"));
}

TEST_CASE("gts identify: the built-in synthetic study (truth, held-out log, Monte Carlo)",
          "[identify][cli]") {
  ScratchDir s("identify_default");
  const auto r = run_cli("identify --set identify.synthetic.monte_carlo=3 --out out --no-plots", s);
  INFO(r.err);
  REQUIRE(r.rc == 0);
  const auto j = nlohmann::json::parse(gts::test::slurp(s.dir / "out" / "report.json"));
  CHECK(j["status"] == "ok");
  for (const char* n : {"k_l", "k_r", "alpha_l", "alpha_r"}) {
    const auto& e = j["estimates"][n];
    CHECK(e["truth"].get<double>() == plant_param(PlantParams{}, plant_param_index(n)));
    // The acceptance tolerances.
    CHECK(std::abs(e["error_relative"].get<double>()) < (n[0] == 'k' ? 0.005 : 0.02));
    CHECK(e["initial"].get<double>() != Approx(e["truth"].get<double>()).epsilon(0.1));
  }
  CHECK(j["fit_percent"][1]["held_out"] == true);
  CHECK(j["fit_percent"][1]["theta_l"].get<double>() > 99.0);
  CHECK(j["monte_carlo"]["runs"] == 3);
  CHECK(j["monte_carlo"]["runs_ok"] == 3);
  // The default input_hold auto on a continuous PD torque, sampled: linear in every seed.
  CHECK(j["input_hold_choice"]["requested"] == "auto");
  CHECK(j["monte_carlo"]["hold_zoh_chosen"] == 0);
  CHECK(fs::exists(s.dir / "out" / "logs" / "train.csv"));
  CHECK(fs::exists(s.dir / "out" / "logs" / "validate.csv"));
  CHECK(fs::exists(s.dir / "out" / "monte_carlo.csv"));
  // fit_*.csv, logs/*.csv, monte_carlo.csv, report.json, monte_carlo.json
  CHECK(gts::test::check_file_formats(s.dir / "out") >= 7);
  // The written training log refits to the same estimates through the shorthand.
  const auto r2 = run_cli(
      "identify --log out/logs/train.csv --plant out/problem.yaml --free k_l,k_r,alpha_l,alpha_r "
      "--set identify.free.k_l.initial=0.4 --set identify.free.k_r.initial=0.15 "
      "--set identify.free.alpha_l.initial=0.001 --set identify.free.alpha_r.initial=0.002 "
      "--out again --no-plots",
      s);
  INFO(r2.err);
  REQUIRE(r2.rc == 0);
  const auto j2 = nlohmann::json::parse(gts::test::slurp(s.dir / "again" / "report.json"));
  for (const char* n : {"k_l", "k_r", "alpha_l", "alpha_r"})
    CHECK(j2["estimates"][n]["value"].get<double>() ==
          Approx(j["estimates"][n]["value"].get<double>()).epsilon(1e-9));
}
