// Regression tests of the hostile-user findings (issue 11) that are not plain exit-2 cases
// (those are in tests/bad_inputs/catalogue.yaml): a fit whose cost turns non-finite, an
// in-range outlier that used to run a fit for minutes, fixed-step RK4 diverging, FL gains
// that overflow, and SIGINT / SIGTERM in simulate, identify and tune --pareto.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli/interrupt.hpp"
#include "identify/identify.hpp"
#include "support/cli_run.hpp"
#include "support/identify_cases.hpp"
#include "support/paper_cases.hpp"

using namespace gts;
using namespace gts::test;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

json read_json(const fs::path& p) { return json::parse(slurp(p)); }

using gts::test::kBacklash;
using gts::test::kFactor2;

}  // namespace

TEST_CASE("identify: a log whose model response overflows ends failed, no crash",
          "[identify][reliability]") {
  const PlantParams truth = paper_plant();
  ExperimentLog log = experiment(paper_pd_sine(2.0), clean_sensors());
  log.theta_l[300] = 1e300;  // past io's plausibility check: straight into the library
  const IdentifyResult r = identify({log}, free_options(truth, kBacklash, kFactor2));
  CHECK(r.status == Status::failed);
  CHECK(r.message.find("not finite") != std::string::npos);
  REQUIRE(r.estimates.size() == 4);
  for (const auto& e : r.estimates) CHECK(std::isnan(e.std));  // no standard errors
}

TEST_CASE("gts identify: an in-range torque outlier ends in seconds with exit 3",
          "[identify][cli][reliability]") {
  ScratchDir s("outlier");
  REQUIRE(run_cli("simulate embedded:paper_fl_step_rho20 --set simulation.t_final=2 --log a.csv "
                  "--out o --no-plots",
                  s)
              .rc == 0);
  // Row 301's torque set to -9e6 N·m (within |tau| <= 1e7): took 113 s before the bound at
  // 1000x the plant: value (the clean fit: under 1 s). `timeout` only guards against a hang
  // (exit 124); it asserts no speed.
  const std::string edit = "awk -F, -v OFS=, '/^[0-9]/&&++n==301{$2=\"-9e6\"}1' a.csv > b.csv && ";
  const CliRun r =
      run_cli_env(edit + "timeout 120",
                  "identify --log b.csv --plant " + std::string(GTS_SOURCE_DIR) +
                      "/problems/paper_fl_step_rho20.yaml --free k_l,k_r,alpha_l,alpha_r --out fit",
                  s);
  CHECK(r.rc == 3);
  const json rep = read_json(s.dir / "fit" / "report.json");
  CHECK(rep["status"] != "ok");
  // The reproducer: theta_l = 1e308 in row 301 → exit 2 naming row and column.
  const CliRun big = run_cli_env(
      "awk -F, -v OFS=, '/^[0-9]/&&++n==301{$4=\"1e308\"}1' a.csv > c.csv && timeout 60",
      "identify --log c.csv --plant " + std::string(GTS_SOURCE_DIR) +
          "/problems/paper_fl_step_rho20.yaml --free k_l,k_r,alpha_l,alpha_r --out fit2",
      s);
  CHECK(big.rc == 2);
  CHECK(big.err.find("row 301, column 'theta_l'") != std::string::npos);
  CHECK_FALSE(fs::exists(s.dir / "fit2"));
}

TEST_CASE("gts simulate: fixed-step RK4 that diverges and FL gains that overflow exit 3",
          "[sim][cli][reliability]") {
  ScratchDir s("diverge");
  const CliRun r = run_cli(
      "simulate embedded:paper_fl_step_rho20 --set simulation.method=rk4 --set "
      "simulation.rk4_dt=1 --set simulation.output_dt=1 --out o --no-plots",
      s);
  CHECK(r.rc == 3);
  CHECK(read_json(s.dir / "o" / "metrics.json")["status"] == "diverged");
  CHECK(r.err.find("rk4_dt") != std::string::npos);
  // Poles at -1e-6: tau = -inf at t = 0 used to go into trajectory.csv, blamed on rho.
  const CliRun g = run_cli(
      "simulate embedded:paper_fl_step_rho20 --set 'controller.poles=[-1e-6,-1e-6,-1e-6,-1e-6]' "
      "--out g --no-plots",
      s);
  CHECK(g.rc == 3);
  CHECK(g.err.find("gains") != std::string::npos);
  CHECK(g.err.find("lower rho") == std::string::npos);
  CHECK(slurp(s.dir / "g" / "trajectory.csv").find("inf") == std::string::npos);
}

