// gts batch (issue 15 goal 7): the manifest is strict (every error names the file, line and
// key, exit 2 and nothing created), and a batch records each job's own exit code and status —
// a failing job does not stop the others, and a rerun does not mistake an earlier report for
// the job's. The fleet itself, serial against --workers and mpirun: tests/batch/fleet.sh.
#include <catch2/catch.hpp>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/batch_manifest.hpp"
#include "model/errors.hpp"
#include "support/cli_run.hpp"

using namespace gts;
using gts::test::run_cli;
using gts::test::ScratchDir;
namespace fs = std::filesystem;

namespace {
std::string parse_error(const std::string& yaml) {
  try {
    parse_batch_manifest(yaml, "dir/m.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("batch manifest: defaults then args, names, folder and out", "[batch]") {
  const BatchManifest m = parse_batch_manifest(
      "defaults: {identify: [--plant, k.yaml]}\n"
      "jobs:\n"
      "  - {name: a1, command: identify, args: [--log, a.csv, --set, x=1]}\n"
      "  - {name: b, command: simulate, args: [embedded:paper_pd_step, 3]}\n",
      "dir/m.yaml");
  CHECK(m.name == "m");
  CHECK(m.folder == "dir");
  CHECK(m.out == "results/batch/m");
  REQUIRE(m.jobs.size() == 2);
  CHECK(m.jobs[0].args ==
        std::vector<std::string>{"--plant", "k.yaml", "--log", "a.csv", "--set", "x=1"});
  CHECK(m.jobs[1].args == std::vector<std::string>{"embedded:paper_pd_step", "3"});
}

TEST_CASE("batch manifest: each error names the file, line and key", "[batch]") {
  struct Case {
    const char* yaml;
    const char* want;
  };
  for (const Case& c : std::vector<Case>{
           {"jobs: [{name: a, command: simulate}]\nparallel: 3\n", "parallel"},
           {"jobs: [{name: a, command: simulate, argz: []}]\n", "argz"},
           {"jobs: [{name: a, command: simulate}, {name: a, command: tune}]\n",
            "'a' names two jobs"},
           {"jobs: [{name: a, command: batch}]\n", "'batch': unknown command"},
           {"jobs: [{name: a, command: tune, args: [--out, x]}]\n", "the batch sets each job"},
           {"jobs: [{name: a, command: tune, args: [--out=x]}]\n", "the batch sets each job"},
           {"jobs: [{name: a, command: tune, args: --log}]\n", "list of command-line"},
           {"jobs: [{name: ../up, command: tune}]\n", "not usable as a folder name"},
           {"jobs: [{command: tune}]\n", "name: missing"},
           {"jobs: []\n", "non-empty list"},
           {"name: x\n", "jobs: missing"},
           {"defaults: {fly: [a]}\njobs: [{name: a, command: tune}]\n", "unknown command"},
       }) {
    INFO(c.yaml);
    const std::string e = parse_error(c.yaml);
    CHECK(e.find("dir/m.yaml") != std::string::npos);
    CHECK(e.find(c.want) != std::string::npos);
  }
}

TEST_CASE("gts batch: a failing job is recorded, the others run; a bad manifest runs nothing",
          "[batch][cli]") {
  ScratchDir s("batch_cli");
  s.write("m.yaml",
          "defaults: {simulate: [--no-plots, --set, simulation.t_final=1]}\n"
          "jobs:\n"
          "  - {name: pd, command: simulate, args: [embedded:paper_pd_step]}\n"
          "  - {name: missing, command: simulate, args: [nope.yaml]}\n"
          "  - {name: fl, command: simulate, args: [embedded:paper_fl_step_rho2]}\n");
  for (int pass = 0; pass < 2; ++pass) {  // the second: earlier reports must not count
    INFO("pass " << pass);
    const auto r = run_cli("batch m.yaml --workers 2 --out out", s);
    INFO(r.err);
    CHECK(r.rc == 3);
    CHECK(r.err.find("1 of 3") == std::string::npos);
    CHECK(r.err.find("2 of 3 job(s) ok") != std::string::npos);
    CHECK(r.err.find("missing (simulate): exit 2") != std::string::npos);
    const std::string csv = gts::test::slurp(s.dir / "out" / "summary.csv");
    CHECK(csv.find("# units: 1,-,-,1,-,s,1\n") != std::string::npos);
    CHECK(csv.find("\n0,pd,simulate,0,ok,") != std::string::npos);
    CHECK(csv.find("\n1,missing,simulate,2,exit 2,") != std::string::npos);
    CHECK(csv.find("\n2,fl,simulate,0,ok,") != std::string::npos);
    CHECK(fs::exists(s.dir / "out" / "pd" / "metrics.json"));
    CHECK_FALSE(fs::exists(s.dir / "out" / "missing"));
    CHECK(gts::test::slurp(s.dir / "out" / "logs" / "missing.log").find("nope.yaml") !=
          std::string::npos);
  }
  // The same job alone gives the same trajectory (the batch adds nothing to a job).
  const auto one = run_cli(
      "simulate embedded:paper_pd_step --no-plots --set simulation.t_final=1 --out alone", s);
  REQUIRE(one.rc == 0);
  CHECK(gts::test::slurp(s.dir / "alone" / "trajectory.csv") ==
        gts::test::slurp(s.dir / "out" / "pd" / "trajectory.csv"));
  // A bad manifest: exit 2, the message names the key, nothing created.
  s.write("bad.yaml", "jobs: [{name: a, command: simulate, args: [x]}]\nworkers: 2\n");
  const auto bad = run_cli("batch bad.yaml --out bad_out", s);
  CHECK(bad.rc == 2);
  CHECK(bad.err.find("bad.yaml") != std::string::npos);
  CHECK(bad.err.find("workers") != std::string::npos);
  CHECK_FALSE(fs::exists(s.dir / "bad_out"));
  const auto w = run_cli("batch m.yaml --workers -1 --out w", s);
  CHECK(w.rc == 2);
  CHECK(w.err.find("--workers -1") != std::string::npos);
  CHECK_FALSE(fs::exists(s.dir / "w"));
}

namespace {
// monte_carlo.csv's rows by seed: column name → cell, without the wall_time column.
using McRow = std::map<std::string, std::string>;
std::map<std::string, McRow> monte_carlo_rows(const fs::path& csv) {
  std::istringstream in(gts::test::slurp(csv));
  std::map<std::string, McRow> rows;
  std::vector<std::string> names;
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::istringstream f(line);
    for (std::string c; std::getline(f, c, ',');) cells.push_back(c);
    return cells;
  };
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("seed,", 0) == 0) {
      names = split(line);
      continue;
    }
    const auto cells = split(line);
    McRow row;
    for (size_t i = 1; i < cells.size() && i < names.size(); ++i)
      if (names[i] != "wall_time") row[names[i]] = cells[i];
    rows[cells[0]] = row;
  }
  return rows;
}
// The same fit of the same seed: every cell equal, except that the standard errors (columns
// *_std, *_std_model, *_z) come from ceres::Covariance, whose last bits depend on where its
// work arrays land in memory (tests/test_parallel.cpp: up to 5e-15 relative): 1e-13 there.
void check_same_fit(const McRow& a, const McRow& b) {
  REQUIRE(a.size() == b.size());
  for (const auto& [name, cell] : a) {
    INFO(name);
    REQUIRE(b.count(name) == 1);
    const bool from_covariance = name.find("_std") != std::string::npos ||
                                 (name.size() > 2 && name.compare(name.size() - 2, 2, "_z") == 0);
    if (from_covariance)
      CHECK(std::stod(cell) == Approx(std::stod(b.at(name))).epsilon(1e-13).margin(0));
    else
      CHECK(cell == b.at(name));
  }
}
}  // namespace

