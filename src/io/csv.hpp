#pragma once
// CSV files of numbers: the writer (header row, %.17g, optional '#' comment lines) and a
// strict reader (columns found by name; every error names file, row, line and column).
//
// Reader rules: '#' lines are comments (anywhere); blank lines are skipped; the first
// other line is the header of column names; every data row has as many cells as the
// header; every cell of a column that is read must be a finite number.
//
// Logs (DESIGN.md): columns t, tau, theta_m, theta_l required, omega_m, omega_l optional,
// SI units, t strictly increasing. Comment lines of the form "# key = value" are metadata.
#include <string>
#include <utility>
#include <vector>

namespace gts {

// Shortest text that reads back to exactly `v` (std::to_chars), e.g. 0.1 → "0.1".
std::string format_shortest(double v);

// ---- writing ----------------------------------------------------------------------------
struct CsvColumn {
  std::string name;
  std::vector<double> values;
};

// CSV text: each comment as "# line", then the header, then rows formatted %.17g.
// All columns must have the same length (checked: throws std::invalid_argument).
std::string csv_text(const std::vector<CsvColumn>& columns,
                     const std::vector<std::string>& comments = {});
// csv_text written atomically to `path` (io/files.hpp).
void write_csv(const std::string& path, const std::vector<CsvColumn>& columns,
               const std::vector<std::string>& comments = {});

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
  std::vector<std::string> header;           // all column names, in file order
  std::vector<std::string> names;            // the columns read, in file order
  std::vector<std::vector<double>> columns;  // columns[j][i]: column names[j], data row i
  std::vector<long> lines;                   // file line (1-based) of each data row
  std::vector<std::string> comments;         // '#' lines, '#' and surrounding blanks removed

  size_t rows() const { return lines.size(); }
  bool has(const std::string& name) const;
  // The column `name`; throws InputError naming the file when it was not read.
  const std::vector<double>& column(const std::string& name) const;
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
  std::vector<double> theta_l;  // load angle                  [rad]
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

// Throws InputError naming file, line, row and column of a value beyond `limits`.
SensorLog parse_log(const std::string& text, const std::string& source, size_t min_rows = 2,
                    const LogPlausibility& limits = {});
SensorLog read_log(const std::string& path, size_t min_rows = 2);

}  // namespace gts
