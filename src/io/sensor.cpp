#include "io/sensor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "model/errors.hpp"

namespace gts {

namespace {
constexpr double kTwoPi = 6.28318530717958647692;

std::string num(double v) { return format_shortest(v); }
}  // namespace

double GaussianSource::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // u1 in (0, 1], u2 in [0, 1): 53-bit uniforms.
  const double u1 = (double(rng_() >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = double(rng_() >> 11) * 0x1.0p-53;
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(kTwoPi * u2);
  has_spare_ = true;
  return r * std::cos(kTwoPi * u2);
}

double quantize_angle(double theta, long counts) {
  if (counts <= 0) return theta;
  const double q = kTwoPi / double(counts);
  return q * std::nearbyint(theta / q);
}

void check_sensor_grid(const SensorOptions& s, double output_dt, const std::string& where) {
  if (s.rate * output_dt > 1.0 + 1e-9)
    throw InputError(where + ": sensor.rate = " + num(s.rate) +
                     " Hz is faster than the trajectory grid simulation.output_dt = " +
                     num(output_dt) + " s (need rate <= 1/output_dt)");
}

SensorLog sample_sensor(const Trajectory& tr, const SensorOptions& s, const PlantParams& plant) {
  SensorLog log;
  log.source = "sensor model";
  const size_t n = tr.t.size();
  if (n == 0) return log;
  const double t0 = tr.t.front(), t_end = tr.t.back();
  const double period = 1.0 / s.rate;
  const long n_samples = long(std::floor((t_end - t0) * s.rate + 1e-9)) + 1;
  GaussianSource g(s.seed);
  // Grid offsets u ∈ [0, q) of the two encoders: reading = q·round((θ + n + u)/q) − u. From
  // their own generator, so the noise draws stay those of encoder_phase: zero.
  double u_m = 0.0, u_l = 0.0;
  if (s.random_encoder_phase) {
    std::mt19937_64 r(s.seed ^ 0x9e3779b97f4a7c15ULL);
    if (s.counts_motor > 0) u_m = double(r() >> 11) * 0x1.0p-53 * kTwoPi / double(s.counts_motor);
    if (s.counts_load > 0) u_l = double(r() >> 11) * 0x1.0p-53 * kTwoPi / double(s.counts_load);
  }
  size_t i = 0;  // tr.t[i] ≤ t_k < tr.t[i+1]
  for (long k = 0; k < n_samples; ++k) {
    const double tk = t0 + double(k) * period;
    while (i + 1 < n && tr.t[i + 1] <= tk) ++i;
    // Grid tolerance: a sample within 1e-9 of a grid spacing is that grid point.
    double w = 0.0;
    size_t j = i;
    if (i + 1 < n) {
      const double h = tr.t[i + 1] - tr.t[i];
      if (std::abs(tr.t[i + 1] - tk) <= 1e-9 * h) {
        j = i + 1;
      } else if (std::abs(tk - tr.t[i]) > 1e-9 * h) {
        w = (tk - tr.t[i]) / h;
      }
    }
    auto at = [&](auto get) {
      const double a = get(j);
      return w == 0.0 ? a : a + w * (get(i + 1) - a);
    };
    const double theta_m = at([&](size_t m) { return tr.x[m][2]; });
    // The load encoder reads θ_l + δ (plant.delta; issue 16).
    const double theta_l = at([&](size_t m) { return tr.x[m][0]; }) + plant.delta;
    const double omega_m = at([&](size_t m) { return tr.x[m][3]; });
    const double omega_l = at([&](size_t m) { return tr.x[m][1]; });
    // The torque column is the drive's u = (τ − tau_bias)/K_t (plant.K_t, plant.tau_bias).
    const double tau = (at([&](size_t m) { return tr.tau[m]; }) - plant.tau_bias) / plant.K_t;
    const double n_tm = g.next(), n_tl = g.next(), n_wm = g.next(), n_wl = g.next();
    const double n_ta = g.next(), n_tr = g.next();
    log.t.push_back(tk);
    log.theta_m.push_back(quantize_angle(theta_m + s.noise_theta_m * n_tm + u_m, s.counts_motor) -
                          u_m);
    log.theta_l.push_back(quantize_angle(theta_l + s.noise_theta_l * n_tl + u_l, s.counts_load) -
                          u_l);
    log.omega_m.push_back(omega_m + s.noise_omega_m * n_wm);
    log.omega_l.push_back(omega_l + s.noise_omega_l * n_wl);
    log.tau.push_back(tau * (1.0 + s.noise_tau_relative * n_tr) + s.noise_tau * n_ta);
  }
  return log;
}

std::vector<std::string> sensor_log_metadata(const ProblemFile& pf) {
  std::vector<std::string> md;
  md.push_back("gts sensor log (gts simulate --log); SI units (units line above the header)");
  md.push_back("problem = " + pf.name);
  md.push_back("source = " + pf.source);
  for (int i = 0; i < kNumAllPlantParams; ++i)
    if (plant_param_listed(pf.sim.plant, i))
      md.push_back("plant." + plant_param_names()[i] + " = " + num(plant_param(pf.sim.plant, i)));
  if (pf.sim.law_plant)
    for (int i = 0; i < kNumAllPlantParams; ++i)
      if (plant_param_listed(*pf.sim.law_plant, i))
        md.push_back("law_plant." + plant_param_names()[i] + " = " +
                     num(plant_param(*pf.sim.law_plant, i)));
  md.push_back(std::string("plant_model.deadzone = ") +
               (pf.sim.plant_model.kind == DeadzoneKind::smooth ? "smooth" : "hard"));
  if (pf.sim.plant_model.kind == DeadzoneKind::smooth)
    md.push_back("plant_model.rho = " + num(pf.sim.plant_model.rho));
  md.push_back(std::string("controller.type = ") + to_string(pf.sim.controller.type));
  md.push_back(std::string("reference.type = ") + to_string(pf.sim.reference.type));
  const SensorOptions& s = pf.sensor;
  md.push_back("sensor.rate = " + num(s.rate));
  md.push_back("sensor.counts_motor = " + std::to_string(s.counts_motor));
  md.push_back("sensor.counts_load = " + std::to_string(s.counts_load));
  md.push_back("sensor.noise_theta_m = " + num(s.noise_theta_m));
  md.push_back("sensor.noise_theta_l = " + num(s.noise_theta_l));
  md.push_back("sensor.noise_omega_m = " + num(s.noise_omega_m));
  md.push_back("sensor.noise_omega_l = " + num(s.noise_omega_l));
  md.push_back("sensor.noise_tau = " + num(s.noise_tau));
  md.push_back("sensor.noise_tau_relative = " + num(s.noise_tau_relative));
  if (s.random_encoder_phase) md.push_back("sensor.encoder_phase = random");
  md.push_back("sensor.seed = " + std::to_string(s.seed));
  return md;
}

void write_sensor_log(const std::string& path, const SensorLog& log,
                      const std::vector<std::string>& metadata) {
  auto col = [](const char* name, const std::vector<double>& v) {
    return CsvColumn(name, log_column_unit(name), v);
  };
  write_csv(path,
            {col("t", log.t), col("tau", log.tau), col("theta_m", log.theta_m),
             col("theta_l", log.theta_l), col("omega_m", log.omega_m), col("omega_l", log.omega_l)},
            metadata);
}

}  // namespace gts
