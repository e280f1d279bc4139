// `gts simulate` through the real binary (GTS_CLI): bad input → exit 2, a message naming
// the key and no output folder; good input → files that agree with the library.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "analysis/metrics.hpp"
#include "io/csv.hpp"
#include "io/embedded_problems.hpp"
#include "io/plot.hpp"
#include "io/problem.hpp"
#include "io/trajectory_io.hpp"

using namespace gts;
namespace fs = std::filesystem;

namespace {

struct Run {
  int rc = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string shq(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

// A fresh scratch folder per test case.
struct Scratch {
  fs::path dir;
  explicit Scratch(const std::string& tag) {
    dir = fs::temp_directory_path() / ("gts_cli_" + tag + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
};

Run run_gts(const std::string& args, const Scratch& s, const std::string& env = "") {
  Run r;
  const fs::path o = s.dir / "stdout.txt", e = s.dir / "stderr.txt";
  const std::string cmd = "cd " + shq(s.dir.string()) + " && " + env + (env.empty() ? "" : " ") +
                          shq(GTS_CLI) + " " + args + " >" + shq(o.string()) + " 2>" +
                          shq(e.string());
  const int st = std::system(cmd.c_str());
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(o);
  r.err = slurp(e);
  return r;
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  REQUIRE(p != std::string::npos);
  return s.replace(p, from.size(), to);
}

// Runs of blanks and newlines → one space (help text is wrapped at spaces).
std::string squash(const std::string& s) {
  std::string o;
  for (char c : s) {
    const bool ws = c == ' ' || c == '\n' || c == '\t';
    if (ws && (o.empty() || o.back() == ' ')) continue;
    o += ws ? ' ' : c;
  }
  return o;
}

CsvTable read_all(const fs::path& p) {
  CsvReadOptions o;
  o.read_all = true;
  return read_csv(p.string(), o);
}

}  // namespace

TEST_CASE("gts simulate: bad problem files exit 2, name the key, write nothing", "[cli]") {
  Scratch s("bad");
  // The paper's problem, shortened to 1 s; each case breaks one thing in its text.
  const std::string good =
      replace(embedded_problem("paper_fl_step_rho20"), "t_final: 10,", "t_final: 1,");
  struct Case {
    const char* what;
    std::string text;
    const char* expect;  // substring of stderr
  };
  const Case cases[] = {
      {"yaml syntax", replace(good, "poles: [-3, -3, -3, -3]", "poles: [-3, -3, -3, -3"),
       "YAML syntax error"},
      {"unknown key", replace(good, "rho: 20", "rhoo: 20"), "controller.rhoo: unknown key"},
      {"unknown block", replace(good, "simulation:", "simulaton:"), "simulaton: unknown key"},
      {"wrong type", replace(good, "rho: 20 ", "rho: [20] "), "controller.rho: expected a number"},
      {"wrong type plant", replace(good, "J_l: 0.5", "J_l: heavy"), "plant.J_l: expected a number"},
      {"J_m <= 0", replace(good, "J_m: 0.01", "J_m: -0.01"), "plant.J_m: got -0.01"},
      {"J_l <= 0", replace(good, "J_l: 0.5", "J_l: 0"), "plant.J_l: got 0"},
      {"alpha_l < 0", replace(good, "alpha_l: 0.002", "alpha_l: -0.002"),
       "plant.alpha_l: got -0.002"},
      {"alpha_r < 0", replace(good, "alpha_r: 0.001", "alpha_r: -1e-3"),
       "plant.alpha_r: got -0.001"},
      {"rho <= 0", replace(good, "rho: 20", "rho: 0"), "controller.rho: got 0"},
      {"empty poles", replace(good, "poles: [-3, -3, -3, -3]", "poles: []"),
       "controller.poles: need exactly 4"},
      {"unstable pole", replace(good, "poles: [-3, -3, -3, -3]", "poles: [-3, -3, -3, 2]"),
       "controller.poles: pole 2+0i is not in the open left half-plane"},
      {"unpaired complex",
       replace(good, "poles: [-3, -3, -3, -3]", "poles: [-3, -3, -3, \"-1+2i\"]"),
       "controller.poles: complex pole without its conjugate"},
      {"non-finite", replace(good, "t_final: 1", "t_final: .nan"),
       "simulation.t_final: expected a finite number"},
  };
  int i = 0;
  for (const auto& c : cases) {
    INFO(c.what);
    const std::string name = "bad" + std::to_string(i++) + ".yaml";
    s.write(name, c.text);
    const Run r = run_gts("simulate " + name + " --out out_" + name, s);
    INFO(r.err);
    CHECK(r.rc == 2);
    CHECK(r.err.find(c.expect) != std::string::npos);
    CHECK(r.err.find(name) != std::string::npos);  // the file is named
    CHECK_FALSE(fs::exists(s.dir / ("out_" + name)));
  }
  // The good text itself runs (so the failures above are the edits' doing).
  s.write("good.yaml", good);
  const Run ok = run_gts("simulate good.yaml --out out_good --no-plots", s);
  INFO(ok.err);
  CHECK(ok.rc == 0);
  CHECK(fs::exists(s.dir / "out_good" / "trajectory.csv"));
  // A missing file, an unknown embedded problem and a log in a missing folder are bad input too.
  CHECK(run_gts("simulate nonexistent.yaml --out o1", s).rc == 2);
  CHECK_FALSE(fs::exists(s.dir / "o1"));
  const Run emb = run_gts("simulate embedded:no_such --out o2", s);
  CHECK(emb.rc == 2);
  CHECK(emb.err.find("paper_fl_step_rho20") != std::string::npos);  // lists the names
  const Run lg = run_gts("simulate good.yaml --out o3 --log missing_dir/log.csv", s);
  CHECK(lg.rc == 2);
  CHECK(lg.err.find("missing_dir") != std::string::npos);
  CHECK_FALSE(fs::exists(s.dir / "o3"));
}

TEST_CASE("gts simulate: --set overrides and rejects mistyped keys", "[cli]") {
  Scratch s("set");
  // paper_fl_step_rho20 with rho = 2 is paper_fl_step_rho2 (all other keys equal).
  const Run r =
      run_gts("simulate embedded:paper_fl_step_rho20 --set controller.rho=2 --out o --no-plots", s);
  INFO(r.err);
  REQUIRE(r.rc == 0);
  const ProblemFile pf = load_problem("embedded:paper_fl_step_rho2");
  const SimulationResult lib = simulate(pf.sim);
  const CsvTable t = read_all(s.dir / "o" / "trajectory.csv");
  REQUIRE(t.rows() == lib.traj.t.size());
  CHECK(t.column("theta_l").back() == lib.traj.x.back()[0]);
  CHECK(t.column("tau").back() == lib.traj.tau.back());
  // Two --set options, one of them a list.
  const Run r2 = run_gts(
      "simulate embedded:paper_fl_step_rho20 --set simulation.t_final=2 "
      "--set 'controller.poles=[-2,-2,-3,-3]' --out o2 --no-plots",
      s);
  INFO(r2.err);
  REQUIRE(r2.rc == 0);
  const CsvTable t2 = read_all(s.dir / "o2" / "trajectory.csv");
  CHECK(t2.column("t").back() == 2.0);
  // A mistyped key is an unknown-key error naming the --set.
  const Run bad =
      run_gts("simulate embedded:paper_fl_step_rho20 --set controller.rhoo=2 --out o3", s);
  CHECK(bad.rc == 2);
  CHECK(bad.err.find("controller.rhoo: unknown key 'rhoo'") != std::string::npos);
  CHECK(bad.err.find("--set controller.rhoo=2") != std::string::npos);
  CHECK_FALSE(fs::exists(s.dir / "o3"));
  const Run bad2 = run_gts("simulate embedded:paper_fl_step_rho20 --set plant.J_m=-1 --out o4", s);
  CHECK(bad2.rc == 2);
  CHECK(bad2.err.find("plant.J_m") != std::string::npos);
  CHECK_FALSE(fs::exists(s.dir / "o4"));
}

TEST_CASE("gts simulate paper_fl_step_rho20: files agree with the library", "[cli]") {
  Scratch s("paper");
  const Run r = run_gts("simulate embedded:paper_fl_step_rho20 --out out --log out/log.csv", s);
  INFO(r.err);
  REQUIRE(r.rc == 0);
  CHECK(r.err.find("gts simulate: paper_fl_step_rho20") !=
        std::string::npos);  // progress on stderr
  CHECK(r.out.empty());      // results in files
  const ProblemFile pf = load_problem("embedded:paper_fl_step_rho20");
  const SimulationResult lib = simulate(pf.sim);
  const Metrics m = compute_metrics(pf.sim, lib, pf.metrics);

  const CsvTable t = read_all(s.dir / "out" / "trajectory.csv");
  CHECK(t.header == trajectory_column_names(false));
  CHECK(t.header == std::vector<std::string>{"t", "ref", "theta_l", "omega_l", "theta_m", "omega_m",
                                             "theta", "tau"});
  REQUIRE(t.rows() == lib.traj.t.size());
  const size_t last = t.rows() - 1;
  const auto& x = lib.traj.x.back();
  CHECK(t.column("t")[last] == lib.traj.t.back());
  CHECK(t.column("t")[last] == 10.0);
  CHECK(t.column("ref")[last] == lib.traj.ref.back());
  CHECK(t.column("theta_l")[last] == x[0]);
  CHECK(t.column("omega_l")[last] == x[1]);
  CHECK(t.column("theta_m")[last] == x[2]);
  CHECK(t.column("omega_m")[last] == x[3]);
  CHECK(t.column("theta")[last] == x[2] - pf.sim.plant.N0 * x[0]);
  CHECK(t.column("tau")[last] == lib.traj.tau.back());

  const nlohmann::json j = nlohmann::json::parse(slurp(s.dir / "out" / "metrics.json"));
  CHECK(j["status"] == "ok");
  CHECK(j["problem"] == "paper_fl_step_rho20");
  CHECK(j["torque_peak"].get<double>() == m.torque_peak);
  CHECK(j["final_error"].get<double>() == m.final_error);
  CHECK(j["iae"].get<double>() == m.iae);
  CHECK(j["steady_state_error_worst"].get<double>() == *m.steady_state_error_worst);
  CHECK(j["contact_switches"].get<long>() == m.contact_switches);
  CHECK(j["overshoot"].is_null());  // y(0) = r: no step to overshoot (metrics.hpp)
  CHECK(j["rise_time"].is_null());
  CHECK(j["limit_cycle"]["detected"] == false);
  CHECK(j["limit_cycle"]["period"].is_null());
  CHECK(j["integrator"]["steps_accepted"].get<long>() == lib.stats.steps_accepted);
  CHECK(j["integrator"]["t_end"].get<double>() == 10.0);
  for (const char* k :
       {"status", "message", "final_error", "steady_state_error_worst", "theta_worst",
        "torque_peak", "overshoot", "rise_time", "settling_time", "peak_deviation", "iae",
        "contact_switches", "impact_speed_max", "limit_cycle", "integrator"})
    CHECK(j.contains(k));
  for (const char* k : {"detected", "period", "amplitude_y", "amplitude_theta", "cycles"})
    CHECK(j["limit_cycle"].contains(k));

  // The log: 1 kHz over 10 s, and (no noise, no quantisation) equal to the trajectory.
  const SensorLog log = read_log((s.dir / "out" / "log.csv").string());
  REQUIRE(log.size() == 10001);
  CHECK(log.theta_l.back() == x[0]);
  CHECK(log.tau[5000] == t.column("tau")[5000]);

  // Plots: a .gp per figure, and a PNG when gnuplot is installed.
  for (const char* name : {"output", "torque", "theta", "phase"}) {
    INFO(name);
    CHECK(fs::exists(s.dir / "out" / (std::string(name) + ".gp")));
    if (gnuplot_available()) {
      const std::string png = slurp(s.dir / "out" / (std::string(name) + ".png"));
      CHECK(png.substr(1, 3) == "PNG");
    }
  }
  CHECK(slurp(s.dir / "out" / "theta.gp").find("-0.002") != std::string::npos);  // band at -α_l
}

TEST_CASE("gts simulate: observer columns, exit 3 with partial results, no gnuplot", "[cli]") {
  Scratch s("misc");
  const Run obs = run_gts(
      "simulate embedded:paper_pd_observer_square --set simulation.t_final=2 --out obs --no-plots",
      s);
  REQUIRE(obs.rc == 0);
  const CsvTable t = read_all(s.dir / "obs" / "trajectory.csv");
  CHECK(t.header.size() == 10);
  CHECK(t.header[8] == "omega_m_hat");
  CHECK(t.header[9] == "T_dead_hat");
  CHECK_FALSE(fs::exists(s.dir / "obs" / "output.gp"));  // --no-plots

  // A step budget too small to reach t_final: status max_steps_exceeded, exit 3, partial files.
  const Run r3 = run_gts(
      "simulate embedded:paper_fl_step_rho20 --set simulation.max_steps=50 --out part --no-plots",
      s);
  INFO(r3.err);
  CHECK(r3.rc == 3);
  const nlohmann::json j = nlohmann::json::parse(slurp(s.dir / "part" / "metrics.json"));
  CHECK(j["status"] == "max_steps_exceeded");
  const double t_end = j["integrator"]["t_end"].get<double>();
  CHECK(t_end < 10.0);
  const CsvTable p = read_all(s.dir / "part" / "trajectory.csv");
  REQUIRE(p.rows() > 1);
  CHECK(p.column("t").back() <= t_end);
  CHECK(p.column("t").back() > t_end - 2e-3);  // the valid part up to where it stopped
  CHECK(r3.err.find("max_steps_exceeded") != std::string::npos);

  // Without gnuplot on the PATH: a warning, the scripts and data kept, exit 0.
  const Run ng =
      run_gts("simulate embedded:paper_fl_step_rho20 --set simulation.t_final=1 --out nogp", s,
              "/usr/bin/env PATH=/nonexistent");
  INFO(ng.err);
  CHECK(ng.rc == 0);
  CHECK(ng.err.find("gnuplot not found") != std::string::npos);
  CHECK(fs::exists(s.dir / "nogp" / "output.gp"));
  CHECK(fs::exists(s.dir / "nogp" / "trajectory.csv"));
  CHECK_FALSE(fs::exists(s.dir / "nogp" / "output.png"));
}

// The keys are in `gts simulate --help`; the top-level help (at most 40 lines,
// tests/test_cli_output.cpp) points there instead of repeating the table.
TEST_CASE("gts simulate --help documents every problem key, gts --help points there", "[cli]") {
  Scratch s("help");
  const Run top = run_gts("--help", s);
  const Run sim = run_gts("simulate --help", s);
  CHECK(top.rc == 0);
  CHECK(sim.rc == 0);
  for (const auto& k : problem_keys()) {
    const std::string p = k.path;
    const auto dot = p.find('.');
    const std::string key = dot == std::string::npos ? p : p.substr(dot + 1);
    INFO(p);
    CHECK(sim.out.find("  " + key + " ") != std::string::npos);
    CHECK(squash(sim.out).find(squash(k.meaning)) != std::string::npos);  // wrapped text
  }
  for (const char* opt : {"--set", "--out", "--log", "--no-plots"})
    CHECK(sim.out.find(opt) != std::string::npos);
  CHECK(top.out.find("gts <command> --help") != std::string::npos);
}

TEST_CASE("gts simulate without --out writes results/simulation/<name> (the default-folder scheme)",
          "[cli]") {
  Scratch s("default_out");
  const Run r =
      run_gts("simulate embedded:paper_fl_step_rho20 --set simulation.t_final=1 --no-plots", s);
  INFO(r.err);
  REQUIRE(r.rc == 0);
  // The folder of the problem's name under the results/ area of the command, and no other.
  CHECK(std::filesystem::exists(s.dir / "results" / "simulation" / "paper_fl_step_rho20" /
                                "trajectory.csv"));
  CHECK(!std::filesystem::exists(s.dir / "results" / "simulate"));
}
