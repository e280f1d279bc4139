// kill -9 at random points of simulate, tune and identify runs (50 in all) on reused output
// folders (io/output_folder.hpp). After a kill, a folder without a commit journal holds one
// run's files (every JSON report's run_id is its .gts-run record's); after the next run no
// folder mixes runs and no staging folder, journal or *.tmp.<pid> file is left.
// GTS_FAULT_DELAY_MS slows each rename of a commit so that kills also land inside commits.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "support/cli_run.hpp"

using namespace gts::test;
namespace fs = std::filesystem;

namespace {

// Starts `gts args` in `dir` (output discarded) and returns its pid.
pid_t spawn_gts(const fs::path& dir, const std::vector<std::string>& args) {
  std::fflush(nullptr);  // the child must not flush the test's buffered output again
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) _exit(127);
    ::setenv("GTS_FAULT_DELAY_MS", "15", 1);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    std::vector<char*> argv{const_cast<char*>(GTS_CLI)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(GTS_CLI, argv.data());
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int st = 0;
  ::waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -WTERMSIG(st);
}

struct FolderState {
  bool journal = false;
  std::string manifest_id;
  std::vector<std::string> listed, leftovers;  // .gts-run files; staging / *.tmp.* entries
  std::set<std::string> report_ids;            // run_id of every JSON file
};

FolderState inspect(const fs::path& dir) {
  FolderState s;
  if (!fs::exists(dir)) return s;
  s.journal = fs::exists(dir / ".gts-commit");
  if (fs::exists(dir / ".gts-run")) {
    std::istringstream in(slurp(dir / ".gts-run"));
    std::string cmd;
    std::getline(in, s.manifest_id);
    std::getline(in, cmd);
    for (std::string l; std::getline(in, l);)
      if (!l.empty()) s.listed.push_back(l);
  }
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::end(it); ++it) {
    const std::string name = it->path().filename().string();
    if (name.rfind(".gts-staging-", 0) == 0 || name.find(".tmp.") != std::string::npos) {
      s.leftovers.push_back(name);
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (it->path().extension() == ".json") {
      const auto j = nlohmann::json::parse(slurp(it->path()), nullptr, false);
      s.report_ids.insert(j.is_object() && j.contains("run_id") ? j["run_id"].get<std::string>()
                                                                : std::string("(none)"));
    }
  }
  return s;
}

// One run's files: every report of the manifest's run, every listed file present.
void check_one_run(const fs::path& dir, const FolderState& s) {
  INFO(dir);
  if (!fs::exists(dir / ".gts-run")) {  // killed before any commit finished
    CHECK(s.report_ids.empty());
    return;
  }
  CHECK(s.report_ids == std::set<std::string>{s.manifest_id});
  for (const auto& f : s.listed) CHECK(fs::exists(dir / f));
}

}  // namespace

TEST_CASE(
    "kill -9 during simulate, tune and identify: no mixed folder, no orphan after the "
    "next run",
    "[cli][fault]") {
  ScratchDir s("kill");
  REQUIRE(run_cli("simulate embedded:paper_fl_step_rho20 --set simulation.t_final=2 --log log.csv "
                  "--out base --no-plots",
                  s)
              .rc == 0);
  fs::copy_file(fs::path(GTS_SOURCE_DIR) / "problems/paper_fl_step_rho20.yaml",
                s.dir / "plant.yaml");
  const std::vector<std::vector<std::string>> commands = {
      {"simulate", "embedded:paper_fl_step_rho20", "--out", "sim"},
      {"tune", "--set", "simulation.t_final=12", "--set", "window=[4,12]", "--set",
       "solver.global_max_evals=0", "--set", "solver.local_max_evals=6", "--out", "tune"},
      {"identify", "--log", "log.csv", "--plant", "plant.yaml", "--free", "k_l,k_r", "--out",
       "id"}};
  // Each command's clean duration (also the first run on its folder).
  std::vector<double> duration;
  for (const auto& c : commands) {
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = wait_exit(spawn_gts(s.dir, c));
    REQUIRE((rc == 0 || rc == 3));  // 3: the tiny tune budget ends not converged
    duration.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::mt19937 rng(11);
  int kills = 0, mid_commit = 0;
  for (int i = 0; i < 50; ++i) {
    const size_t k = size_t(i) % commands.size();
    const fs::path dir = s.dir / commands[k].back();
    const pid_t pid = spawn_gts(s.dir, commands[k]);
    std::uniform_real_distribution<double> when(0.0, 1.1 * duration[k]);
    std::this_thread::sleep_for(std::chrono::duration<double>(when(rng)));
    if (::kill(pid, SIGKILL) == 0) ++kills;
    wait_exit(pid);
    const FolderState after_kill = inspect(dir);
    if (after_kill.journal)
      ++mid_commit;
    else
      check_one_run(dir, after_kill);
    // The next run recovers the folder and commits cleanly.
    const int rc = wait_exit(spawn_gts(s.dir, commands[k]));
    REQUIRE((rc == 0 || rc == 3));
    const FolderState next = inspect(dir);
    INFO("kill " << i << " of " << commands[k][0]);
    CHECK_FALSE(next.journal);
    CHECK(next.leftovers.empty());
    check_one_run(dir, next);
  }
  CHECK(kills >= 40);  // most kills hit a live process (the rest came after it ended)
  WARN(kills << " kills, " << mid_commit << " inside a commit");
}
