#pragma once
// Logs as experiments for `gts identify`: the CSV reader's SensorLog (io/csv.hpp) converted
// to identify's ExperimentLog and checked (identify/experiment.hpp: validate_log). Header
// only, so the io library does not depend on the identify library.
#include <string>

#include "identify/experiment.hpp"
#include "io/csv.hpp"
#include "model/errors.hpp"

namespace gts {

// The speed columns are copied when asked for (and present).
inline ExperimentLog experiment_from_sensor_log(const SensorLog& s, bool with_omega_m,
                                                bool with_omega_l) {
  ExperimentLog e;
  e.name = s.source;
  e.t = s.t;
  e.tau = s.tau;
  e.theta_m = s.theta_m;
  e.theta_l = s.theta_l;
  if (with_omega_m) e.omega_m = s.omega_m;
  if (with_omega_l) e.omega_l = s.omega_l;
  e.line = s.lines;
  return e;
}
inline ExperimentLog experiment_from_sensor_log(const SensorLog& s, bool with_speeds) {
  return experiment_from_sensor_log(s, with_speeds, with_speeds);
}

// Reads and checks a log: missing column or non-numeric cell (read_log), NaN, time not
// increasing, too short, constant torque (validate_log) → InputError naming row and column.
// A requested speed column (identify.use_speeds) that the log lacks → InputError naming
// the file and the column (silently fitting the encoders only would hide it).
// `columns`: the column mapping and the motor-only mode (io/log_columns.hpp).
inline ExperimentLog read_experiment_log(const std::string& path, bool with_omega_m,
                                         bool with_omega_l, const LogReadOptions& columns = {}) {
  const SensorLog s = read_log(path, 1, columns);
  auto require = [&](bool wanted, bool present, const char* c) {
    if (wanted && !present)
      throw InputError(path + ": no column '" + c +
                       "' but identify.use_speeds asks for it (log the speed, or set use_speeds "
                       "to the columns the log has, or to false to fit the encoders only)");
  };
  require(with_omega_m, s.has_omega_m(), "omega_m");
  require(with_omega_l, s.has_omega_l(), "omega_l");
  ExperimentLog e = experiment_from_sensor_log(s, with_omega_m, with_omega_l);
  validate_log(e);
  return e;
}
inline ExperimentLog read_experiment_log(const std::string& path, bool with_speeds) {
  return read_experiment_log(path, with_speeds, with_speeds);
}

}  // namespace gts
