#include "cli/job_runner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "model/errors.hpp"

extern char** environ;

namespace gts::cli {

namespace fs = std::filesystem;

namespace {

std::string self_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("batch: cannot find this gts binary (/proc/self/exe)");
  return p.string();
}

struct Running {
  size_t slot = 0;  // into the outcomes
  pid_t pid = -1;
  std::chrono::steady_clock::time_point start;
  fs::file_time_type started;  // on the file clock (is a report this job's?)
};

// Starts one job; returns its pid.
pid_t spawn_job(const std::string& exe, const BatchManifest& m, const BatchJob& j,
                const std::string& out) {
  std::vector<std::string> words{"gts", j.command};
  words.insert(words.end(), j.args.begin(), j.args.end());
  words.push_back("--out");
  words.push_back((fs::path(out) / j.name).string());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const std::string log = (fs::path(out) / "logs" / (j.name + ".log")).string();
  const std::string cwd = fs::absolute(m.folder).string();
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0)
    throw std::runtime_error("batch: cannot start job " + j.name + ": " + std::strerror(rc));
  return pid;
}

}  // namespace

std::string job_report_status(const std::string& folder, fs::file_time_type since) {
  for (const char* f : {"report.json", "verification.json", "metrics.json"}) {
    const fs::path path = fs::path(folder) / f;
    std::error_code ec;
    const auto written = fs::last_write_time(path, ec);
    if (ec || written < since) continue;  // none, or an earlier run's (this one wrote nothing)
    std::ifstream in(path);
    if (!in) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(in);
      if (j.contains("status") && j["status"].is_string()) return j["status"].get<std::string>();
    } catch (const nlohmann::json::exception&) {
      return "unreadable " + std::string(f);
    }
  }
  return "";
}

std::vector<JobOutcome> run_jobs(const BatchManifest& m, const std::vector<size_t>& indices,
                                 const JobRunOptions& o) {
  const std::string exe = self_executable();
  std::vector<JobOutcome> outcomes(indices.size());
  for (size_t k = 0; k < indices.size(); ++k) {
    outcomes[k].index = indices[k];
    outcomes[k].rank = o.rank;
    outcomes[k].status = "not run";
  }
  std::vector<Running> running;
  size_t next = 0;
  bool signalled = false;
  auto interrupted = [&] { return o.interrupt && o.interrupt->load(); };
  while (next < indices.size() || !running.empty()) {
    while (!interrupted() && next < indices.size() && int(running.size()) < o.workers) {
      const BatchJob& j = m.jobs[indices[next]];
      const auto started = fs::file_time_type::clock::now();
      running.push_back(
          {next, spawn_job(exe, m, j, o.out), std::chrono::steady_clock::now(), started});
      ++next;
    }
    if (interrupted() && !signalled) {  // e.g. SIGTERM to the batch alone: pass it on
      for (const auto& r : running) ::kill(r.pid, SIGINT);
      signalled = true;
    }
    if (interrupted() && running.empty()) break;
    bool reaped = false;
    for (size_t r = 0; r < running.size(); ++r) {
      int st = 0;
      const pid_t w = ::waitpid(running[r].pid, &st, WNOHANG);
      if (w == 0) continue;
      JobOutcome& jo = outcomes[running[r].slot];
      jo.wall_time =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - running[r].start)
              .count();
      jo.exit_code = w < 0             ? 4
                     : WIFEXITED(st)   ? WEXITSTATUS(st)
                     : WIFSIGNALED(st) ? 128 + WTERMSIG(st)
                                       : 4;
      const BatchJob& j = m.jobs[jo.index];
      const std::string s =
          job_report_status((fs::path(o.out) / j.name).string(), running[r].started);
      jo.status = !s.empty() ? s : "exit " + std::to_string(jo.exit_code);
      if (o.finished) o.finished(jo, j);
      running.erase(running.begin() + long(r));
      --r;
      reaped = true;
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return outcomes;
}

}  // namespace gts::cli
