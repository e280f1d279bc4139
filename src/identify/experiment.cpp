#include "identify/experiment.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "model/errors.hpp"

namespace gts {

std::string ExperimentLog::where(size_t i) const {
  std::ostringstream os;
  // The CSV reader's style (io/csv.hpp): "file:line: row r" (data rows counted from 1).
  os << (name.empty() ? "log" : name);
  if (i < line.size()) os << ":" << line[i];
  os << ": row " << i + 1;
  return os.str();
}

namespace {
void check_column(const ExperimentLog& log, const std::vector<double>& c, const char* col,
                  bool optional) {
  if (optional && c.empty()) return;
  if (c.size() != log.t.size()) {
    std::ostringstream os;
    os << (log.name.empty() ? "log" : log.name) << ": column '" << col << "' has " << c.size()
       << " values but column 't' has " << log.t.size();
    throw InputError(os.str());
  }
  for (size_t i = 0; i < c.size(); ++i) {
    if (!std::isfinite(c[i])) {
      std::ostringstream os;
      os << log.where(i) << ", column '" << col << "': value " << c[i] << " is not finite";
      throw InputError(os.str());
    }
  }
}
}  // namespace

void validate_log(const ExperimentLog& log) {
  const std::string name = log.name.empty() ? "log" : log.name;
  if (log.t.size() < kMinLogSamples) {
    std::ostringstream os;
    os << name << ": too short: " << log.t.size() << " samples, at least " << kMinLogSamples
       << " are needed";
    throw InputError(os.str());
  }
  check_column(log, log.t, "t", false);
  check_column(log, log.tau, "tau", false);
  check_column(log, log.theta_m, "theta_m", false);
  check_column(log, log.theta_l, "theta_l", true);  // empty: motor only
  check_column(log, log.omega_m, "omega_m", true);
  check_column(log, log.omega_l, "omega_l", true);
  for (size_t i = 1; i < log.t.size(); ++i) {
    if (!(log.t[i] > log.t[i - 1])) {
      std::ostringstream os;
      os.precision(17);
      os << log.where(i) << ", column 't': time " << log.t[i]
         << " s is not greater than the previous " << log.t[i - 1] << " s";
      throw InputError(os.str());
    }
  }
  const auto [lo, hi] = std::minmax_element(log.tau.begin(), log.tau.end());
  if (*hi - *lo <= 1e-12 * std::max(1.0, std::abs(*hi))) {
    std::ostringstream os;
    os << name << ", column 'tau': torque is constant (" << *lo
       << " N·m on every row): the log does not excite the plant";
    throw InputError(os.str());
  }
}

}  // namespace gts
