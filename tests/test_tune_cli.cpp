// `gts tune` through the real binary (GTS_CLI): a short tune writes design.yaml and
// report.json whose every metric `gts simulate design.yaml` reproduces (and whose rest
// conditions `gts verify --design design.yaml` reproduces); bad input exits 2
// with a message naming the key and writes nothing; an infeasible spec exits 3 with status
// infeasible and the least-violating design.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/file_formats.hpp"
#include "support/tune_support.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Run {
  int rc = -1;
  std::string err;
};

Run run(const std::string& args, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const std::string cmd =
      std::string(GTS_CLI) + " " + args + " 2> '" + err.string() + "' > /dev/null";
  const int st = std::system(cmd.c_str());
  Run r;
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

std::string sets(const std::vector<std::string>& extra = {}) {
  std::string s;
  auto o = gts::test::short_paper_overrides();
  o.insert(o.end(), extra.begin(), extra.end());
  for (const auto& a : o) s += " --set '" + a + "'";
  return s;
}

struct Scratch {
  fs::path dir;
  explicit Scratch(const std::string& tag)
      : dir(fs::temp_directory_path() /
            ("gts_tune_cli_" + tag + "_" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

// gts simulate of the tune's design.yaml reproduces every metric of its report.json: the
// trajectory metrics to 1e-9, the rest and contact rates (gts simulate's own analysis,
// analysis/rest_stability.hpp, on its own θ grid) to 1e-6 relative or 1e-9 1/s.
void check_design_reruns(const fs::path& out, const json& rep, const fs::path& dir) {
  const Run sim = run("simulate '" + (out / "design.yaml").string() + "' --no-plots --out '" +
                          (dir / "sim").string() + "'",
                      dir);
  INFO(sim.err);
  REQUIRE(sim.rc == 0);
  const json m = read_json(dir / "sim" / "metrics.json");
  const json& t = rep["tuned"]["scenarios"][0]["metrics"];
  for (const char* k : {"steady_state_error_worst", "final_error", "torque_peak", "settling_time",
                        "iae", "contact_switches", "peak_deviation"}) {
    INFO(k);
    CHECK(m[k].get<double>() == Approx(t[k].get<double>()).epsilon(1e-9));
  }
  CHECK(m["steady_state_error_worst"].get<double>() ==
        Approx(rep["objective"].get<double>()).epsilon(1e-9));
  for (const char* k : {"rest_decay_rate", "contact_decay_rate"}) {
    INFO(k);
    CHECK(m[k].get<double>() == Approx(t[k].get<double>()).epsilon(1e-6).margin(1e-9));
  }
  CHECK(m["torque_peak"].get<double>() ==
        Approx(rep["metrics"]["torque_peak"].get<double>()).epsilon(1e-9));
}

}  // namespace

TEST_CASE("gts tune: gts simulate of design.yaml confirms every reported metric", "[tune][cli]") {
  Scratch s("ok");
  const fs::path out = s.dir / "out";
  const Run r =
      run("tune embedded:tune_paper_margins" + sets() + " --no-plots --out '" + out.string() + "'",
          s.dir);
  INFO(r.err);
  REQUIRE(r.rc == 0);
  CHECK(r.err.find("global it 1,") != std::string::npos);  // progress lines on stderr
  const json rep = read_json(out / "report.json");
  CHECK(rep["status"] == "ok");
  for (const char* k : {"objective", "metrics", "constraints", "solver", "iterations",
                        "evaluations", "wall_time", "seed", "design", "baseline", "rest_check"})
    CHECK(rep.contains(k));
  CHECK(rep["seed"] == 1);
  for (const auto& c : rep["constraints"]) CHECK(c["met"] == true);
  CHECK(gts::test::check_file_formats(out) >= 3);  // tuned.csv, baseline.csv, report.json
  check_design_reruns(out, rep, s.dir);
  const json& t = rep["tuned"]["scenarios"][0]["metrics"];
  // gts verify reads the same design.yaml (simulation: and metrics: blocks included); its
  // claim 8.6 gives the rest conditions of the tune's report.
  const Run ver = run("verify --design '" + (out / "design.yaml").string() +
                          "' --scenarios 2 --no-plots --out '" + (s.dir / "verify").string() + "'",
                      s.dir);
  INFO(ver.err);
  REQUIRE(ver.rc == 0);
  const json vj = read_json(s.dir / "verify" / "verification.json");
  bool found = false;
  for (const auto& c : vj["claims"])
    if (c["id"] == "8.6") {
      found = true;
      for (const char* k : {"rest_decay_rate", "contact_decay_rate"}) {
        INFO(k);
        CHECK(c["numbers"][k].get<double>() == Approx(t[k].get<double>()).epsilon(1e-6));
      }
    }
  CHECK(found);
}

// |ref - theta_l| of every row of a trajectory.csv, with its times.
struct ErrorSeries {
  std::vector<double> t, e;
};
ErrorSeries error_series(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  ErrorSeries s;
  int it = -1, ir = -1, iy = -1;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    if (it < 0) {
      for (size_t i = 0; i < f.size(); ++i) {
        if (f[i] == "t") it = int(i);
        if (f[i] == "ref") ir = int(i);
        if (f[i] == "theta_l") iy = int(i);
      }
      REQUIRE(it >= 0);
      REQUIRE(ir >= 0);
      REQUIRE(iy >= 0);
      continue;
    }
    s.t.push_back(std::stod(f[size_t(it)]));
    s.e.push_back(std::abs(std::stod(f[size_t(ir)]) - std::stod(f[size_t(iy)])));
  }
  return s;
}

TEST_CASE(
    "gts tune on tune_paper as shipped: no worse than the paper's design from any start, at every "
    "t in [4, 100] s",
    "[tune][cli][acceptance]") {
  // The acceptance through the binary: the default problem and solver, then every
  // start re-simulated by gts simulate (its scenarios/<start>.yaml) with the tuned design and
  // with the paper's (poles -3 x4, rho = 20), on the hard plant, 1 ms output grid.
  Scratch s("accept");
  const fs::path out = s.dir / "out";
  const Run r = run("tune --no-plots --out '" + out.string() + "'", s.dir);
  INFO(r.err);
  REQUIRE(r.rc == 0);
  const json rep = read_json(out / "report.json");
  CHECK(rep["status"] == "ok");
  for (const auto& c : rep["constraints"]) CHECK(c["met"] == true);
  REQUIRE(rep["tuned"]["scenarios"].size() == 8);
  const std::string paper =
      " --set controller.rho=20 --set 'controller.poles=[-3, -3, -3, -3]' "
      "--set controller.k=~ --set controller.k_g=~";
  std::vector<double> t;
  std::vector<double> env_tuned, env_paper;  // worst case over the starts at each row
  double window_max = 0.0;
  for (const auto& sc : rep["tuned"]["scenarios"]) {
    const std::string name = sc["name"].get<std::string>();
    INFO("start " << name);
    const fs::path yaml = out / "scenarios" / (name + ".yaml");
    REQUIRE(fs::exists(yaml));
    for (int k = 0; k < 2; ++k) {
      const fs::path o = s.dir / (name + (k ? "_paper" : "_tuned"));
      const Run sim = run("simulate '" + yaml.string() + "'" + (k ? paper : std::string()) +
                              " --no-plots --out '" + o.string() + "'",
                          s.dir);
      INFO(sim.err);
      REQUIRE(sim.rc == 0);
      const ErrorSeries es = error_series(o / "trajectory.csv");
      if (t.empty()) {
        t = es.t;
        env_tuned.assign(t.size(), 0.0);
        env_paper.assign(t.size(), 0.0);
      }
      REQUIRE(es.t.size() == t.size());
      std::vector<double>& env = k ? env_paper : env_tuned;
      for (size_t i = 0; i < t.size(); ++i) env[i] = std::max(env[i], es.e[i]);
      if (k == 0) {
        // gts simulate reproduces the tune's metrics of this start (the window exactly).
        const json m = read_json(o / "metrics.json");
        const json& tm = sc["metrics"];
        for (const char* key : {"torque_peak", "settling_time", "final_error", "iae"}) {
          INFO(key);
          if (tm[key].is_null())
            CHECK(m[key].is_null());
          else
            CHECK(m[key].get<double>() ==
                  Approx(tm[key].get<double>()).epsilon(1e-9).margin(1e-15));
        }
        REQUIRE(m["window_error"].size() == 1);
        CHECK(m["window_error"][0]["value"].get<double>() ==
              Approx(tm["window_error"][0]["value"].get<double>()).epsilon(1e-9).margin(1e-15));
        window_max = std::max(window_max, m["window_error"][0]["value"].get<double>());
      }
    }
  }
  // The objective is the worst window error over the starts.
  CHECK(rep["objective"].get<double>() == Approx(window_max).epsilon(1e-9));
  // At every output time in [4, 100] s the tuned design's worst case over the starts is no
  // larger than the paper design's.
  size_t rows = 0, worse = 0;
  double worst_ratio = 0.0, t_worst = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 4.0 - 1e-12 || t[i] > 100.0 + 1e-12) continue;
    ++rows;
    const double ratio = env_tuned[i] / std::max(env_paper[i], 1e-300);
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      t_worst = t[i];
    }
    if (env_tuned[i] > env_paper[i]) ++worse;
  }
  INFO("largest ratio tuned/paper " << worst_ratio << " at t = " << t_worst << " s, over " << rows
                                    << " rows");
  CHECK(rows == 96001);
  CHECK(worse == 0);
  // The tuned design's worst window error is below the paper design's on the same set.
  CHECK(rep["objective"].get<double>() < rep["baseline"]["objective"].get<double>());
}

