#pragma once
// Logs as experiments for `gts identify`: the CSV reader's SensorLog (io/csv.hpp) converted
// to identify's ExperimentLog and checked (identify/experiment.hpp: validate_log). Header
// only, so the io library does not depend on the identify library.
#include <string>

#include "identify/experiment.hpp"
#include "io/csv.hpp"
#include "model/errors.hpp"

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
// with_speeds (identify.use_speeds: true): both omega_m and omega_l are required, a log
// without either → InputError naming the file and the column (the speeds were asked for;
// silently fitting the encoders only would hide it).
inline ExperimentLog read_experiment_log(const std::string& path, bool with_speeds) {
  const SensorLog s = read_log(path, 1);
  if (with_speeds)
    for (const char* c : {"omega_m", "omega_l"})
      if (std::string(c) == "omega_m" ? !s.has_omega_m() : !s.has_omega_l())
        throw InputError(path + ": no column '" + c +
                         "' but identify.use_speeds is true (log the speeds omega_m, omega_l, or "
                         "set use_speeds: false to fit the encoders only)");
  ExperimentLog e = experiment_from_sensor_log(s, with_speeds);
  validate_log(e);
  return e;
}

}  // namespace gts
