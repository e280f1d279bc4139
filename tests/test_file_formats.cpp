// The files gts writes and reads (issue 13, item 5): pandas-written logs, quoted headers, the
// units line of every CSV, schema_version of every JSON report, shortest round-trip numbers.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>

#include "io/csv.hpp"
#include "io/experiment_log.hpp"
#include "model/errors.hpp"
#include "support/cli_run.hpp"
#include "support/file_formats.hpp"

using namespace gts;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(GTS_SOURCE_DIR) / "tests" / "data";

std::string error_of(const std::string& text) {
  try {
    parse_log(text, "x.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("pandas' DataFrame.to_csv logs are read as `gts identify --log` reads them",
          "[io][csv]") {
  // tests/data/make_pandas_logs.py: the default (an unnamed index column) and quoted names.
  const ExperimentLog a = read_experiment_log((kData / "pandas_log.csv").string(), false);
  const ExperimentLog b = read_experiment_log((kData / "pandas_log_quoted.csv").string(), false);
  REQUIRE(a.size() == 50);
  REQUIRE(b.size() == 50);
  CHECK(a.t[1] == 0.001);
  CHECK(a.tau[1] == 0.01570537953906415);
  CHECK(a.theta_l[1] == 9.86879268536578e-05);
  CHECK(a.t == b.t);
  CHECK(a.tau == b.tau);
  CHECK(a.theta_m == b.theta_m);
  CHECK(a.theta_l == b.theta_l);
}

TEST_CASE("CSV reader: quoted headers and index columns keep every error named", "[io][csv]") {
  const std::string ok = "t,tau,theta_m,theta_l\n0,0.1,0,0\n0.001,0.2,0,0\n";
  CHECK(error_of(ok).empty());
  CHECK(error_of("\"t\",\"tau\",\"theta_m\",\"theta_l\"\n0,0.1,0,0\n0.001,0.2,0,0\n").empty());
  // A quoted header without theta_l.
  std::string e = error_of("\"t\",\"tau\",\"theta_m\"\n0,0.1,0\n0.001,0.2,0\n");
  CHECK(e.find("x.csv:1: missing required column 'theta_l'") != std::string::npos);
  // Index column: the file column is named (pandas' index is column 1).
  e = error_of(",t,tau,theta_m,theta_l\n0,0,0.1,0,0\n1,0.001,nan,0,0\n");
  CHECK(e.find("x.csv:3: row 2, column 'tau' (3): non-finite value 'nan'") != std::string::npos);
  e = error_of(",t,tau,theta_m,theta_l\n0,0,0.1,0,0\n1,0,0.2,0,0\n");
  CHECK(e.find("x.csv:3: row 2, column 't' (2): 0 is not greater") != std::string::npos);
  e = error_of(",t,tau,theta_m,theta_l\n0,0,0.1,0,0\n1,0.001,0.2,0\n");
  CHECK(e.find("x.csv:3: row 2: 4 cells, but the header has 5 columns") != std::string::npos);
  // An unnamed column that is not the first stays an error; so does a duplicate.
  CHECK(error_of("t,,tau,theta_m,theta_l\n0,0,0.1,0,0\n").find("column 2 has no name") !=
        std::string::npos);
  CHECK(error_of(",t,t,tau,theta_m,theta_l\n").find("'t' appears twice (columns 2 and 3)") !=
        std::string::npos);
}

TEST_CASE("CSV reader: the units line is optional, checked when present", "[io][csv]") {
  const std::string rows = "t,tau,theta_m,theta_l\n0,0.1,0,0\n0.001,0.2,0,0\n";
  CHECK(error_of("# units: s,N*m,rad,rad\n" + rows).empty());
  CHECK(error_of("# units: s,N·m,rad,rad\n" + rows).empty());
  std::string e = error_of("# units: s,N*m,rad\n" + rows);
  CHECK(e.find("x.csv:1: units line has 3 units, but the header has 4 columns") !=
        std::string::npos);
  e = error_of("# units: s,N*m,,rad\n" + rows);
  CHECK(e.find("x.csv:1: units line: column 'theta_m' (3) has no unit") != std::string::npos);
  e = error_of("# units: s,N*m,deg,rad\n" + rows);
  CHECK(e.find("column 'theta_m' (3) is in 'deg', but logs are SI: rad") != std::string::npos);
  CsvReadOptions opt;
  opt.read_all = true;
  const CsvTable t = parse_csv("# units: s,rad\na,b\n1,2\n", "u.csv", opt);
  CHECK(t.units == std::vector<std::string>{"s", "rad"});
  CHECK(t.metadata().empty());  // not a "key = value" line
}

TEST_CASE("CSV writer: shortest round-trip numbers, a unit for every column", "[io][csv]") {
  CHECK(format_shortest(0.003) == "0.003");
  CHECK(format_shortest(0.1 + 0.2) == "0.30000000000000004");
  CHECK(format_significant(0.1 + 0.2, 10) == "0.3");
  const std::string text = csv_text({{"t", "s", {0.003, 1e-310, -2.5e300}}});
  CHECK(text == "# units: s\nt\n0.003\n1e-310\n-2.5e+300\n");
  // Bit-identical read-back of random doubles over the whole exponent range.
  std::mt19937_64 rng(13);
  CsvColumn c{"x", "1"};
  for (int i = 0; i < 20000; ++i) {
    double v;
    do {
      const uint64_t bits = rng();
      std::memcpy(&v, &bits, sizeof v);
    } while (!std::isfinite(v));
    c.values.push_back(v);
  }
  c.values.push_back(std::numeric_limits<double>::denorm_min());
  c.values.push_back(std::numeric_limits<double>::max());
  c.values.push_back(-0.0);
  CsvReadOptions opt;
  opt.read_all = true;
  const CsvTable t = parse_csv(csv_text({c}), "rt.csv", opt);
  REQUIRE(t.rows() == c.values.size());
  for (size_t i = 0; i < c.values.size(); ++i) {
    INFO(i);
    CHECK(std::memcmp(&t.column("x")[i], &c.values[i], sizeof(double)) == 0);
  }
  // A unit is never empty nor holds a ',' (a {"t", {}} column does not compile).
  CHECK_THROWS_AS(csv_text({{"t", ""}}), std::invalid_argument);
  CHECK_THROWS_AS(csv_text({{"t", "a,b"}}), std::invalid_argument);
}

TEST_CASE("gts simulate --log and gts reproduce: units lines and schema_version", "[io][cli]") {
  test::ScratchDir s("file_formats");
  auto r = test::run_cli(
      "simulate embedded:paper_pd_observer_square --set simulation.t_final=2 --log log.csv "
      "--out sim",
      s);
  INFO(r.err);
  REQUIRE(r.rc == 0);
  CHECK(test::check_file_formats(s.dir / "sim") >= 2);  // trajectory.csv, metrics.json
  fs::rename(s.dir / "log.csv", s.dir / "sim" / "log.csv");
  CHECK(test::check_file_formats(s.dir / "sim") >= 3);
  // The log reads back through identify's path, units line included.
  CHECK(read_experiment_log((s.dir / "sim" / "log.csv").string(), true).size() > 100);
  r = test::run_cli("reproduce --out rep", s);
  INFO(r.err);
  REQUIRE(r.rc == 0);
  CHECK(test::check_file_formats(s.dir / "rep") >= 6);  // five figure CSVs, runs.json
}
