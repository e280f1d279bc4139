#pragma once
// The file conventions every result folder must keep (io/csv.hpp, io/report.hpp): each CSV
// has a "# units:" line right above its header with one non-empty unit per column, each JSON
// report an object with "schema_version". Used by the tests that run a command anyway.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "io/report.hpp"

namespace gts::test {

inline std::vector<std::string> comma_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// Checks every *.csv and *.json under `dir` (recursively); returns how many files it checked.
inline int check_file_formats(const std::filesystem::path& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const auto& p = e.path();
    if (!e.is_regular_file()) continue;
    if (p.extension() == ".csv") {
      INFO(p.string());
      std::istringstream in(slurp(p));
      std::string line, last_comment;
      while (std::getline(in, line) && (line.empty() || line[0] == '#'))
        if (!line.empty()) last_comment = line;
      REQUIRE(last_comment.rfind("# units: ", 0) == 0);
      const auto units = comma_cells(last_comment.substr(9));
      const auto header = comma_cells(line);
      CHECK(units.size() == header.size());
      for (size_t j = 0; j < units.size(); ++j) {
        INFO("column " << (j < header.size() ? header[j] : "?"));
        CHECK_FALSE(units[j].empty());
        CHECK(units[j].find(' ') == std::string::npos);
      }
      ++n;
    } else if (p.extension() == ".json") {
      INFO(p.string());
      const auto j = nlohmann::json::parse(slurp(p));
      REQUIRE(j.is_object());
      REQUIRE(j.contains("schema_version"));
      CHECK(j["schema_version"] == kReportSchemaVersion);
      ++n;
    }
  }
  return n;
}

}  // namespace gts::test
