// The CSV writer of io/csv.hpp: comments, the units line, the header, the rows.
#include <stdexcept>

#include "io/csv.hpp"
#include "io/files.hpp"

namespace gts {

std::string csv_units_comment(const std::vector<CsvColumn>& columns) {
  std::string s = "units: ";
  for (size_t j = 0; j < columns.size(); ++j) {
    const CsvColumn& c = columns[j];
    if (c.unit.empty() || c.unit.find_first_of(",\r\n") != std::string::npos)
      throw std::invalid_argument("csv_text: column '" + c.name + "' has unit '" + c.unit +
                                  "' (need a non-empty unit without ',', \"1\" if none)");
    s += (j ? "," : "") + c.unit;
  }
  return s;
}

std::string csv_text(const std::vector<CsvColumn>& columns,
                     const std::vector<std::string>& comments, int digits) {
  const size_t n = columns.empty() ? 0 : columns.front().values.size();
  for (const auto& c : columns)
    if (c.values.size() != n)
      throw std::invalid_argument("csv_text: column '" + c.name + "' has " +
                                  std::to_string(c.values.size()) + " values, expected " +
                                  std::to_string(n));
  std::string out;
  out.reserve((n + 1) * columns.size() * 24);
  for (const auto& c : comments) out += "# " + c + "\n";
  out += "# " + csv_units_comment(columns) + "\n";
  for (size_t j = 0; j < columns.size(); ++j) out += (j ? "," : "") + columns[j].name;
  out += "\n";
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < columns.size(); ++j) {
      if (j) out += ',';
      const double v = columns[j].values[i];
      out += digits > 0 ? format_significant(v, digits) : format_shortest(v);
    }
    out += '\n';
  }
  return out;
}

void write_csv(const std::string& path, const std::vector<CsvColumn>& columns,
               const std::vector<std::string>& comments, int digits) {
  write_file_atomic(path, csv_text(columns, comments, digits));
}

}  // namespace gts
