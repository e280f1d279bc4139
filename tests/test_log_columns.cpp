// Log input (issue 16): the column mapping of identify.columns (names, units, fixed scales),
// the motor-encoder-only mode, and the sampling statistics of irregular timestamps.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "identify/sampling.hpp"
#include "io/csv.hpp"
#include "io/identify_problem.hpp"
#include "model/errors.hpp"

using namespace gts;

namespace {

// A problem file whose identify block ends with `extra` (indented two spaces).
IdentifyProblem problem_with(const std::string& extra) {
  const std::string text =
      "plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, "
      "alpha_l: 0.002, alpha_r: 0.001}\n"
      "identify:\n  logs: [a.csv]\n  free: [k_l]\n" +
      extra;
  return parse_identify_problem(load_yaml_text(text, "p.yaml"), "p", ".");
}

std::string problem_error(const std::string& extra) {
  try {
    problem_with(extra);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A drive export: time in ms, torque as a current, encoder counts, load in degrees.
const char* kExport =
    "time_ms,iq_A,pos,load_deg,speed_rpm\n"
    "0,0.5,0,0,0\n"
    "1,1.0,131072,90,60\n"
    "2.5,-2.0,65536,180,-30\n";

std::string log_error(const std::string& csv, const LogReadOptions& ro) {
  try {
    parse_log(csv, "x.csv", 2, {}, ro);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("log columns: a drive export read through identify.columns, SI values", "[log]") {
  const IdentifyProblem pb = problem_with(
      "  columns:\n"
      "    t: {column: time_ms, scale: 0.001}\n"
      "    tau: {column: iq_A, unit: A, scale: 0.12}\n"
      "    theta_m: {column: pos, unit: counts, counts_per_rev: 131072}\n"
      "    theta_l: {column: load_deg, unit: deg}\n"
      "    omega_m: {column: speed_rpm, unit: rpm}\n");
  const SensorLog log = parse_log(kExport, "x.csv", 2, {}, pb.columns);
  REQUIRE(log.size() == 3);
  // Expectations written out: ms → s, A · K_t, counts · 2π/131072, deg · π/180, rpm · 2π/60.
  CHECK(log.t[2] == Approx(0.0025));
  CHECK(log.tau[1] == Approx(0.12));
  CHECK(log.tau[2] == Approx(-0.24));
  CHECK(log.theta_m[1] == Approx(2.0 * M_PI));
  CHECK(log.theta_m[2] == Approx(M_PI));
  CHECK(log.theta_l[1] == Approx(M_PI / 2.0));
  CHECK(log.omega_m[1] == Approx(2.0 * M_PI));
  CHECK(log.omega_m[2] == Approx(-M_PI));
  CHECK_FALSE(log.has_omega_l());
}

TEST_CASE("log columns: without a mapping the reader is unchanged", "[log]") {
  const IdentifyProblem pb = problem_with("");
  CHECK(pb.columns.columns.empty());
  CHECK_FALSE(pb.columns.motor_only);
  const std::string csv = "t,tau,theta_m,theta_l\n0,1,0,0\n0.001,2,0.001,0.0002\n";
  const SensorLog a = parse_log(csv, "x.csv");
  const SensorLog b = parse_log(csv, "x.csv", 2, {}, pb.columns);
  CHECK(a.theta_m == b.theta_m);
  CHECK(a.tau == b.tau);
  // The drive export's own names are not log columns: the old message, naming the column.
  CHECK(has(log_error(kExport, pb.columns), "missing required column 't'"));
}

TEST_CASE("log columns: tau's scale K_t reads the current as it is, K_t given or free", "[log]") {
  const std::string head =
      "plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, "
      "alpha_l: 0.002, alpha_r: 0.001";
  const std::string cols = "  columns:\n    tau: {column: iq_A, unit: A, scale: K_t}\n";
  for (const std::string& text :
       {head + ", K_t: 0.12}\nidentify:\n  logs: [a.csv]\n  free: [k_l]\n" + cols,
        head + "}\nidentify:\n  logs: [a.csv]\n  free: [k_l, K_t]\n" + cols}) {
    const IdentifyProblem pb = parse_identify_problem(load_yaml_text(text, "p.yaml"), "p", ".");
    REQUIRE(pb.columns.mapped("tau"));
    CHECK(pb.columns.columns.at("tau").scale_is_K_t);
    CHECK(pb.columns.factor("tau") == 1.0);  // the model multiplies by K_t, not the reader
  }
}

TEST_CASE("log columns: bad mappings name the key and the value", "[log]") {
  std::string e = problem_error("  columns:\n    theta_m: {column: pos, units: counts}\n");
  CHECK(has(e, "p.yaml"));
  CHECK(has(e, "identify.columns.theta_m"));
  CHECK(has(e, "units"));
  e = problem_error("  columns:\n    theta_m: {column: pos, unit: furlongs}\n");
  CHECK(has(e, "identify.columns.theta_m.unit"));
  CHECK(has(e, "furlongs"));
  CHECK(has(e, "counts"));  // lists the allowed units
  e = problem_error("  columns:\n    theta_m: {column: pos, unit: counts}\n");
  CHECK(has(e, "counts_per_rev"));
  // scale: K_t names the plant's torque constant: it must be given or free.
  e = problem_error("  columns:\n    tau: {column: iq_A, scale: K_t}\n");
  CHECK(has(e, "identify.columns.tau.scale"));
  CHECK(has(e, "plant.K_t"));
  CHECK(has(e, "identify.free: K_t"));
  e = problem_error("  columns:\n    tau: {column: iq_A, scale: Kt}\n");
  CHECK(has(e, "must be a number"));
  e = problem_error("  columns:\n    theta_m: {column: pos, scale: K_t}\n");
  CHECK(has(e, "identify.columns.theta_m.scale"));
  CHECK(has(e, "must be a number"));
  e = problem_error("  columns:\n    tau: {column: iq_A, unit: A}\n");
  CHECK(has(e, "torque constant"));
  e = problem_error("  columns:\n    position: pos\n");
  CHECK(has(e, "position"));
  e = problem_error("  columns:\n    t: {column: time_ms, scale: -1}\n");
  CHECK(has(e, "identify.columns.t.scale"));
  e = problem_error("  columns:\n    theta_m: pos\n    theta_l: pos\n");
  CHECK(has(e, "already mapped"));
  e = problem_error("  sensors: load_only\n");
  CHECK(has(e, "identify.sensors"));
  CHECK(has(e, "load_only"));

  // A mapped column the CSV lacks: the file, the CSV name and the mapping's key.
  const IdentifyProblem pb = problem_with(
      "  columns:\n    t: {column: time_ms, unit: ms}\n    tau: iq_A\n    theta_m: position\n"
      "    theta_l: load_deg\n");
  e = log_error(kExport, pb.columns);
  CHECK(has(e, "x.csv"));
  CHECK(has(e, "'position'"));
  CHECK(has(e, "identify.columns.theta_m.column"));
}

TEST_CASE("log columns: time going back is named in the export's own column", "[log]") {
  const IdentifyProblem pb = problem_with(
      "  columns:\n    t: {column: time_ms, unit: ms}\n    tau: iq_A\n"
      "    theta_m: pos\n    theta_l: load_deg\n");
  const std::string csv = "time_ms,iq_A,pos,load_deg\n0,1,0,0\n2,1,0,0\n1,2,0,0\n";
  const std::string e = log_error(csv, pb.columns);
  CHECK(has(e, "x.csv:4"));
  CHECK(has(e, "row 3"));
  CHECK(has(e, "'time_ms'"));
  CHECK(has(e, "strictly increasing"));
}

TEST_CASE("log columns: motor-only logs need no load encoder", "[log]") {
  const std::string csv = "t,tau,theta_m\n0,1,0\n0.001,2,0.001\n0.002,1,0.002\n";
  CHECK(has(log_error(csv, {}), "missing required column 'theta_l'"));
  const IdentifyProblem pb = problem_with("  sensors: motor_only\n");
  REQUIRE(pb.columns.motor_only);
  const SensorLog log = parse_log(csv, "x.csv", 2, {}, pb.columns);
  CHECK(log.theta_l.empty());
  CHECK(log.theta_m[2] == 0.002);
  CHECK(has(problem_error("  sensors: motor_only\n  columns: {theta_l: x}\n"), "motor_only"));
}

TEST_CASE("sampling: median interval, jitter and gaps of irregular timestamps", "[log]") {
  // 1 ms steps with ±2 % jitter alternating, one dropped sample (2 ms) and one 5 ms gap.
  std::vector<double> t{0.0};
  for (int k = 1; k <= 201; ++k) {
    double dt = 1e-3 * (k % 2 ? 0.98 : 1.02);
    if (k == 50) dt = 2e-3;
    if (k == 120) dt = 5e-3;
    t.push_back(t.back() + dt);
  }
  const SamplingStats s = sampling_stats(t);
  CHECK(s.samples == 202);
  CHECK(s.median_dt == Approx(0.98e-3));  // 101 of 0.98, 98 of 1.02 and the two gaps
  CHECK(s.max_dt == Approx(5e-3));
  REQUIRE(s.gaps == 2);
  CHECK(s.gap_list[0].row == 50);
  CHECK(s.gap_list[0].dt == Approx(2e-3));
  CHECK(s.gap_list[1].row == 120);
  CHECK(s.gap_time == Approx(7e-3));
  // RMS of (dt − 0.98)/0.98: 101 zeros, 98 of 0.04/0.98 (the gaps excluded).
  CHECK(s.jitter_percent == Approx(100.0 * (0.04 / 0.98) * std::sqrt(98.0 / 199.0)).epsilon(1e-6));
  CHECK_FALSE(s.regular());
  std::vector<double> u;
  for (int k = 0; k < 100; ++k) u.push_back(1e-3 * k);
  CHECK(sampling_stats(u).regular());
}
