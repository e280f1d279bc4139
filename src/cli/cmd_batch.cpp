// `gts batch MANIFEST.yaml`: runs a manifest's jobs (io/batch_manifest.hpp) — one folder per
// job under the batch's out folder, its log in logs/, and summary.csv (one row per job: exit
// code, status, wall time, rank). Serially, with --workers N jobs at once, or under
// `mpirun -np N gts batch` with the jobs dealt over the ranks (job i to rank i mod N). Each
// job is a child process of this binary (cli/job_runner.hpp), so its results are those of
// the same command line run alone, whatever the workers and ranks.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <sstream>
#include <thread>

#include "cli/batch_ranks.hpp"
#include "cli/command.hpp"
#include "cli/interrupt.hpp"
#include "cli/job_runner.hpp"
#include "cli/progress.hpp"
#include "io/batch_manifest.hpp"
#include "io/files.hpp"
#include "io/number_format.hpp"
#include "model/errors.hpp"

namespace gts::cli {
namespace {

namespace fs = std::filesystem;

struct BatchArgs {
  std::string manifest;
  std::string out;
  int workers = 0;  // 0: the default (hardware threads; 1 per rank under MPI)
};

// One outcome as a line for the gather: index, exit code, wall time, rank, status.
std::string outcome_line(const JobOutcome& o) {
  return std::to_string(o.index) + "\t" + std::to_string(o.exit_code) + "\t" +
         format_shortest(o.wall_time) + "\t" + std::to_string(o.rank) + "\t" + o.status + "\n";
}

std::vector<JobOutcome> parse_outcomes(const std::vector<std::string>& chunks) {
  std::vector<JobOutcome> all;
  for (const auto& c : chunks) {
    std::istringstream in(c);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream f(line);
      JobOutcome o;
      std::string idx, rc, wall, rank;
      std::getline(f, idx, '\t');
      std::getline(f, rc, '\t');
      std::getline(f, wall, '\t');
      std::getline(f, rank, '\t');
      std::getline(f, o.status);
      o.index = std::stoul(idx);
      o.exit_code = std::stoi(rc);
      o.wall_time = std::stod(wall);
      o.rank = std::stoi(rank);
      all.push_back(o);
    }
  }
  std::sort(all.begin(), all.end(),
            [](const JobOutcome& a, const JobOutcome& b) { return a.index < b.index; });
  return all;
}

// summary.csv: one row per job of the manifest, in its order.
std::string summary_csv(const BatchManifest& m, const std::vector<JobOutcome>& all) {
  std::ostringstream os;
  os << "# gts batch " << m.name << " (" << m.source << "): one row per job; exit_code as in "
     << "gts --help (-1: not run); status from the job's report\n";
  os << "# units: 1,-,-,1,-,s,1\n";
  os << "job,name,command,exit_code,status,wall_time,rank\n";
  for (const auto& o : all) {
    const BatchJob& j = m.jobs[o.index];
    os << o.index << "," << j.name << "," << j.command << "," << o.exit_code << "," << o.status
       << "," << format_shortest(o.wall_time) << "," << o.rank << "\n";
  }
  return os.str();
}

int run_batch(const BatchArgs& a) {
  const BatchManifest m = load_batch_manifest(a.manifest);  // exit 2 before anything else
  if (a.workers < 0 || a.workers > 256)
    throw InputError("--workers " + std::to_string(a.workers) +
                     ": must be in [1, 256] (0 or none: the default)");
  BatchRanks ranks;
  const fs::path out = fs::absolute(a.out.empty() ? fs::path(m.folder) / m.out : fs::path(a.out));
  std::error_code ec;
  fs::create_directories(out / "logs", ec);
  if (!fs::is_directory(out / "logs"))
    throw InputError("--out " + out.string() + ": cannot create the folder (" + ec.message() + ")");
  const int hw = int(std::max(1u, std::thread::hardware_concurrency()));
  JobRunOptions o;
  o.out = out.string();
  o.workers = a.workers > 0 ? a.workers : (ranks.size() > 1 ? 1 : hw);
  o.rank = ranks.rank();
  std::vector<size_t> mine;
  for (size_t i = size_t(ranks.rank()); i < m.jobs.size(); i += size_t(ranks.size()))
    mine.push_back(i);
  ProgressLog log;
  const std::string who =
      ranks.size() > 1 ? "batch rank " + std::to_string(ranks.rank()) + ": " : "batch: ";
  if (ranks.rank() == 0)
    log.note("gts batch: " + m.name + ": " + std::to_string(m.jobs.size()) + " job(s) on " +
             std::to_string(ranks.size()) + " rank(s) × " + std::to_string(o.workers) +
             " worker(s) (Ctrl-C stops; running jobs keep what they have)");
  size_t done = 0, failed = 0;
  o.finished = [&](const JobOutcome& jo, const BatchJob& j) {
    ++done;
    if (jo.exit_code != 0) {
      ++failed;
      log.note(who + j.name + " (" + j.command + "): exit " + std::to_string(jo.exit_code) + ", " +
               jo.status + "; see " + (out / "logs" / (j.name + ".log")).string());
    }
    std::ostringstream os;
    os << who << done << "/" << mine.size() << " job(s) done, " << failed << " failed; last "
       << j.name << " " << std::fixed << std::setprecision(1) << jo.wall_time << " s";
    log.update(os.str());
  };
  InterruptScope interrupt;
  o.interrupt = InterruptScope::flag();
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<JobOutcome> own = run_jobs(m, mine, o);
  std::string lines;
  for (const auto& jo : own) lines += outcome_line(jo);
  const std::vector<std::string> chunks = ranks.gather(lines);
  const double wall =
      ranks.max(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  log.clear();
  if (ranks.rank() != 0) return 0;  // rank 0 reports for all
  const std::vector<JobOutcome> all = parse_outcomes(chunks);
  write_file_atomic((out / "summary.csv").string(), summary_csv(m, all));
  size_t ok = 0, not_run = 0;
  for (const auto& jo : all) ok += jo.exit_code == 0, not_run += jo.exit_code == -1;
  std::ostringstream s;
  s << "gts batch: " << m.name << ": " << ok << " of " << all.size() << " job(s) ok";
  if (not_run) s << ", " << not_run << " not run (interrupted)";
  s << ", " << std::fixed << std::setprecision(1) << wall << " s on " << ranks.size()
    << " rank(s); wrote " << out.string() << "/{summary.csv,<job>/,logs/}";
  log.summary(s.str());
  return ok == all.size() ? 0 : 3;
}

const RegisterCommand kBatch{Command{
    "batch", "Run a manifest of jobs (a fleet's logs, many designs): serial, threads or MPI",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<BatchArgs>();
      sub.add_option("manifest", a->manifest, "batch manifest (YAML)")->required();
      sub.add_option("--out", a->out,
                     "the batch's folder (default: the manifest's out:, else "
                     "results/batch/<name>, relative to the manifest)");
      sub.add_option("--workers", a->workers,
                     "jobs run at once per rank (default: the hardware threads; 1 under MPI)");
      sub.footer(
          "Manifest:\n"
          "  name: fleet                 # optional (the file's stem)\n"
          "  out: results/batch/fleet    # optional, relative to the manifest's folder\n"
          "  defaults: {identify: [--plant, known.yaml, --no-plots]}  # args per command\n"
          "  jobs:\n"
          "    - {name: axis_01, command: identify, args: [--log, logs/axis_01.csv]}\n"
          "Each job runs `gts <command> <defaults> <args> --out <out>/<name>` from the\n"
          "manifest's folder (commands: identify, reproduce, simulate, tune, verify), its\n"
          "output in <out>/logs/<name>.log; <out>/summary.csv has one row per job. Under\n"
          "`mpirun -np N gts batch M.yaml` job i runs on rank i mod N, with the same results.\n"
          "Exit codes (gts --help): 2 a bad manifest (nothing run), 3 some job did not exit 0.");
      return [a]() { return run_batch(*a); };
    }}};

}  // namespace
}  // namespace gts::cli
