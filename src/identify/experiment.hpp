#pragma once
// One experiment for identification: a log of the drive (DESIGN.md "Logs"): time t, the
// torque command tau driving the plant (14), the motor and load encoders theta_m, theta_l,
// optionally the speeds omega_m, omega_l. Several logs are several experiments sharing the
// nine plant parameters (each with its own initial state).
#include <string>
#include <vector>

namespace gts {

struct ExperimentLog {
  std::string name;                      // file (or label) for messages and reports
  std::vector<double> t;                 // [s], strictly increasing
  std::vector<double> tau;               // [N·m], torque applied to the motor
  std::vector<double> theta_m;           // [rad], motor encoder
  std::vector<double> theta_l;           // [rad], load encoder; empty: motor encoder only
  std::vector<double> omega_m, omega_l;  // [rad/s], optional: empty when not logged
  std::vector<long> line;                // source line of each sample (messages); may be empty

  size_t size() const { return t.size(); }
  bool has_omega_m() const { return !omega_m.empty(); }
  bool has_omega_l() const { return !omega_l.empty(); }
  // No load encoder (identify.sensors: motor_only): only the motor side is measured.
  bool motor_only() const { return theta_l.empty(); }
  // "a.csv:18: row 17" (or "a.csv: row 17" when no line numbers are known).
  std::string where(size_t i) const;
};

// Minimum number of samples of a usable log.
constexpr size_t kMinLogSamples = 20;

// Throws gts::InputError naming the log, the row (line) and the column when the log cannot
// be used: columns of different lengths, a non-finite value, time not strictly increasing,
// fewer than kMinLogSamples samples, or a constant torque (the plant is not excited).
// An empty theta_l is the motor-only mode (allowed).
void validate_log(const ExperimentLog& log);

}  // namespace gts
