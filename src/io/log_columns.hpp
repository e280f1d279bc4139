#pragma once
// How a drive's export maps onto the log columns of DESIGN.md (t, tau, theta_m, theta_l,
// omega_m, omega_l): per model column the CSV column's name, its unit and a fixed scale,
// and the motor-encoder-only mode (no theta_l). The problem file's identify.columns and
// identify.sensors (io/identify_problem.hpp) and gts identify's --column / --motor-only fill
// it; the log reader (io/csv.hpp: parse_log) applies it.
//
//   SI value = raw value · unit factor · scale
//   units:  t        s, ms, us, ns
//           theta_*  rad, deg, rev, counts (2π/counts_per_rev)
//           omega_*  rad/s, deg/s, rpm, rev/s, counts/s (2π/counts_per_rev)
//           tau      N*m (N·m, Nm), mN*m (mNm), A (a current: scale must be the torque
//                    constant K_t in N·m/A, a number)
// `scale` is a fixed number. (K_t as a free parameter of the fit is not supported by the
// reader: give its value; a name there is an InputError saying so.)
#include <map>
#include <string>

namespace gts {

struct LogColumnSpec {
  std::string column;         // CSV header name
  std::string unit;           // as given ("" = the column's SI unit)
  double scale = 1.0;         // fixed factor after the unit's
  double counts_per_rev = 0;  // unit counts, counts/s
  double factor = 1.0;        // unit factor · scale: raw → SI
};

struct LogReadOptions {
  std::map<std::string, LogColumnSpec> columns;  // model column → spec (absent: by name, SI)
  bool motor_only = false;                       // no load encoder: theta_l is not read
  std::string where;  // the mapping's origin for messages ("p.yaml: identify.columns")

  bool mapped(const std::string& model) const { return columns.count(model) > 0; }
  // The CSV column read for model column `model` (its own name when not mapped).
  std::string csv_name(const std::string& model) const;
  double factor(const std::string& model) const;
};

// The raw → SI factor of `unit` for model column `model`; throws InputError naming `where`
// (e.g. "p.yaml:7: identify.columns.theta_m.unit"), the unit and the allowed ones.
double log_unit_factor(const std::string& model, const std::string& unit, double counts_per_rev,
                       const std::string& where);

}  // namespace gts
