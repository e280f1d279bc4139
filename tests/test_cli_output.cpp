// What `gts` prints (issue 13, items 3 and 4): --version, a short top-level --help with the
// exit-code table, the unknown-command hint, and progress on stderr kept to a readable
// number of lines by src/cli/progress.hpp (--quiet: the summary only; --verbose: all).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli/progress.hpp"
#include "support/cli_run.hpp"
#include "support/tune_support.hpp"

namespace {

using gts::test::run_cli;
using gts::test::ScratchDir;

size_t lines(const std::string& s) {
  size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// The short tune of the other CLI tests (tests/support/tune_support.hpp).
std::string short_sets(const std::vector<std::string>& extra = {}) {
  std::string s;
  auto o = gts::test::short_paper_overrides();
  o.insert(o.end(), extra.begin(), extra.end());
  for (const auto& a : o) s += " --set '" + a + "'";
  return s;
}

}  // namespace

TEST_CASE("gts --version prints the version and exits 0", "[cli][output]") {
  ScratchDir s("version");
  const auto r = run_cli("--version", s);
  CHECK(r.rc == 0);
  CHECK(r.out == std::string("gts ") + GTS_VERSION + "\n");
}

TEST_CASE("gts --help: at most 40 lines with the commands and the exit-code table",
          "[cli][output]") {
  ScratchDir s("help_top");
  const auto r = run_cli("--help", s);
  INFO(r.out);
  CHECK(r.rc == 0);
  CHECK(lines(r.out) <= 40);
  for (const char* c : {"simulate", "tune", "identify", "verify", "reproduce", "--version",
                        "--quiet", "--verbose", "gts <command> --help", "Exit codes"})
    CHECK(r.out.find(c) != std::string::npos);
  for (const char* code :
       {"  0  ok", "  2  bad input", "  3  ran but did not succeed", "  4  internal error"})
    CHECK(r.out.find(code) != std::string::npos);
}

TEST_CASE("gts simulat names the command, suggests simulate, exits 2", "[cli][output]") {
  ScratchDir s("unknown_cmd");
  for (const std::string args : {"simulat x.yaml", "--quiet simulat"}) {
    const auto r = run_cli(args, s);
    INFO(args << ": " << r.err);
    CHECK(r.rc == 2);
    CHECK(r.err.find("unknown command 'simulat'") != std::string::npos);
    CHECK(r.err.find("did you mean 'simulate'?") != std::string::npos);
  }
}

TEST_CASE("progress gap off a terminal: 2 s early, a fifth of the run later, at most 60 s",
          "[cli][output]") {
  using gts::cli::ProgressLog;
  CHECK(ProgressLog::log_gap(0.0) == 2.0);
  CHECK(ProgressLog::log_gap(10.0) == 2.0);
  CHECK(ProgressLog::log_gap(100.0) == Approx(20.0));
  CHECK(ProgressLog::log_gap(3600.0) == 60.0);
}

TEST_CASE("gts --quiet prints only the summary line, before or after the command",
          "[cli][output]") {
  ScratchDir s("quiet");
  for (const std::string& args : std::vector<std::string>{
           "--quiet simulate embedded:paper_fl_step_rho20 --set simulation.t_final=1 --no-plots "
           "--out o1",
           "simulate embedded:paper_fl_step_rho20 --set simulation.t_final=1 --no-plots --out o2 "
           "--quiet",
           "tune --quiet embedded:tune_paper_margins" + short_sets() + " --no-plots --out o3"}) {
    const auto r = run_cli(args, s);
    INFO(args << ": " << r.err);
    CHECK(r.rc == 0);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find(": status ok") != std::string::npos);
  }
  const auto both = run_cli("--quiet --verbose simulate embedded:paper_fl_step_rho20", s);
  CHECK(both.rc == 2);
}

// The bounds are about throttling: a default `gts tune` reports about 2,500 progress events
// (every COBYLA evaluation, every ISRES generation) over ~100 s.
TEST_CASE("default gts tune: at most 30 stderr lines", "[cli][output][slow]") {
  ScratchDir s("tune_lines");
  const auto r = run_cli("tune --no-plots --out out", s);
  INFO(r.err);
  CHECK(r.rc == 0);
  CHECK(lines(r.err) <= 30);
  CHECK(r.err.find("gts tune: global it 1,") != std::string::npos);  // the first event shown
  CHECK(r.err.find(": status ok") != std::string::npos);
}

// The full default Pareto sweep (two payoff tunes and 15 levels) runs for many minutes, so
// this one is the short tune's sweep (tune_paper_margins with the budgets of the other CLI
// tests): still hundreds of progress events over many stages (payoff runs, every level's
// local run), which --verbose shows one per line — the default must hold them to ≤ 60.
TEST_CASE("gts tune --pareto: at most 60 stderr lines, --verbose shows every event",
          "[cli][output][slow]") {
  ScratchDir s("pareto_lines");
  const std::string args =
      "tune --pareto embedded:tune_paper_margins" + short_sets() + " --no-plots --out ";
  const auto r = run_cli(args + "a", s);
  INFO(r.err);
  CHECK(r.rc == 0);
  CHECK(lines(r.err) <= 60);
  const auto v = run_cli("--verbose " + args + "b", s);
  CHECK(v.rc == 0);
  CHECK(lines(v.err) > 200);  // the events that the default throttles away
  CHECK(lines(v.err) > lines(r.err));
}

// On a terminal (a pseudo-terminal from script(1), where it exists): one status line
// rewritten in place ("\r" + clear to the end of the line), then the summary.
TEST_CASE("on a terminal: one rewritten status line, then the summary", "[cli][output]") {
  if (std::system("command -v script >/dev/null 2>&1") != 0) {
    WARN("script(1) not installed: not checked");
    return;
  }
  ScratchDir s("tty");
  const auto out = s.dir / "tty.txt";
  const std::string cmd =
      "cd " + gts::test::shell_quote(s.dir.string()) + " && script -qec " +
      gts::test::shell_quote(std::string(GTS_CLI) + " tune embedded:tune_paper_margins" +
                             short_sets() + " --no-plots --out o") +
      " /dev/null > " + gts::test::shell_quote(out.string());
  REQUIRE(std::system(cmd.c_str()) == 0);
  const std::string t = gts::test::slurp(out);
  INFO(t);
  CHECK(t.find("\r\033[K") != std::string::npos);  // the status line was written
  CHECK(lines(t) <= 3);                            // header and summary (and a spare)
  CHECK(t.find(": status ok") != std::string::npos);
}
