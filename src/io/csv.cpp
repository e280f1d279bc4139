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

// The cells of one line, split at every ',' outside double quotes: a quoted cell ("t",
// pandas' quoting) loses its quotes ("" inside is one '"'), every cell its outer blanks.
std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c != '"')
        cur += c;
      else if (i + 1 < line.size() && line[i + 1] == '"')
        cur += line[++i];
      else
        quoted = false;
    } else if (c == '"' && trim(cur).empty()) {
      quoted = true;
      cur.clear();
    } else if (c == ',') {
      cells.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  cells.push_back(trim(cur));
  return cells;
}

// The units of a "units: a,b,c" comment (text after '#'), or false when it is another comment.
bool units_comment(const std::string& comment, std::vector<std::string>& units) {
  if (comment.compare(0, 6, "units:") != 0) return false;
  units = split_cells(comment.substr(6));
  return true;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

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

size_t CsvTable::position(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? 0 : size_t(it - header.begin()) + size_t(first_column);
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
  long units_line = 0;          // file line of the "# units:" comment (0: none)
  auto where = [&](long ln) { return source + ":" + std::to_string(ln) + ": "; };

  while (std::getline(in, line)) {
    ++line_no;
    if (line_no == 1 && line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0)
      line.erase(0, 3);  // UTF-8 byte-order mark
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      tab.comments.push_back(trim(t.substr(1)));
      if (units_line == 0 && units_comment(tab.comments.back(), tab.units)) units_line = line_no;
      continue;
    }
    std::vector<std::string> cells = split_cells(t);
    const size_t file_cells = cells.size();
    if (!have_header) {
      have_header = true;
      // pandas' DataFrame.to_csv: an unnamed first column holds the row index.
      if (cells.size() > 1 && cells.front().empty()) tab.first_column = 2;
      const size_t off = size_t(tab.first_column - 1);
      for (size_t j = off; j < cells.size(); ++j) {
        if (cells[j].empty())
          throw InputError(where(line_no) + "header: column " + std::to_string(j + 1) +
                           " has no name");
        for (size_t i = off; i < j; ++i)
          if (cells[i] == cells[j])
            throw InputError(where(line_no) + "header: column '" + cells[j] +
                             "' appears twice (columns " + std::to_string(i + 1) + " and " +
                             std::to_string(j + 1) + ")");
      }
      cells.erase(cells.begin(), cells.begin() + long(off));
      tab.header = cells;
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
             std::to_string(j + size_t(tab.first_column)) + "): ";
    };
    const size_t header_cells = tab.header.size() + size_t(tab.first_column - 1);
    if (file_cells != header_cells)
      throw InputError(where(line_no) + "row " + std::to_string(row) + ": " +
                       std::to_string(file_cells) + " cells, but the header has " +
                       std::to_string(header_cells) + " columns");
    cells.erase(cells.begin(), cells.begin() + (tab.first_column - 1));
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
  if (units_line != 0) {
    if (tab.units.size() != tab.header.size())
      throw InputError(where(units_line) + "units line has " + std::to_string(tab.units.size()) +
                       " units, but the header has " + std::to_string(tab.header.size()) +
                       " columns (" + join(tab.header) + ")");
    for (size_t j = 0; j < tab.units.size(); ++j)
      if (tab.units[j].empty())
        throw InputError(where(units_line) + "units line: column '" + tab.header[j] + "' (" +
                         std::to_string(j + size_t(tab.first_column)) +
                         ") has no unit (\"1\" if dimensionless)");
  }
  if (tab.rows() < opt.min_rows)
    throw InputError(source + ": " + std::to_string(tab.rows()) + " data rows, need at least " +
                     std::to_string(opt.min_rows));
  if (!opt.increasing.empty() && tab.has(opt.increasing)) {
    const auto& t = tab.column(opt.increasing);
    for (size_t i = 1; i < t.size(); ++i)
      if (!(t[i] > t[i - 1])) {
        throw InputError(where(tab.lines[i]) + "row " + std::to_string(i + 1) + ", column '" +
                         opt.increasing + "' (" + std::to_string(tab.position(opt.increasing)) +
                         "): " + format_shortest(t[i]) +
                         " is not greater than the previous row's " + format_shortest(t[i - 1]) +
                         " (must be strictly increasing)");
      }
  }
  return tab;
}

CsvTable read_csv(const std::string& path, const CsvReadOptions& opt) {
  return parse_csv(read_text_file(path, "CSV file"), path, opt);
}

}  // namespace gts
