// `gts identify` on a drive's own export (issue 16): --column maps its names and units,
// --motor-only fits the motor side and reports the identifiable subset (exit 3), and bad
// mappings exit 2 naming the option or key, nothing written.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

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

// The log as a drive would export it: time in ms, the current iq = τ/K_t (K_t 0.12 N·m/A),
// the motor encoder in counts (2^16 per rev), the load in degrees; no units line.
std::string drive_export(const ExperimentLog& e) {
  std::vector<double> ms, iq, counts, deg;
  for (size_t k = 0; k < e.size(); ++k) {
    ms.push_back(1e3 * e.t[k]);
    iq.push_back(e.tau[k] / 0.12);
    counts.push_back(std::round(e.theta_m[k] / (2.0 * M_PI) * 65536.0));
    deg.push_back(e.theta_l[k] * 180.0 / M_PI);
  }
  std::string text = csv_text(
      {{"time_ms", "ms", ms}, {"iq_A", "A", iq}, {"pos", "1", counts}, {"load_deg", "deg", deg}});
  return text.substr(text.find('\n') + 1);  // without the "# units:" line
}

const char* kMap =
    "--column t=time_ms,unit=ms --column tau=iq_A,unit=A,scale=0.12 "
    "--column theta_m=pos,unit=counts,counts_per_rev=65536 --column theta_l=load_deg,unit=deg ";

}  // namespace

TEST_CASE("gts identify --column: a drive export identified as its SI log",
          "[identify][cli][log]") {
  ScratchDir s("identify_columns");
  s.write("plant.yaml", gts::test::plant_block_yaml(gts::test::paper_plant()));
  // Acceptance sensors: the motor encoder already has 2^16 counts/rev, so the export's counts
  // are exact and the export holds the SI log's numbers up to rounding.
  const ExperimentLog log =
      gts::test::experiment(gts::test::paper_pd_sine(5.0), gts::test::acceptance_sensors(4), "x");
  s.write("export.csv", drive_export(log));
  s.write("si.csv", csv_text({{"t", "s", log.t},
                              {"tau", "N*m", log.tau},
                              {"theta_m", "rad", log.theta_m},
                              {"theta_l", "rad", log.theta_l}}));
  const std::string fixed =
      "--set identify.free.k_l.initial=0.4 --set identify.free.k_r.initial=0.15 "
      "--set identify.free.alpha_l.initial=0.001 --set identify.free.alpha_r.initial=0.002 ";
  auto r = run_cli(std::string("identify --log si.csv --plant plant.yaml --free "
                               "k_l,k_r,alpha_l,alpha_r --no-plots --out si ") +
                       fixed,
                   s);
  REQUIRE(r.rc == 0);
  const auto j_si = nlohmann::json::parse(gts::test::slurp(s.dir / "si" / "report.json"));
  r = run_cli(std::string("identify --log export.csv --plant plant.yaml --free "
                          "k_l,k_r,alpha_l,alpha_r --no-plots --out out ") +
                  kMap + fixed,
              s);
  INFO(r.err);
  REQUIRE(r.rc == 0);
  CHECK(r.err.find("median dt 0.001 s") != std::string::npos);
  const auto j = nlohmann::json::parse(gts::test::slurp(s.dir / "out" / "report.json"));
  // The same numbers as the SI log's fit (the conversions lose only the last digits).
  for (const char* n : {"k_l", "k_r", "alpha_l", "alpha_r"})
    CHECK(j["estimates"][n]["value"].get<double>() ==
          Approx(j_si["estimates"][n]["value"].get<double>()).epsilon(1e-6));
  CHECK(j["fit_percent"][0]["sampling"]["gaps"] == 0);
  CHECK(j["input_hold_choice"]["requested"] == "auto");  // the default
  CHECK(j["input_hold_choice"]["chosen"] == "linear");   // a continuous torque, sampled

  // Bad mappings: exit 2, the option or key and the value named, nothing written.
  struct Bad {
    std::string args;
    std::vector<std::string> expect;
  };
  const std::vector<Bad> bad = {
      {"--column theta_m=pos,unit=furlongs", {"identify.columns.theta_m.unit", "furlongs"}},
      {"--column theta_m=position", {"'position'", "identify.columns.theta_m.column"}},
      {"--column theta_m=pos,units=counts", {"identify.columns.theta_m", "units"}},
      {"--column tau=iq_A,scale=K_t", {"identify.columns.tau.scale", "plant.K_t", "free"}},
      {"--column tau=iq_A,scale=Kt", {"identify.columns.tau.scale", "Kt", "number"}},
      {"--column theta_m", {"--column 'theta_m'", "MODEL=CSV"}},
  };
  for (const auto& b : bad) {
    r = run_cli("identify --log export.csv --plant plant.yaml --free k_l --out bad " +
                    std::string(kMap) + b.args,
                s);
    INFO(b.args << ": " << r.err);
    CHECK(r.rc == 2);
    for (const auto& e : b.expect) CHECK(r.err.find(e) != std::string::npos);
    CHECK_FALSE(fs::exists(s.dir / "bad"));
  }
}

TEST_CASE("gts identify --motor-only: the identifiable subset, exit 3", "[identify][cli][log]") {
  ScratchDir s("identify_motor_only");
  s.write("plant.yaml", gts::test::plant_block_yaml(gts::test::paper_plant()));
  const ExperimentLog log =
      gts::test::experiment(gts::test::paper_pd_sine(5.0), gts::test::acceptance_sensors(2), "x");
  std::string text = drive_export(log);
  s.write("export.csv", text);
  // The load column is in the file but not read (no --column theta_l: motor only).
  const auto r = run_cli(
      "identify --log export.csv --plant plant.yaml --free J_m,c_m,alpha_l,alpha_r --motor-only "
      "--column t=time_ms,unit=ms --column tau=iq_A,unit=A,scale=0.12 "
      "--column theta_m=pos,unit=counts,counts_per_rev=65536 --no-plots --out out",
      s);
  INFO(r.err);
  REQUIRE(r.rc == 3);
  CHECK(r.err.find("NOT identifiable (no estimate): alpha_l alpha_r") != std::string::npos);
  const auto j = nlohmann::json::parse(gts::test::slurp(s.dir / "out" / "report.json"));
  CHECK(j["status"] == "not_identifiable");
  CHECK(j["sensors"] == "motor_only");
  CHECK(j["identifiable"] == nlohmann::json({"J_m", "c_m"}));
  CHECK(j["estimates"]["alpha_r"]["status"] == "not_identifiable");
  CHECK(j["estimates"]["alpha_r"]["value"].is_null());
  CHECK(j["estimates"]["J_m"]["value"].get<double>() == Approx(0.01).epsilon(0.01));
  CHECK(j["fit_percent"][0]["theta_l"].is_null());
}
