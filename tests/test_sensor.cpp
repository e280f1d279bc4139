// Sensor model of `gts simulate --log`: quantisation step, noise statistics, sampling,
// reproducibility, and the log file round trip.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>

#include "io/csv.hpp"
#include "io/problem.hpp"
#include "io/sensor.hpp"
#include "model/errors.hpp"

using namespace gts;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A synthetic trajectory on a grid of spacing dt: θ_l, θ_m sweep many encoder counts.
Trajectory synthetic(size_t n, double dt, bool constant = false) {
  Trajectory tr;
  for (size_t i = 0; i < n; ++i) {
    const double t = double(i) * dt;
    LoopState<double> x;
    if (constant) {
      x << 2.0, 0.5, 10.0, 1.0, 0.0, 0.0;
    } else {
      x << 2.0 + 0.37 * t, 0.37, 10.0 + 3.1 * std::sin(t), 3.1 * std::cos(t), 0.0, 0.0;
    }
    tr.t.push_back(t);
    tr.ref.push_back(2.0);
    tr.tau.push_back(constant ? 2.0 : std::cos(3.0 * t));
    tr.x.push_back(x);
  }
  return tr;
}

struct Moments {
  double mean = 0, sd = 0, kurtosis = 0;
};
Moments moments(const std::vector<double>& v, const std::vector<double>& truth_or_empty,
                double truth) {
  Moments m;
  const double n = double(v.size());
  auto e = [&](size_t i) { return v[i] - (truth_or_empty.empty() ? truth : truth_or_empty[i]); };
  for (size_t i = 0; i < v.size(); ++i) m.mean += e(i);
  m.mean /= n;
  double m2 = 0, m4 = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const double d = e(i) - m.mean;
    m2 += d * d;
    m4 += d * d * d * d;
  }
  m2 /= n;
  m4 /= n;
  m.sd = std::sqrt(m2);
  m.kurtosis = m4 / (m2 * m2);
  return m;
}

}  // namespace

TEST_CASE("encoder quantisation: step 2π/counts, error at most π/counts", "[io]") {
  const Trajectory tr = synthetic(20001, 1e-3);
  SensorOptions s;
  s.rate = 1000;
  s.counts_motor = 4096;
  s.counts_load = 1000;
  const SensorLog log = sample_sensor(tr, s);
  REQUIRE(log.size() == tr.t.size());
  const double qm = 2 * kPi / 4096, ql = 2 * kPi / 1000;
  double err_m = 0, err_l = 0, off_grid = 0;
  for (size_t i = 0; i < log.size(); ++i) {
    err_m = std::max(err_m, std::abs(log.theta_m[i] - tr.x[i][2]));
    err_l = std::max(err_l, std::abs(log.theta_l[i] - tr.x[i][0]));
    off_grid = std::max(off_grid, std::abs(log.theta_m[i] / qm - std::round(log.theta_m[i] / qm)));
    off_grid = std::max(off_grid, std::abs(log.theta_l[i] / ql - std::round(log.theta_l[i] / ql)));
    // Unquantised channels are exact with zero noise.
    CHECK(log.omega_m[i] == tr.x[i][3]);
    CHECK(log.tau[i] == tr.tau[i]);
  }
  CHECK(err_m <= kPi / 4096 * (1 + 1e-9));
  CHECK(err_l <= kPi / 1000 * (1 + 1e-9));
  CHECK(err_m > 0.95 * kPi / 4096);  // the sweep crosses many cells: the bound is attained
  CHECK(err_l > 0.95 * kPi / 1000);
  CHECK(off_grid < 1e-6);  // every logged angle is a whole number of counts
  CHECK(quantize_angle(1.234, 0) == 1.234);
}

TEST_CASE("encoder_phase random: a shifted grid, the same bound, other errors per seed", "[io]") {
  const Trajectory tr = synthetic(20001, 1e-3);
  SensorOptions s;
  s.counts_motor = 4096;
  s.counts_load = 1000;
  s.random_encoder_phase = true;
  const double qm = 2 * kPi / 4096;
  const SensorLog a = sample_sensor(tr, s);
  s.seed = 2;
  const SensorLog b = sample_sensor(tr, s);
  // The offset u of seed 1: every reading + u is a whole number of counts, the same u for all.
  const double u = qm * std::ceil(a.theta_m[0] / qm) - a.theta_m[0];
  double err = 0, off_grid = 0, differ = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    err = std::max(err, std::abs(a.theta_m[i] - tr.x[i][2]));
    const double c = (a.theta_m[i] + u) / qm;
    off_grid = std::max(off_grid, std::abs(c - std::round(c)));
    differ += a.theta_m[i] != b.theta_m[i];
  }
  CHECK(err <= kPi / 4096 * (1 + 1e-9));  // still within half a count of the truth
  CHECK(off_grid < 1e-6);
  CHECK(u > 1e-6 * qm);                    // the grid is not the one through 0 …
  CHECK(differ > 0.3 * double(a.size()));  // … and another seed shifts it elsewhere
  // The noise draws are those of encoder_phase: zero (the torque channel is unchanged).
  s.seed = 1;
  s.random_encoder_phase = false;
  s.noise_tau = 0.1;
  const SensorLog z = sample_sensor(tr, s);
  s.random_encoder_phase = true;
  const SensorLog r = sample_sensor(tr, s);
  CHECK(z.tau == r.tau);
}

