// Sensor logs (io/csv.hpp): the columns, their SI units and the plausibility checks.
#include <algorithm>
#include <cmath>

#include "io/csv.hpp"
#include "io/files.hpp"
#include "model/errors.hpp"

namespace gts {

const std::vector<std::string>& log_required_columns() {
  static const std::vector<std::string> v{"t", "tau", "theta_m", "theta_l"};
  return v;
}
const std::vector<std::string>& log_optional_columns() {
  static const std::vector<std::string> v{"omega_m", "omega_l"};
  return v;
}

std::string log_column_unit(const std::string& name) {
  if (name == "t") return "s";
  if (name == "tau") return "N*m";
  if (name == "omega_m" || name == "omega_l") return "rad/s";
  return "rad";  // theta_m, theta_l
}

namespace {

// The units line, when there is one, must give a log column its SI unit (torque also as N·m,
// Nm or N m): the fit reads every number as SI.
void check_units(const CsvTable& tab, const std::vector<std::string>& columns) {
  if (tab.units.empty()) return;
  for (const auto& col : columns) {
    const size_t p = tab.position(col);
    if (p == 0) continue;
    const std::string& u = tab.units[p - size_t(tab.first_column)];
    const std::string want = log_column_unit(col);
    const bool ok = u == want || (want == "N*m" && (u == "N·m" || u == "Nm" || u == "N m"));
    if (!ok)
      throw InputError(tab.source + ": units line: column '" + col + "' (" + std::to_string(p) +
                       ") is in '" + u + "', but logs are SI: " + want);
  }
}

// Every value of `tab` within `lim`, and every angle step within max_speed · Δt.
void check_plausible(const CsvTable& tab, const LogPlausibility& lim) {
  auto fail = [&](size_t i, const std::string& col, const std::string& why) {
    throw InputError(tab.source + ":" + std::to_string(tab.lines[i]) + ": row " +
                     std::to_string(i + 1) + ", column '" + col + "' (" +
                     std::to_string(tab.position(col)) + "): " + why +
                     " (not physically plausible; a corrupt cell?)");
  };
  auto bound = [&](const std::string& col, double max, const char* unit) {
    if (!tab.has(col)) return;
    const auto& v = tab.column(col);
    for (size_t i = 0; i < v.size(); ++i)
      if (!(std::abs(v[i]) <= max))
        fail(i, col,
             format_shortest(v[i]) + " " + unit + " exceeds |" + col +
                 "| <= " + format_shortest(max) + " " + unit);
  };
  bound("t", lim.max_abs_time, "s");
  bound("tau", lim.max_abs_torque, "N·m");
  bound("theta_m", lim.max_abs_angle, "rad");
  bound("theta_l", lim.max_abs_angle, "rad");
  bound("omega_m", lim.max_speed, "rad/s");
  bound("omega_l", lim.max_speed, "rad/s");
  const auto& t = tab.column("t");
  for (const char* col : {"theta_m", "theta_l"}) {
    const auto& th = tab.column(col);
    for (size_t i = 1; i < th.size(); ++i) {
      const double speed = std::abs(th[i] - th[i - 1]) / (t[i] - t[i - 1]);
      if (!(speed <= lim.max_speed))
        fail(i, col,
             format_shortest(th[i]) + " rad after " + format_shortest(th[i - 1]) + " rad in " +
                 format_shortest(t[i] - t[i - 1]) + " s is a speed of " + format_shortest(speed) +
                 " rad/s, beyond " + format_shortest(lim.max_speed) + " rad/s");
    }
  }
}

}  // namespace

SensorLog parse_log(const std::string& text, const std::string& source, size_t min_rows,
                    const LogPlausibility& limits) {
  CsvReadOptions opt;
  opt.required = log_required_columns();
  opt.optional = log_optional_columns();
  opt.min_rows = std::max<size_t>(min_rows, 1);
  opt.increasing = "t";
  const CsvTable tab = parse_csv(text, source, opt);
  check_units(tab, opt.required);
  check_units(tab, opt.optional);
  check_plausible(tab, limits);
  SensorLog log;
  log.source = source;
  log.t = tab.column("t");
  log.tau = tab.column("tau");
  log.theta_m = tab.column("theta_m");
  log.theta_l = tab.column("theta_l");
  if (tab.has("omega_m")) log.omega_m = tab.column("omega_m");
  if (tab.has("omega_l")) log.omega_l = tab.column("omega_l");
  log.lines = tab.lines;
  log.metadata = tab.metadata();
  return log;
}

SensorLog read_log(const std::string& path, size_t min_rows) {
  return parse_log(read_text_file(path, "log"), path, min_rows);
}

}  // namespace gts
