#pragma once
// Sensor model of `gts simulate --log`: what a drive's data logger would record.
//
//  - samples at t_k = k / rate, k = 0, 1, ... while t_k ≤ t_end (jitter > 0: t_k = t_{k−1} +
//    (1 + jitter·n_k)/rate, n_k ~ N(0, 1) from a generator of its own, each interval floored at
//    0.1/rate; the grid is then ≤ 0.1/rate and the linear interpolation's error is at most
//    h²/8·max|θ̈|, 3e-8 rad for the paper's plant at 1 kHz); a sample that falls on
//    the trajectory grid (the usual case: the parser makes output_dt divide 1/rate) is
//    taken exactly, otherwise states and τ are interpolated linearly between grid points;
//  - angles: θ + n, n ~ N(0, noise_theta²), then encoder quantisation to the nearest
//    multiple of q = 2π / counts (counts = 0: no quantisation), so |θ_log − θ| ≤ q/2 when
//    the noise is zero; with encoder_phase: random the grid is shifted by u ~ U[0, q) per
//    encoder (drawn from the seed): θ_log = q·round((θ + n + u)/q) − u;
//  - speeds: ω + n (not quantised: a speed estimate), n ~ N(0, noise_omega²);
//  - torque: u·(1 + n_rel) + n_abs, n_rel ~ N(0, noise_tau_relative²), n_abs ~ N(0, noise_tau²),
//    where u = (τ − tau_bias)/K_t is the drive's logged quantity (a current when K_t is a
//    torque constant; u = τ at the defaults K_t = 1, tau_bias = 0 of the plant);
//  - load angle: the encoder reads θ_l + δ, δ = plant.delta (default 0), before noise and
//    quantisation (issue 16: the offset of the load encoder's zero);
//  - noise from std::mt19937_64(seed) through Box–Muller written here (std::normal_
//    distribution is implementation-defined), six draws per sample in a fixed order
//    (θ_m, θ_l, ω_m, ω_l, τ_abs, τ_rel) whatever the stds: same seed → same log on any
//    platform, and changing one channel's std leaves the other channels' noise unchanged.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "io/csv.hpp"
#include "io/problem.hpp"

namespace gts {

// Gaussian N(0, 1) samples from std::mt19937_64 (Box–Muller on 53-bit uniforms).
class GaussianSource {
 public:
  explicit GaussianSource(std::uint64_t seed) : rng_(seed) {}
  double next();

 private:
  std::mt19937_64 rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// Encoder quantisation to the nearest multiple of 2π/counts (counts = 0: θ unchanged).
double quantize_angle(double theta, long counts);

// Throws InputError (naming sensor.rate and simulation.output_dt) when the sensor samples
// faster than the trajectory grid.
void check_sensor_grid(const SensorOptions& s, double output_dt, const std::string& where);

// The sampled, quantised, noisy log of a trajectory of `plant` (its delta, K_t, tau_bias).
SensorLog sample_sensor(const Trajectory& tr, const SensorOptions& s,
                        const PlantParams& plant = PlantParams{});

// "# key = value" metadata lines: problem, plant parameters, plant model, controller,
// sensor settings and seed.
std::vector<std::string> sensor_log_metadata(const ProblemFile& pf);

// The sample times of a trajectory on [t0, t_end] (regular, or jittered: see above).
std::vector<double> sensor_sample_times(double t0, double t_end, const SensorOptions& s);

// The logged torque is the drive's u = (τ − tau_bias)/K_t rather than τ (K_t ≠ 1 or
// tau_bias ≠ 0): its unit is then A, read back with identify.columns.tau.scale: K_t.
bool torque_is_drive_quantity(const PlantParams& plant);

// The identify.columns mapping of export: drive, as "identify.columns.X = {...}" lines (tau's
// scale: K_t when torque_is_drive_quantity(plant), else 1).
std::vector<std::string> drive_export_mapping(const SensorOptions& s, const PlantParams& plant);

// Writes the log CSV with the metadata header. export si: t,tau,theta_m,theta_l,omega_m,
// omega_l, SI (tau in A when torque_is_drive_quantity(plant), with the mapping line);
// export drive: time_ms [ms], iq_A [A] (= u), motor_counts, load_counts (integer counts of
// counts_motor / counts_load per rev: round((θ_log + u_phase)/q), so that counts·q is the
// SI log's angle up to the phase of encoder_phase: random), motor_rpm, load_rpm [rpm], and
// the identify.columns lines that read it back (drive_export_mapping).
void write_sensor_log(const std::string& path, const SensorLog& log,
                      std::vector<std::string> metadata, const SensorOptions& s = SensorOptions{},
                      const PlantParams& plant = PlantParams{});

}  // namespace gts
