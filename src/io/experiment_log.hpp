#pragma once
// Logs as experiments for `gts identify`: the CSV reader's SensorLog (io/csv.hpp) converted
// to identify's ExperimentLog and checked (identify/experiment.hpp: validate_log). Header
// only, so the io library does not depend on the identify library.
#include <string>

#include "identify/experiment.hpp"
#include "io/csv.hpp"

namespace gts {

inline ExperimentLog experiment_from_sensor_log(const SensorLog& s, bool with_speeds) {
  ExperimentLog e;
  e.name = s.source;
  e.t = s.t;
  e.tau = s.tau;
  e.theta_m = s.theta_m;
  e.theta_l = s.theta_l;
  if (with_speeds) {
    e.omega_m = s.omega_m;
    e.omega_l = s.omega_l;
  }
  e.line = s.lines;
  return e;
}

// Reads and checks a log: missing column or non-numeric cell (read_log), NaN, time not
// increasing, too short, constant torque (validate_log) → InputError naming row and column.
inline ExperimentLog read_experiment_log(const std::string& path, bool with_speeds) {
  ExperimentLog e = experiment_from_sensor_log(read_log(path, 1), with_speeds);
  validate_log(e);
  return e;
}

}  // namespace gts