TEST_CASE(
    "SIGINT and SIGTERM: simulate, identify, tune --pareto keep what is done; verify and "
    "reproduce write nothing; exit 3",
    "[cli][reliability][interrupt]") {
  ScratchDir s("signals");
  // simulate: the paper's square wave over 2e6 s (about a minute of integration), SIGINT
  // after 1 s.
  const CliRun sim = run_cli_env("timeout --preserve-status -s INT 1",
                                 "simulate embedded:paper_fl_square_rho20 --set "
                                 "simulation.t_final=2e6 --set simulation.output_dt=10 --set "
                                 "simulation.max_steps=1000000000 --out sim --no-plots",
                                 s);
  CHECK(sim.rc == 3);
  const json m = read_json(s.dir / "sim" / "metrics.json");
  CHECK(m["status"] == "interrupted");
  CHECK(fs::file_size(s.dir / "sim" / "trajectory.csv") > 1000);
  // identify: the built-in study (a fit, then 30 Monte Carlo seeds), SIGTERM after 8 s.
  const CliRun id =
      run_cli_env("timeout --preserve-status -s TERM 8", "identify --out id --no-plots", s);
  CHECK(id.rc == 3);
  const json rep = read_json(s.dir / "id" / "report.json");
  CHECK(rep["status"] == "interrupted");
  CHECK(fs::exists(s.dir / "id" / "identified.yaml"));
  if (rep.contains("monte_carlo"))
    CHECK(rep["monte_carlo"]["runs"].get<int>() < 30);  // the finished seeds only
  // verify and reproduce: their verdicts need every run, so nothing is written.
  const CliRun ve = run_cli_env("timeout --preserve-status -s INT 4", "verify --out ve", s);
  CHECK(ve.rc == 3);
  CHECK(ve.err.find("interrupted") != std::string::npos);
  CHECK((!fs::exists(s.dir / "ve") || fs::is_empty(s.dir / "ve")));
  const CliRun rp = run_cli_env("timeout --preserve-status -s INT 0.5", "reproduce --out rp",
                                s);  // it takes ~2 s
  CHECK(rp.rc == 3);
  CHECK_FALSE(fs::exists(s.dir / "rp" / "README.md"));
  // tune --pareto interrupted in its payoff runs: the ends reached are kept as points.
  const CliRun pa =
      run_cli_env("timeout --preserve-status -s INT 4", "tune --pareto --no-plots --out pa", s);
  CHECK(pa.rc == 3);
  const json pr = read_json(s.dir / "pa" / "report.json");
  CHECK(pr["status"] == "interrupted");
  CHECK(pr["points"].size() >= 1);
  CHECK(fs::exists(s.dir / "pa" / "pareto" / "point_01.yaml"));
}

TEST_CASE("SIGINT delivered twice at once (as timeout and init systems do) is one request",
          "[cli][reliability][interrupt]") {
  ScratchDir s("double_signal");
  // The paper's square wave over 2e6 s (about a minute of integration), two SIGINTs 10 ms
  // apart after 1 s; the shell reports gts' exit status.
  const CliRun r = run_cli_env(
      "(",
      "simulate embedded:paper_fl_square_rho20 --set simulation.t_final=2e6 --set "
      "simulation.output_dt=10 --set simulation.max_steps=1000000000 --no-plots --out a & "
      "p=$!; sleep 1; kill -INT $p; sleep 0.01; kill -INT $p; wait $p; echo rc=$? >&2)",
      s);
  INFO(r.err);
  CHECK(r.err.find("rc=3") != std::string::npos);
  CHECK(read_json(s.dir / "a" / "metrics.json")["status"] == "interrupted");
}

TEST_CASE("InterruptScope: a repeat within 0.5 s is ignored, a later second signal kills",
          "[cli][reliability][interrupt]") {
  // In a child process each: raise() runs the handler before it returns.
  auto child = [](bool second_later) {
    const pid_t pid = fork();
    if (pid == 0) {
      cli::InterruptScope scope;
      raise(SIGINT);
      raise(SIGINT);  // the same request
      if (!cli::InterruptScope::raised()) _exit(10);
      if (second_later) {
        usleep(600000);
        raise(SIGTERM);  // a second request: the default action
      }
      _exit(3);
    }
    int st = 0;
    waitpid(pid, &st, 0);
    return st;
  };
  const int once = child(false);
  CHECK(WIFEXITED(once));
  CHECK(WEXITSTATUS(once) == 3);
  const int twice = child(true);
  CHECK(WIFSIGNALED(twice));
  CHECK(WTERMSIG(twice) == SIGTERM);
}
