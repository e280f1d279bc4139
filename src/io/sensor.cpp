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

namespace {

// Grid offsets u ∈ [0, q) of the two encoders (encoder_phase: random), from their own
// generator so that the noise draws stay those of encoder_phase: zero.
std::pair<double, double> encoder_phases(const SensorOptions& s) {
  double u_m = 0.0, u_l = 0.0;
  if (s.random_encoder_phase) {
    std::mt19937_64 r(s.seed ^ 0x9e3779b97f4a7c15ULL);
    if (s.counts_motor > 0) u_m = double(r() >> 11) * 0x1.0p-53 * kTwoPi / double(s.counts_motor);
    if (s.counts_load > 0) u_l = double(r() >> 11) * 0x1.0p-53 * kTwoPi / double(s.counts_load);
  }
  return {u_m, u_l};
}

}  // namespace

std::vector<double> sensor_sample_times(double t0, double t_end, const SensorOptions& s) {
  std::vector<double> t;
  const double period = 1.0 / s.rate;
  if (s.jitter <= 0.0) {
    const long n_samples = long(std::floor((t_end - t0) * s.rate + 1e-9)) + 1;
    t.reserve(size_t(n_samples));
    for (long k = 0; k < n_samples; ++k) t.push_back(t0 + double(k) * period);
    return t;
  }
  // dt_k = period·(1 + jitter·n_k), floored at 0.1·period; its own generator.
  GaussianSource g(s.seed ^ 0x6a09e667f3bcc909ULL);
  const double end = t_end + 1e-9 * period;
  for (double tk = t0; tk <= end; tk += period * std::max(0.1, 1.0 + s.jitter * g.next()))
    t.push_back(tk);
  return t;
}

SensorLog sample_sensor(const Trajectory& tr, const SensorOptions& s, const PlantParams& plant) {
  SensorLog log;
  log.source = "sensor model";
  const size_t n = tr.t.size();
  if (n == 0) return log;
  const std::vector<double> times = sensor_sample_times(tr.t.front(), tr.t.back(), s);
  GaussianSource g(s.seed);
  const auto [u_m, u_l] = encoder_phases(s);
  size_t i = 0;  // tr.t[i] ≤ t_k < tr.t[i+1]
  for (const double tk : times) {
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
  md.push_back(pf.sensor.log_export == LogExport::drive
                   ? "gts sensor log (gts simulate --log), drive export: units line above the "
                     "header, identify.columns mapping below"
                   : "gts sensor log (gts simulate --log); SI units (units line above the header)");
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
  if (s.jitter > 0) md.push_back("sensor.jitter = " + num(s.jitter));
  if (s.log_export == LogExport::drive) md.push_back("sensor.export = drive");
  md.push_back("sensor.seed = " + std::to_string(s.seed));
  return md;
}

bool torque_is_drive_quantity(const PlantParams& plant) {
  return plant.K_t != 1.0 || plant.tau_bias != 0.0;
}

std::vector<std::string> drive_export_mapping(const SensorOptions& s, const PlantParams& plant) {
  const std::string cm = std::to_string(s.counts_motor), cl = std::to_string(s.counts_load);
  return {
      "identify.columns.t = {column: time_ms, unit: ms}",
      std::string("identify.columns.tau = {column: iq_A, unit: A, scale: ") +
          (torque_is_drive_quantity(plant) ? "K_t}" : "1}"),
      "identify.columns.theta_m = {column: motor_counts, unit: counts, counts_per_rev: " + cm + "}",
      "identify.columns.theta_l = {column: load_counts, unit: counts, counts_per_rev: " + cl + "}",
      "identify.columns.omega_m = {column: motor_rpm, unit: rpm}",
      "identify.columns.omega_l = {column: load_rpm, unit: rpm}"};
}

void write_sensor_log(const std::string& path, const SensorLog& log,
                      std::vector<std::string> metadata, const SensorOptions& s,
                      const PlantParams& plant) {
  if (s.log_export == LogExport::drive) {
    // Integer counts: the encoder's reading before the phase u is subtracted (io/sensor.hpp).
    const auto [u_m, u_l] = encoder_phases(s);
    auto counts = [](const std::vector<double>& th, double u, long c) {
      std::vector<double> v(th.size());
      const double q = kTwoPi / double(c);
      for (size_t k = 0; k < th.size(); ++k) v[k] = std::nearbyint((th[k] + u) / q);
      return v;
    };
    auto scaled = [](const std::vector<double>& x, double f) {
      std::vector<double> v(x.size());
      for (size_t k = 0; k < x.size(); ++k) v[k] = x[k] * f;
      return v;
    };
    for (const auto& m : drive_export_mapping(s, plant)) metadata.push_back(m);
    const double rpm = 60.0 / kTwoPi;
    write_csv(path,
              {CsvColumn("time_ms", "ms", scaled(log.t, 1e3)), CsvColumn("iq_A", "A", log.tau),
               CsvColumn("motor_counts", "counts", counts(log.theta_m, u_m, s.counts_motor)),
               CsvColumn("load_counts", "counts", counts(log.theta_l, u_l, s.counts_load)),
               CsvColumn("motor_rpm", "rpm", scaled(log.omega_m, rpm)),
               CsvColumn("load_rpm", "rpm", scaled(log.omega_l, rpm))},
              metadata);
    return;
  }
  // SI; the torque column of a plant with K_t ≠ 1 or tau_bias ≠ 0 is the drive's u, in A.
  const bool u = torque_is_drive_quantity(plant);
  if (u) metadata.push_back("identify.columns.tau = {column: tau, unit: A, scale: K_t}");
  auto col = [](const char* name, const std::vector<double>& v) {
    return CsvColumn(name, log_column_unit(name), v);
  };
  write_csv(path,
            {col("t", log.t), u ? CsvColumn("tau", "A", log.tau) : col("tau", log.tau),
             col("theta_m", log.theta_m), col("theta_l", log.theta_l), col("omega_m", log.omega_m),
             col("omega_l", log.omega_l)},
            metadata);
}

}  // namespace gts