TEST_CASE("sensor noise has the requested standard deviations", "[io]") {
  const size_t n = 200001;
  const Trajectory tr = synthetic(n, 1e-3, true);
  SensorOptions s;
  s.rate = 1000;
  s.noise_theta_m = 1e-5;
  s.noise_theta_l = 3e-4;
  s.noise_omega_m = 0.02;
  s.noise_omega_l = 0.005;
  s.noise_tau_relative = 0.01;  // τ = 2: std 0.02
  s.seed = 12345;
  const SensorLog log = sample_sensor(tr, s);
  REQUIRE(log.size() == n);
  // Sample std of N normal draws has standard error σ/sqrt(2N); allow 5 of those.
  const double tol = 5.0 / std::sqrt(2.0 * double(n));
  struct Ch {
    const char* name;
    const std::vector<double>& v;
    double truth, sd;
  };
  const Ch chans[] = {{"theta_m", log.theta_m, 10.0, 1e-5},
                      {"theta_l", log.theta_l, 2.0, 3e-4},
                      {"omega_m", log.omega_m, 1.0, 0.02},
                      {"omega_l", log.omega_l, 0.5, 0.005},
                      {"tau", log.tau, 2.0, 0.02}};
  for (const auto& c : chans) {
    INFO(c.name);
    const Moments m = moments(c.v, {}, c.truth);
    CHECK(std::abs(m.sd / c.sd - 1.0) < tol);
    CHECK(std::abs(m.mean) < 5.0 * c.sd / std::sqrt(double(n)));
    CHECK(std::abs(m.kurtosis - 3.0) < 5.0 * std::sqrt(24.0 / double(n)));  // Gaussian
  }
  // Additive torque noise on top: variances add.
  s.noise_tau = 0.015;
  const SensorLog both = sample_sensor(tr, s);
  const Moments mt = moments(both.tau, {}, 2.0);
  CHECK(std::abs(mt.sd / std::hypot(0.02, 0.015) - 1.0) < tol);
  // Channels are independent: correlation of θ_m and θ_l noise ~ N(0, 1/N).
  double c = 0;
  for (size_t i = 0; i < n; ++i)
    c += (log.theta_m[i] - 10.0) / 1e-5 * (log.theta_l[i] - 2.0) / 3e-4;
  CHECK(std::abs(c / double(n)) < 5.0 / std::sqrt(double(n)));
  // Changing one channel's std leaves another channel's realisation unchanged.
  CHECK(both.theta_l == log.theta_l);
}

TEST_CASE("same seed gives the same log, another seed another", "[io]") {
  const Trajectory tr = synthetic(5001, 1e-3);
  SensorOptions s;
  s.noise_theta_m = 1e-4;
  s.noise_tau = 1e-3;
  s.counts_load = 1 << 18;
  s.seed = 42;
  const SensorLog a = sample_sensor(tr, s), b = sample_sensor(tr, s);
  CHECK(a.theta_m == b.theta_m);
  CHECK(a.tau == b.tau);
  CHECK(a.theta_l == b.theta_l);
  s.seed = 43;
  const SensorLog c = sample_sensor(tr, s);
  CHECK(a.theta_m != c.theta_m);
  // The documented generator, recomputed here: Box–Muller on the first two 53-bit
  // uniforms of std::mt19937_64(42) (a sequence the C++ standard fixes).
  std::mt19937_64 rng(42);
  const double u1 = (double(rng() >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = double(rng() >> 11) * 0x1.0p-53;
  const double z0 = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  CHECK(a.theta_m[0] == Approx(10.0 + 1e-4 * z0).epsilon(1e-15));
}

TEST_CASE("sampling at a lower rate picks grid points; off-grid samples interpolate", "[io]") {
  const Trajectory tr = synthetic(10001, 1e-3);
  SensorOptions s;
  s.rate = 250;  // every 4th grid point
  const SensorLog a = sample_sensor(tr, s);
  REQUIRE(a.size() == 2501);
  for (size_t k = 0; k < a.size(); ++k) {
    CHECK(a.t[k] == Approx(tr.t[4 * k]).margin(1e-12));
    CHECK(a.theta_m[k] == tr.x[4 * k][2]);
    CHECK(a.tau[k] == tr.tau[4 * k]);
  }
  s.rate = 300;  // period 3.33 ms: between grid points; θ_l and ω_l are linear in t here
  const SensorLog b = sample_sensor(tr, s);
  REQUIRE(b.size() == 3001);
  for (size_t k = 0; k < b.size(); ++k)
    CHECK(b.theta_l[k] == Approx(2.0 + 0.37 * b.t[k]).epsilon(1e-13));
  CHECK_THROWS_AS(check_sensor_grid(s, 1e-2, "p.yaml"), InputError);  // 300 Hz > 1/10 ms
  CHECK_NOTHROW(check_sensor_grid(s, 1e-3, "p.yaml"));
}

TEST_CASE("a written sensor log reads back with its metadata", "[io]") {
  const ProblemFile pf =
      load_problem("embedded:paper_pd_step", {"sensor.seed=7", "sensor.counts_motor=65536"});
  CHECK(pf.has_sensor);
  const Trajectory tr = synthetic(2001, 1e-3);
  const SensorLog log = sample_sensor(tr, pf.sensor);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("gts_log_" + std::to_string(::getpid()) + ".csv"))
          .string();
  write_sensor_log(path, log, sensor_log_metadata(pf));
  const SensorLog back = read_log(path);
  std::remove(path.c_str());
  CHECK(back.t == log.t);
  CHECK(back.theta_m == log.theta_m);
  CHECK(back.tau == log.tau);
  CHECK(back.omega_l == log.omega_l);
  std::map<std::string, std::string> md(back.metadata.begin(), back.metadata.end());
  CHECK(md["problem"] == "paper_pd_step");
  CHECK(md["sensor.seed"] == "7");
  CHECK(md["sensor.counts_motor"] == "65536");
  for (int i = 0; i < kNumPlantParams; ++i)
    CHECK(std::stod(md["plant." + plant_param_names()[i]]) == plant_param(pf.sim.plant, i));
}
