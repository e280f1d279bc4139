// The drive-style sensor options of issue 16 item 5 (io/sensor.hpp): jittered timestamps and
// the drive export (ms, A, integer counts, rpm) with the identify.columns mapping that reads it
// back.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/experiment_log.hpp"
#include "io/identify_problem.hpp"
#include "io/sensor.hpp"
#include "io/yaml_util.hpp"
#include "model/errors.hpp"

using namespace gts;

namespace {

constexpr double kPi = 3.14159265358979323846;

// θ_l linear, θ_m a sine, τ a cosine on a 0.1 ms grid (constant: every channel constant).
Trajectory fine_trajectory(double t_end, bool constant = false) {
  Trajectory tr;
  const size_t n = size_t(std::lround(t_end / 1e-4)) + 1;
  for (size_t i = 0; i < n; ++i) {
    const double t = double(i) * 1e-4;
    LoopState<double> x;
    if (constant)
      x << 2.0, 0.5, 10.0, 1.0, 0.0, 0.0;
    else
      x << 2.0 + 0.37 * t, 0.37, 10.0 + 3.1 * std::sin(t), 3.1 * std::cos(t), 0.0, 0.0;
    tr.t.push_back(t);
    tr.ref.push_back(0.0);
    tr.tau.push_back(constant ? 2.0 : std::cos(3.0 * t));
    tr.x.push_back(x);
  }
  return tr;
}

std::string temp_path(const std::string& tag) {
  return (std::filesystem::temp_directory_path() /
          ("gts_export_" + tag + "_" + std::to_string(::getpid()) + ".csv"))
      .string();
}

}  // namespace

TEST_CASE("sensor jitter: the intervals' std is the option, values at the jittered times",
          "[sensor][jitter]") {
  const Trajectory tr = fine_trajectory(10.0);
  SensorOptions s;
  s.rate = 1000;
  s.jitter = 0.01;
  s.seed = 3;
  const SensorLog log = sample_sensor(tr, s);
  REQUIRE(log.size() > 9900);
  double m = 0, m2 = 0;
  const size_t n = log.size() - 1;
  for (size_t k = 0; k < n; ++k) {
    const double d = (log.t[k + 1] - log.t[k]) * s.rate - 1.0;  // (dt − T)/T
    m += d, m2 += d * d;
  }
  m /= double(n);
  const double sd = std::sqrt(m2 / double(n) - m * m);
  // n ≈ 1e4 intervals: the sample std is known to 1/√(2n) ≈ 0.7 % relative, the mean to
  // 0.01/√n = 1e-4; bounds at about 5 standard errors.
  CHECK(sd == Approx(0.01).epsilon(0.035));
  CHECK(std::abs(m) < 5e-4);
  // Not the regular grid, and the values the trajectory's at those times (θ_l linear in t:
  // interpolation exact; θ_m = 10 + 3.1 sin t within the linear interpolation's h²/8·3.1).
  CHECK(std::abs(log.t[5000] - 5.0) > 1e-5);
  for (size_t k = 0; k < log.size(); k += 97) {
    CHECK(log.theta_l[k] == Approx(2.0 + 0.37 * log.t[k]).epsilon(1e-13));
    CHECK(std::abs(log.theta_m[k] - (10.0 + 3.1 * std::sin(log.t[k]))) < 1e-8 * 3.1 / 8 + 1e-13);
  }
  // The jitter has its own generator: on a constant trajectory the noise draws of a channel
  // are those of the regular log, sample by sample.
  const Trajectory c = fine_trajectory(2.0, true);
  SensorOptions sn = s;
  sn.noise_theta_m = 1e-3;
  sn.jitter = 0.0;
  const SensorLog regular = sample_sensor(c, sn);
  sn.jitter = 0.01;
  const SensorLog jittered = sample_sensor(c, sn);
  const size_t both = std::min(regular.size(), jittered.size());
  REQUIRE(both > 1900);
  for (size_t k = 0; k < both; ++k) CHECK(jittered.theta_m[k] == regular.theta_m[k]);
  // Jitter 0: exactly the grid k/rate.
  for (size_t k = 0; k < regular.size(); k += 111) CHECK(regular.t[k] == double(k) / 1000.0);
}

