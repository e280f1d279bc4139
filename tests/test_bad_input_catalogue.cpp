// The bad-input catalogue (tests/bad_inputs/catalogue.yaml) through the real binary: every
// case must exit with its code (2 for bad input), name what is wrong (file and key, or row
// and column: the case's `names`), and write nothing (no --out folder, no other new file).
//
// A case: `cmd` (arguments after `gts`; ` --out out` is appended unless the case sets
// `out: false`), input files made from `copy` (repo files), `files` (literal text),
// `edit` (file: [[old, new], ...], each the first occurrence) and `log_edit` (a cell of the
// 2 s log the test simulates once: {file, row, column, value}), `exit` and `names`.
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "support/cli_run.hpp"

using namespace gts::test;
namespace fs = std::filesystem;

namespace {

std::string replace_first(std::string s, const std::string& from, const std::string& to,
                          const std::string& where) {
  const auto p = s.find(from);
  if (p == std::string::npos) FAIL(where << ": edit text '" << from << "' not found");
  return s.replace(p, from.size(), to);
}

// `log` with the cell (data row `row`, 1-based, column `column`) set to `value`.
std::string edit_log_cell(const std::string& log, long row, const std::string& column,
                          const std::string& value) {
  std::istringstream in(log);
  std::ostringstream out;
  std::vector<std::string> header;
  long n = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') {
      out << line << "\n";
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (header.empty()) {
      header = cells;
    } else if (++n == row) {
      const auto j = size_t(std::find(header.begin(), header.end(), column) - header.begin());
      REQUIRE(j < cells.size());
      cells[j] = value;
    }
    for (size_t j = 0; j < cells.size(); ++j) out << (j ? "," : "") << cells[j];
    out << "\n";
  }
  return out.str();
}

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> s;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    s.insert(fs::relative(e.path(), dir).string());
  return s;
}

}  // namespace

TEST_CASE(
    "bad-input catalogue: exit 2, the message names file and key or row and column, "
    "nothing written",
    "[cli][bad_input]") {
  const fs::path src(GTS_SOURCE_DIR);
  const YAML::Node cat = YAML::LoadFile((src / "tests/bad_inputs/catalogue.yaml").string());
  REQUIRE(cat.IsSequence());
  CHECK(cat.size() >= 120);

  // The clean log every log_edit starts from: 2 s of the paper's FL step at 1 kHz.
  ScratchDir base("catalogue_base");
  const CliRun made = run_cli(
      "simulate embedded:paper_fl_step_rho20 --set simulation.t_final=2 --log log.csv --out o "
      "--no-plots",
      base);
  REQUIRE(made.rc == 0);
  const std::string clean_log = slurp(base.dir / "log.csv");

  std::set<std::string> ids;
  std::map<std::string, int> per_command;
  for (const YAML::Node& c : cat) {
    const std::string id = c["id"].as<std::string>();
    INFO("case " << id);
    REQUIRE(ids.insert(id).second);  // ids are unique
    ScratchDir s("catalogue");
    if (c["copy"])
      for (const auto& kv : c["copy"])
        fs::copy_file(src / kv.second.as<std::string>(), s.dir / kv.first.as<std::string>());
    if (c["files"])
      for (const auto& kv : c["files"]) {
        fs::create_directories((s.dir / kv.first.as<std::string>()).parent_path());
        s.write(kv.first.as<std::string>(), kv.second.as<std::string>());
      }
    if (c["log_edit"]) {
      const YAML::Node e = c["log_edit"];
      s.write(e["file"].as<std::string>(),
              edit_log_cell(clean_log, e["row"].as<long>(), e["column"].as<std::string>(),
                            e["value"].as<std::string>()));
    }
    if (c["clean_log"]) s.write(c["clean_log"].as<std::string>(), clean_log);
    if (c["edit"])
      for (const auto& kv : c["edit"]) {
        const fs::path f = s.dir / kv.first.as<std::string>();
        std::string text = slurp(f);
        for (const auto& pair : kv.second)
          text = replace_first(text, pair[0].as<std::string>(), pair[1].as<std::string>(), id);
        std::ofstream(f, std::ios::trunc) << text;
      }
    const std::set<std::string> before = entries(s.dir);
    const std::string cmd = c["cmd"].as<std::string>();
    const bool with_out = !c["out"] || c["out"].as<bool>();
    const CliRun r = run_cli(cmd + (with_out ? " --out out" : ""), s);
    INFO("gts " << cmd << "\nstderr: " << r.err);
    CHECK(r.rc == c["exit"].as<int>());
    for (const auto& n : c["names"]) CHECK(r.err.find(n.as<std::string>()) != std::string::npos);
    CHECK(r.err.find("internal error") == std::string::npos);
    // Nothing written: no --out folder, and no file beside the inputs.
    std::set<std::string> after = entries(s.dir);
    after.erase("stdout.txt");
    after.erase("stderr.txt");
    CHECK(after == before);
    ++per_command[cmd.substr(0, cmd.find(' '))];
  }
  // Every command is covered, and logs (through identify) in earnest.
  for (const char* cmd : {"simulate", "tune", "identify", "verify"}) {
    INFO(cmd);
    CHECK(per_command[cmd] >= 10);
  }
}
