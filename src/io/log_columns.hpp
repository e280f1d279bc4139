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
//           tau      N*m (N·m, Nm), mN*m (mNm), A (a current: scale is the torque
//                    constant K_t in N·m/A, a number, or the name K_t)
// `scale` is a fixed number, or for tau the name `K_t`: the column is read as it is and the
// model's torque is plant.K_t · u + plant.tau_bias (model/plant_params.hpp), with K_t given in
// the plant block or free in the fit (the problem parser refuses it otherwise).
#include <map>
#include <string>

namespace gts {

struct LogColumnSpec {
  std::string column;         // CSV header name
  std::string unit;           // as given ("" = the column's SI unit)
  double scale = 1.0;         // fixed factor after the unit's
  double counts_per_rev = 0;  // unit counts, counts/s
  bool scale_is_K_t = false;  // tau: `scale: K_t`, the plant parameter (scale stays 1 here)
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
