#pragma once
// CSV files of numbers: the writer (optional '#' comment lines, a "# units:" line, the header
// row, shortest round-trip numbers) and a strict reader (columns found by name; every error
// names file, row, line and column).
//
// Units line (every CSV gts writes): "# units: s,rad,rad/s,N*m,1" right above the header,
// one unit per column in header order; ASCII ("N*m", "rad/s^2"), "1" for dimensionless. A
// '#' comment, so gnuplot, numpy (comments='#') and pandas (comment='#') skip it.
//
// Reader rules: '#' lines are comments (anywhere); blank lines are skipped; the first
// other line is the header of column names; every data row has as many cells as the
// header; every cell of a column that is read must be a finite number. Cells may be quoted
// ("t","tau": "" is a quote inside one); a header whose first cell is empty is pandas'
// DataFrame.to_csv index column, which is ignored. A "# units:" comment is optional; when
// present it must have one unit per column (CsvTable::units).
//
// Logs (DESIGN.md): columns t, tau, theta_m, theta_l required, omega_m, omega_l optional,
// SI units (a units line, if any, must say so), t strictly increasing. Comment lines of the
// form "# key = value" are metadata.
#include <string>
#include <utility>
#include <vector>

#include "io/log_columns.hpp"
#include "io/number_format.hpp"

namespace gts {

// ---- writing ----------------------------------------------------------------------------
// A column's unit: "s", "rad", "rad/s", "N*m", "1" when dimensionless. No default
// constructor, so `{"t", {}}` does not compile: every writer names the unit of its column.
struct CsvUnit {
  CsvUnit(const char* u) : text(u) {}             // NOLINT: implicit, {"t", "s", ...}
  CsvUnit(std::string u) : text(std::move(u)) {}  // NOLINT
  std::string text;
};

struct CsvColumn {
  CsvColumn(std::string name_, CsvUnit unit_, std::vector<double> values_ = {})
      : name(std::move(name_)), unit(std::move(unit_.text)), values(std::move(values_)) {}
  std::string name;
  std::string unit;  // never empty, no ',' (checked by csv_text)
  std::vector<double> values;
};

// The "# units:" line's text for `columns` ("units: s,rad"); throws std::invalid_argument
// naming the column when a unit is empty or holds a ',' or a line break.
std::string csv_units_comment(const std::vector<CsvColumn>& columns);

// CSV text: each comment as "# line", then "# units: ...", then the header, then the rows:
// shortest round-trip numbers (format_shortest), or `digits` significant digits when > 0.
// All columns must have the same length and a unit (checked: throws std::invalid_argument).
std::string csv_text(const std::vector<CsvColumn>& columns,
                     const std::vector<std::string>& comments = {}, int digits = 0);
// csv_text written atomically to `path` (io/files.hpp).
void write_csv(const std::string& path, const std::vector<CsvColumn>& columns,
               const std::vector<std::string>& comments = {}, int digits = 0);

// ---- reading ----------------------------------------------------------------------------
struct CsvReadOptions {
  std::vector<std::string> required;  // must be present (missing → error listing the header)
  std::vector<std::string> optional;  // read when present
  bool read_all = false;              // also read every other column (all must be numeric)
  size_t min_rows = 1;                // fewer data rows → error
  std::string increasing;             // column that must be strictly increasing ("" = none)
};

struct CsvTable {
  std::string source;                        // file name (for messages)
  std::vector<std::string> header;           // all column names, in file order (no index)
  std::vector<std::string> units;            // the "# units:" line per header column, or empty
  std::vector<std::string> names;            // the columns read, in file order
  std::vector<std::vector<double>> columns;  // columns[j][i]: column names[j], data row i
  std::vector<long> lines;                   // file line (1-based) of each data row
  std::vector<std::string> comments;         // '#' lines, '#' and surrounding blanks removed
  int first_column = 1;                      // file column of header[0] (2 after an index)

  size_t rows() const { return lines.size(); }
  bool has(const std::string& name) const;
  // The column `name`; throws InputError naming the file when it was not read.
  const std::vector<double>& column(const std::string& name) const;
  // File column (1-based) of header column `name`; 0 when absent.
  size_t position(const std::string& name) const;
  // "# key = value" comment lines as (key, value) pairs, in file order.
  std::vector<std::pair<std::string, std::string>> metadata() const;
};

CsvTable parse_csv(const std::string& text, const std::string& source, const CsvReadOptions& opt);
CsvTable read_csv(const std::string& path, const CsvReadOptions& opt);

// A sensor log (input of `gts identify`, output of `gts simulate --log`).
struct SensorLog {
  std::string source;
  std::vector<double> t;        // [s], strictly increasing
  std::vector<double> tau;      // motor torque command        [N·m]
  std::vector<double> theta_m;  // motor angle                 [rad]
  std::vector<double> theta_l;  // load angle [rad]; empty in the motor-only mode
  std::vector<double> omega_m;  // motor speed [rad/s]; empty when the log has no column
  std::vector<double> omega_l;  // load speed  [rad/s]; empty when the log has no column
  std::vector<long> lines;      // file line of each row (for messages)
  std::vector<std::pair<std::string, std::string>> metadata;  // "# key = value" lines

  size_t size() const { return t.size(); }
  bool has_omega_m() const { return !omega_m.empty(); }
  bool has_omega_l() const { return !omega_l.empty(); }
};

// Physical plausibility of a log (checked by parse_log, every value and every step between
// rows): bounds no real geared axis reaches, so that one corrupt cell (1e308, 1e20) is named
// as bad input instead of driving a fit into overflow or into hours of RK4 sub-steps.
struct LogPlausibility {
  double max_abs_time = 1e9;    // |t| [s] (31 years)
  double max_abs_torque = 1e7;  // |tau| [N·m] (ten times the largest industrial gearboxes)
  double max_abs_angle = 1e9;   // |theta_m|, |theta_l| [rad] (1.6e8 revolutions)
  double max_speed = 1e5;       // |omega|, and |Δθ/Δt| between rows [rad/s] (≈ 10^6 rpm)
};

// Column names of logs (DESIGN.md).
const std::vector<std::string>& log_required_columns();  // t, tau, theta_m, theta_l
const std::vector<std::string>& log_optional_columns();  // omega_m, omega_l
// The SI unit of a log column as the units line writes it: s, N*m, rad, rad/s.
std::string log_column_unit(const std::string& name);

// Throws InputError naming file, line, row and column of a value beyond `limits`. `columns`
// (io/log_columns.hpp) maps the model columns onto the CSV's names and units; a mapped column
// the CSV lacks → InputError naming the mapping's key; its units-line entry is not checked
// (the mapping gives the unit). motor_only: theta_l is neither required nor read.
SensorLog parse_log(const std::string& text, const std::string& source, size_t min_rows = 2,
                    const LogPlausibility& limits = {}, const LogReadOptions& columns = {});
SensorLog read_log(const std::string& path, size_t min_rows = 2,
                   const LogReadOptions& columns = {});

}  // namespace gts