TEST_CASE("gts tune: bad input exits 2, names the key, writes nothing", "[tune][cli]") {
  Scratch s("bad");
  const fs::path out = s.dir / "out";
  struct Case {
    std::string args, needle;
  };
  const std::vector<Case> cases = {
      {sets({"constraints.torque_peak={maxx: 0.1}"}),
       "constraints.torque_peak.maxx: unknown key 'maxx'"},
      {sets({"objective={settle: 1}"}), "unknown metric 'settle'"},
      {sets({"design.poles=[{type: real, multiplicity: 3, rate: [1, 5]}]"}), "exactly 4"},
      {sets({"solver.global_algorithm=GN_NOPE"}), "unknown NLopt algorithm"},
      {sets({"plant.k_l=-1"}), "plant.k_l"},
      {sets({"contact_stiffness=[0.5, 0.1]"}),
       "contact_stiffness: expected [lo, hi] with 0 < lo < hi"},
      {sets({"constraints.contact_decay_rate={max: 0.1}"}), "only a lower limit (min) makes sense"},
      {sets() + " --solver cplex", "--solver cplex"},
      {sets({"solver.polish_algorithm=LN_COBYLA"}), "solver.polish_algorithm = 'LN_COBYLA'"},
      {sets({"solver.band_margin=0.7"}), "solver.band_margin"},
      {sets({"initial_states=[{generate: spiral}]"}), "expected gap_edges or perturb"},
      {sets({"initial_states=[{name: a, theta_l: 1}]"}),
       "missing required key 'omega_l' of start 'a'"},
      {sets({"constraints.overshoot={vs_baseline: 1.1, starts: [nope]}",
             "solver.polish_algorithm=none"}),
       "no initial state named 'nope'"},
      {sets({"objective={window_error: 1}"}),
       "use solver nlopt with a derivative-free local_algorithm"},
      {sets({"window=[5, 2]"}), "window: expected [t_a, t_b]"},
      {sets({"constraints.torque_peak=[]"}), "expected a non-empty list of limits"},
  };
  for (const auto& c : cases) {
    const Run r = run(
        "tune embedded:tune_paper_equilibrium" + c.args + " --out '" + out.string() + "'", s.dir);
    INFO(c.args << "\n" << r.err);
    CHECK(r.rc == 2);
    CHECK(r.err.find(c.needle) != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("gts tune: an infeasible spec exits 3 with the least-violating design", "[tune][cli]") {
  Scratch s("infeasible");
  const fs::path out = s.dir / "out";
  const Run r =
      run("tune embedded:tune_paper_margins" + sets({"constraints.torque_peak={max: 0.02}"}) +
              " --no-plots --out '" + out.string() + "'",
          s.dir);
  INFO(r.err);
  CHECK(r.rc == 3);
  const json rep = read_json(out / "report.json");
  CHECK(rep["status"] == "infeasible");
  CHECK(rep["tuned"]["feasible"] == false);
  CHECK(fs::exists(out / "design.yaml"));
  bool torque_violated = false;
  for (const auto& c : rep["constraints"])
    if (c["metric"] == "torque_peak")
      torque_violated = c["met"] == false && c["margin"].get<double>() < 0;
  CHECK(torque_violated);
}

TEST_CASE("gts tune: SIGINT stops the run and keeps the best design so far", "[tune][cli]") {
  Scratch s("sigint");
  const fs::path out = s.dir / "out";
  // The full paper tune takes seconds; interrupt it after 1 s (timeout sends SIGINT and
  // passes the exit status through).
  const std::string cmd = "timeout --preserve-status -s INT 1 " + std::string(GTS_CLI) +
                          " tune --no-plots --out '" + out.string() + "' 2> /dev/null";
  const int st = std::system(cmd.c_str());
  const int rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  CHECK(rc == 3);
  const json rep = read_json(out / "report.json");
  CHECK(rep["status"] == "interrupted");
  CHECK(rep["evaluations"].get<long>() > 0);
  CHECK(fs::exists(out / "design.yaml"));
}