TEST_CASE("gts batch: one Monte Carlo split into jobs by monte_carlo_first_seed", "[batch][cli]") {
  ScratchDir s("batch_mc");
  s.write("mc.yaml",
          "defaults: {identify: [--no-plots, --workers, 1]}\n"
          "jobs:\n"
          "  - {name: all, command: identify, args: [--set, identify.synthetic.monte_carlo=4]}\n"
          "  - {name: first, command: identify, args: [--set, identify.synthetic.monte_carlo=2]}\n"
          "  - {name: second, command: identify, args: [--set, identify.synthetic.monte_carlo=2,\n"
          "      --set, identify.synthetic.monte_carlo_first_seed=3]}\n");
  const auto r = run_cli("batch mc.yaml --workers 2 --out out", s);
  INFO(r.err);
  REQUIRE(r.rc == 0);
  const auto all = monte_carlo_rows(s.dir / "out" / "all" / "monte_carlo.csv");
  const auto a = monte_carlo_rows(s.dir / "out" / "first" / "monte_carlo.csv");
  const auto b = monte_carlo_rows(s.dir / "out" / "second" / "monte_carlo.csv");
  REQUIRE(all.size() == 4);
  REQUIRE(a.size() == 2);
  REQUIRE(b.size() == 2);
  CHECK(a.count("1") == 1);
  CHECK(b.count("3") == 1);
  CHECK(b.count("4") == 1);
  for (const auto& part : {a, b})
    for (const auto& [seed, row] : part) {
      INFO("seed " << seed);
      REQUIRE(all.count(seed) == 1);
      check_same_fit(row, all.at(seed));  // the same fit of the same seed, whichever job ran it
    }
  // A first seed out of range is the job's bad input (exit 2), named.
  s.write("bad.yaml",
          "jobs: [{name: x, command: identify, args: [--set, "
          "identify.synthetic.monte_carlo_first_seed=0]}]\n");
  const auto bad = run_cli("batch bad.yaml --out bad", s);
  CHECK(bad.rc == 3);
  CHECK(gts::test::slurp(s.dir / "bad" / "logs" / "x.log").find("monte_carlo_first_seed") !=
        std::string::npos);
}
