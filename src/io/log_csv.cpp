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
// Nm or N m): the fit reads every number as SI. A mapped column's unit is the mapping's.
void check_units(const CsvTable& tab, const std::vector<std::string>& columns,
                 const LogReadOptions& ro) {
  if (tab.units.empty()) return;
  for (const auto& col : columns) {
    if (ro.mapped(col)) continue;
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

// Every (SI) value of `log` within `lim`, and every angle step within max_speed · Δt; the
// messages name the CSV column (and the model column it maps to).
void check_plausible(const CsvTable& tab, const SensorLog& log, const LogPlausibility& lim,
                     const LogReadOptions& ro) {
  auto fail = [&](size_t i, const std::string& col, const std::string& why) {
    const std::string csv = ro.csv_name(col);
    throw InputError(tab.source + ":" + std::to_string(tab.lines[i]) + ": row " +
                     std::to_string(i + 1) + ", column '" + csv + "' (" +
                     std::to_string(tab.position(csv)) + (ro.mapped(col) ? ", " + col : "") +
                     "): " + why + " (not physically plausible; a corrupt cell?)");
  };
  auto bound = [&](const std::string& col, const std::vector<double>& v, double max,
                   const char* unit) {
    for (size_t i = 0; i < v.size(); ++i)
      if (!(std::abs(v[i]) <= max))
        fail(i, col,
             format_shortest(v[i]) + " " + unit + " exceeds |" + col +
                 "| <= " + format_shortest(max) + " " + unit);
  };
  bound("t", log.t, lim.max_abs_time, "s");
  bound("tau", log.tau, lim.max_abs_torque, "N·m");
  bound("theta_m", log.theta_m, lim.max_abs_angle, "rad");
  bound("theta_l", log.theta_l, lim.max_abs_angle, "rad");
  bound("omega_m", log.omega_m, lim.max_speed, "rad/s");
  bound("omega_l", log.omega_l, lim.max_speed, "rad/s");
  const auto& t = log.t;
  for (const char* col : {"theta_m", "theta_l"}) {
    const auto& th = std::string(col) == "theta_m" ? log.theta_m : log.theta_l;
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

std::string join_names(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

SensorLog parse_log(const std::string& text, const std::string& source, size_t min_rows,
                    const LogPlausibility& limits, const LogReadOptions& ro) {
  std::vector<std::string> required;
  for (const auto& c : log_required_columns())
    if (!(ro.motor_only && c == "theta_l")) required.push_back(c);
  const std::vector<std::string>& optional = log_optional_columns();
  CsvReadOptions opt;
  // Unmapped columns by their own name (the reader's message lists the header); mapped ones
  // are checked below, naming the mapping's key.
  for (const auto& c : required)
    (ro.mapped(c) ? opt.optional : opt.required).push_back(ro.csv_name(c));
  for (const auto& c : optional) opt.optional.push_back(ro.csv_name(c));
  opt.min_rows = std::max<size_t>(min_rows, 1);
  opt.increasing = ro.csv_name("t");
  const CsvTable tab = parse_csv(text, source, opt);
  for (const auto& [model, spec] : ro.columns) {
    if (ro.motor_only && model == "theta_l") continue;
    if (!tab.has(spec.column))
      throw InputError(source + ": no column '" + spec.column + "' (" + ro.where + "." + model +
                       ".column; the header has: " + join_names(tab.header) + ")");
  }
  check_units(tab, required, ro);
  check_units(tab, optional, ro);
  auto column = [&](const std::string& model) {
    std::vector<double> v = tab.column(ro.csv_name(model));
    const double f = ro.factor(model);
    if (f != 1.0)
      for (double& x : v) x *= f;
    return v;
  };
  SensorLog log;
  log.source = source;
  log.t = column("t");
  log.tau = column("tau");
  log.theta_m = column("theta_m");
  if (!ro.motor_only) log.theta_l = column("theta_l");
  if (tab.has(ro.csv_name("omega_m"))) log.omega_m = column("omega_m");
  if (tab.has(ro.csv_name("omega_l"))) log.omega_l = column("omega_l");
  log.lines = tab.lines;
  log.metadata = tab.metadata();
  check_plausible(tab, log, limits, ro);
  return log;
}

SensorLog read_log(const std::string& path, size_t min_rows, const LogReadOptions& ro) {
  return parse_log(read_text_file(path, "log"), path, min_rows, {}, ro);
}

}  // namespace gts
