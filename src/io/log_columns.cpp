// Units and names of mapped log columns (io/log_columns.hpp).
#include "io/log_columns.hpp"

#include <cmath>
#include <vector>

#include "io/number_format.hpp"
#include "model/errors.hpp"

namespace gts {

std::string LogReadOptions::csv_name(const std::string& model) const {
  const auto it = columns.find(model);
  return it == columns.end() ? model : it->second.column;
}

double LogReadOptions::factor(const std::string& model) const {
  const auto it = columns.find(model);
  return it == columns.end() ? 1.0 : it->second.factor;
}

namespace {

struct UnitFactor {
  const char* unit;
  double factor;  // 0: per counts_per_rev
};

const std::vector<UnitFactor>& units_of(const std::string& model) {
  static const std::vector<UnitFactor> time{{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}, {"ns", 1e-9}};
  static const std::vector<UnitFactor> angle{
      {"rad", 1.0}, {"deg", M_PI / 180.0}, {"rev", 2.0 * M_PI}, {"counts", 0.0}};
  static const std::vector<UnitFactor> speed{{"rad/s", 1.0},
                                             {"deg/s", M_PI / 180.0},
                                             {"rpm", 2.0 * M_PI / 60.0},
                                             {"rev/s", 2.0 * M_PI},
                                             {"counts/s", 0.0}};
  static const std::vector<UnitFactor> torque{{"N*m", 1.0},   {"N·m", 1.0},  {"Nm", 1.0},
                                              {"mN*m", 1e-3}, {"mNm", 1e-3}, {"A", 1.0}};
  if (model == "t") return time;
  if (model == "tau") return torque;
  if (model == "omega_m" || model == "omega_l") return speed;
  return angle;
}

}  // namespace

double log_unit_factor(const std::string& model, const std::string& unit, double counts_per_rev,
                       const std::string& where) {
  const auto& list = units_of(model);
  if (unit.empty()) return 1.0;
  std::string allowed;
  for (const auto& u : list) {
    allowed += (allowed.empty() ? "" : ", ") + std::string(u.unit);
    if (unit != u.unit) continue;
    if (u.factor != 0.0) return u.factor;
    if (!(counts_per_rev > 0))
      throw InputError(where + ": unit '" + unit +
                       "' needs counts_per_rev (> 0) in the same entry");
    return 2.0 * M_PI / counts_per_rev;
  }
  throw InputError(where + ": got '" + unit + "': not a unit of column " + model + " (one of " +
                   allowed + ")");
}

}  // namespace gts
