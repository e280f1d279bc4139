#include "io/csv.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "io/files.hpp"
#include "model/errors.hpp"

namespace gts {

namespace {

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  const size_t a = s.find_first_not_of(ws);
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(ws);
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      cells.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  cells.push_back(trim(cur));
  return cells;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

// ---- writing ----------------------------------------------------------------------------

std::string format_shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string csv_text(const std::vector<CsvColumn>& columns,
                     const std::vector<std::string>& comments) {
  const size_t n = columns.empty() ? 0 : columns.front().values.size();
  for (const auto& c : columns)
    if (c.values.size() != n)
      throw std::invalid_argument("csv_text: column '" + c.name + "' has " +
                                  std::to_string(c.values.size()) + " values, expected " +
                                  std::to_string(n));
  std::string out;
  out.reserve((n + 1) * columns.size() * 24);
  for (const auto& c : comments) out += "# " + c + "\n";
  for (size_t j = 0; j < columns.size(); ++j) out += (j ? "," : "") + columns[j].name;
  out += "\n";
  char buf[40];
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < columns.size(); ++j) {
      if (j) out += ',';
      const int len = std::snprintf(buf, sizeof buf, "%.17g", columns[j].values[i]);
      out.append(buf, size_t(len));
    }
    out += '\n';
  }
  return out;
}

void write_csv(const std::string& path, const std::vector<CsvColumn>& columns,
               const std::vector<std::string>& comments) {
  write_file_atomic(path, csv_text(columns, comments));
}

// ---- reading ----------------------------------------------------------------------------

bool CsvTable::has(const std::string& name) const {
  return std::find(names.begin(), names.end(), name) != names.end();
}

const std::vector<double>& CsvTable::column(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw InputError(source + ": no column '" + name + "' (columns: " + join(header) + ")");
  return columns[size_t(it - names.begin())];
}

std::vector<std::pair<std::string, std::string>> CsvTable::metadata() const {
  std::vector<std::pair<std::string, std::string>> md;
  for (const auto& c : comments) {
    const size_t eq = c.find('=');
    if (eq == std::string::npos) continue;
    const std::string k = trim(c.substr(0, eq));
    if (k.empty() || k.find(' ') != std::string::npos) continue;
    md.emplace_back(k, trim(c.substr(eq + 1)));
  }
  return md;
}

CsvTable parse_csv(const std::string& text, const std::string& source, const CsvReadOptions& opt) {
  CsvTable tab;
  tab.source = source;
  std::istringstream in(text);
  std::string line;
  long line_no = 0;
  bool have_header = false;
  std::vector<int> read_index;  // header index of each column read
  auto where = [&](long ln) { return source + ":" + std::to_string(ln) + ": "; };

  while (std::getline(in, line)) {
    ++line_no;
    if (line_no == 1 && line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0)
      line.erase(0, 3);  // UTF-8 byte-order mark
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      tab.comments.push_back(trim(t.substr(1)));
      continue;
    }
    const std::vector<std::string> cells = split_cells(t);
    if (!have_header) {
      have_header = true;
      tab.header = cells;
      for (size_t j = 0; j < cells.size(); ++j) {
        if (cells[j].empty())
          throw InputError(where(line_no) + "header: column " + std::to_string(j + 1) +
                           " has no name");
        for (size_t i = 0; i < j; ++i)
          if (cells[i] == cells[j])
            throw InputError(where(line_no) + "header: column '" + cells[j] +
                             "' appears twice (columns " + std::to_string(i + 1) + " and " +
                             std::to_string(j + 1) + ")");
      }
      for (const auto& r : opt.required)
        if (std::find(cells.begin(), cells.end(), r) == cells.end())
          throw InputError(where(line_no) + "missing required column '" + r + "' (header has: " +
                           join(cells) + "; required: " + join(opt.required) + ")");
      for (size_t j = 0; j < cells.size(); ++j) {
        const bool wanted =
            opt.read_all ||
            std::find(opt.required.begin(), opt.required.end(), cells[j]) != opt.required.end() ||
            std::find(opt.optional.begin(), opt.optional.end(), cells[j]) != opt.optional.end();
        if (wanted) {
          read_index.push_back(int(j));
          tab.names.push_back(cells[j]);
        }
      }
      tab.columns.assign(tab.names.size(), {});
      continue;
    }
    const long row = long(tab.lines.size()) + 1;
    auto at = [&](size_t j) {
      return where(line_no) + "row " + std::to_string(row) + ", column '" + tab.header[j] + "' (" +
             std::to_string(j + 1) + "): ";
    };
    if (cells.size() != tab.header.size())
      throw InputError(where(line_no) + "row " + std::to_string(row) + ": " +
                       std::to_string(cells.size()) + " cells, but the header has " +
                       std::to_string(tab.header.size()) + " columns");
    for (size_t c = 0; c < read_index.size(); ++c) {
      const size_t j = size_t(read_index[c]);
      const std::string& s = cells[j];
      if (s.empty()) throw InputError(at(j) + "empty cell");
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (end == s.c_str() || *end != '\0') throw InputError(at(j) + "not a number: '" + s + "'");
      if (!std::isfinite(v))
        throw InputError(at(j) + "non-finite value '" + s + "' (NaN and inf are not allowed)");
      tab.columns[c].push_back(v);
    }
    tab.lines.push_back(line_no);
  }
  if (!have_header) throw InputError(source + ": empty CSV (no header row)");
  if (tab.rows() < opt.min_rows)
    throw InputError(source + ": " + std::to_string(tab.rows()) + " data rows, need at least " +
                     std::to_string(opt.min_rows));
  if (!opt.increasing.empty() && tab.has(opt.increasing)) {
    const auto& t = tab.column(opt.increasing);
    for (size_t i = 1; i < t.size(); ++i)
      if (!(t[i] > t[i - 1])) {
        const auto j = size_t(std::find(tab.header.begin(), tab.header.end(), opt.increasing) -
                              tab.header.begin());
        throw InputError(where(tab.lines[i]) + "row " + std::to_string(i + 1) + ", column '" +
                         opt.increasing + "' (" + std::to_string(j + 1) + "): " +
                         format_shortest(t[i]) + " is not greater than the previous row's " +
                         format_shortest(t[i - 1]) + " (must be strictly increasing)");
      }
  }
  return tab;
}

CsvTable read_csv(const std::string& path, const CsvReadOptions& opt) {
  return parse_csv(read_text_file(path, "CSV file"), path, opt);
}

// ---- logs -------------------------------------------------------------------------------

const std::vector<std::string>& log_required_columns() {
  static const std::vector<std::string> v{"t", "tau", "theta_m", "theta_l"};
  return v;
}
const std::vector<std::string>& log_optional_columns() {
  static const std::vector<std::string> v{"omega_m", "omega_l"};
  return v;
}

namespace {

// Every value of `tab` within `lim`, and every angle step within max_speed · Δt.
void check_plausible(const CsvTable& tab, const LogPlausibility& lim) {
  auto fail = [&](size_t i, const std::string& col, const std::string& why) {
    const auto j =
        size_t(std::find(tab.header.begin(), tab.header.end(), col) - tab.header.begin());
    throw InputError(tab.source + ":" + std::to_string(tab.lines[i]) + ": row " +
                     std::to_string(i + 1) + ", column '" + col + "' (" + std::to_string(j + 1) +
                     "): " + why + " (not physically plausible; a corrupt cell?)");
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