TEST_CASE("sensor jitter and export: problem keys, grid rule, defaults", "[sensor][jitter]") {
  // Without simulation.output_dt: the grid divides the period, ten points per period with
  // jitter (else the default 1 ms).
  const std::string path = temp_path("problem");
  std::ofstream(path) << "plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, "
                         "k_r: 0.3, alpha_l: 0.002, alpha_r: 0.001}\nsensor: {rate: 1000}\n";
  const ProblemFile a = load_problem(path, {"sensor.jitter=0.01"});
  const ProblemFile b = load_problem(path, {});
  std::remove(path.c_str());
  CHECK(a.sensor.jitter == 0.01);
  CHECK(a.sim.integrator.output_dt == Approx(1e-4).epsilon(1e-12));
  CHECK(b.sensor.jitter == 0.0);
  CHECK(b.sensor.log_export == LogExport::si);
  CHECK(b.sim.integrator.output_dt == Approx(1e-3).epsilon(1e-12));
  CHECK_THROWS_WITH(
      load_problem("embedded:paper_pd_step", {"sensor.jitter=0.01", "simulation.output_dt=0.001"}),
      Catch::Contains("sensor.jitter") && Catch::Contains("0.1/sensor.rate"));
  CHECK_THROWS_WITH(load_problem("embedded:paper_pd_step", {"sensor.jitter=0.7"}),
                    Catch::Contains("sensor.jitter"));
  CHECK_THROWS_WITH(load_problem("embedded:paper_pd_step", {"sensor.export=drive"}),
                    Catch::Contains("counts_motor"));
  CHECK_THROWS_AS(load_problem("embedded:paper_pd_step", {"sensor.export=xml"}), InputError);
}

TEST_CASE("drive export read back through its identify.columns equals the SI log",
          "[sensor][export][log]") {
  const Trajectory tr = fine_trajectory(3.0);
  SensorOptions s;
  s.rate = 1000;
  s.jitter = 0.01;
  s.counts_motor = 65536;
  s.counts_load = 262144;
  s.noise_theta_m = s.noise_theta_l = 1e-5;
  s.noise_omega_m = 1e-3;
  s.noise_tau_relative = 0.01;
  s.log_export = LogExport::drive;
  PlantParams plant;
  plant.K_t = 0.98;
  plant.delta = 0.05;
  const SensorLog log = sample_sensor(tr, s, plant);
  const std::string path = temp_path("drive");
  write_sensor_log(path, log, {"test"}, s, plant);
  const std::string text = [&] {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }();
  CHECK(text.find("\ntime_ms,iq_A,motor_counts,load_counts,motor_rpm,load_rpm\n") !=
        std::string::npos);
  CHECK(text.find("# units: ms,A,counts,counts,rpm,rpm\n") != std::string::npos);
  // The mapping from the log's own metadata lines ("# identify.columns.X = {...}"), as a
  // problem's identify.columns.
  std::ostringstream yaml;
  yaml << "plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, "
          "alpha_l: 0.002, alpha_r: 0.001, K_t: 1.0}\nidentify:\n  logs: [x.csv]\n  free: "
          "{k_l: {initial: 0.3}}\n  columns:\n";
  int mapped = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const std::string key = "# identify.columns.";
    if (line.rfind(key, 0) != 0) continue;
    const auto eq = line.find(" = ");
    yaml << "    " << line.substr(key.size(), eq - key.size()) << ": " << line.substr(eq + 3)
         << "\n";
    ++mapped;
  }
  CHECK(mapped == 6);
  const IdentifyProblem pb = parse_identify_problem(load_yaml_text(yaml.str(), "p.yaml"), "p", ".");
  CHECK(pb.columns.columns.at("tau").scale_is_K_t);  // K_t ≠ 1: the current, scale K_t
  const SensorLog back = read_log(path, 1, pb.columns);
  std::remove(path.c_str());
  REQUIRE(back.size() == log.size());
  const double q_m = 2 * kPi / 65536, q_l = 2 * kPi / 262144;
  for (size_t k = 0; k < log.size(); ++k) {
    CHECK(back.t[k] == Approx(log.t[k]).epsilon(1e-14));              // ms → s
    CHECK(back.tau[k] == log.tau[k]);                                 // the current as written
    CHECK(std::abs(back.theta_m[k] - log.theta_m[k]) <= 1e-9 * q_m);  // counts · q
    CHECK(std::abs(back.theta_l[k] - log.theta_l[k]) <= 1e-9 * q_l);
    CHECK(back.omega_m[k] == Approx(log.omega_m[k]).epsilon(1e-14).margin(1e-15));  // rpm
  }
  // Integer counts in the file: the third cell of the first data row.
  const auto row = text.find('\n', text.find("\ntime_ms,") + 1) + 1;
  const std::string first = text.substr(row, text.find('\n', row) - row);
  std::vector<std::string> cells;
  std::istringstream cs(first);
  for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
  REQUIRE(cells.size() == 6);
  CHECK(cells[2].find_first_not_of("-0123456789") == std::string::npos);
  CHECK(cells[3].find_first_not_of("-0123456789") == std::string::npos);
  // The SI export of a plant with K_t ≠ 1 says the torque column is a current (unit A): read
  // as SI it is refused, with tau mapped to {column: tau, unit: A, scale: K_t} it reads.
  s.log_export = LogExport::si;
  write_sensor_log(path, log, {"test"}, s, plant);
  CHECK_THROWS_WITH(read_log(path), Catch::Contains("'A'"));
  LogReadOptions ro;
  ro.columns["tau"] = pb.columns.columns.at("tau");
  ro.columns["tau"].column = "tau";
  const SensorLog si = read_log(path, 1, ro);
  std::remove(path.c_str());
  CHECK(si.tau == log.tau);
  CHECK(si.theta_m == log.theta_m);
  CHECK(si.t == log.t);
}
