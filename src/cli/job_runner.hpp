#pragma once
// The jobs of one `gts batch` rank as child processes of this same binary: each job is
// `gts <command> <args...> --out <out>/<name>` run from the manifest's folder, its stdout and
// stderr in <out>/logs/<name>.log. A process per job, not a thread: a job is exactly what
// the command line would do (its own signal handling, output folder and exit code), a job
// that crashes takes only itself down, and NLopt's random generator — global to a process —
// is never shared, so a job's results do not depend on what runs beside it.
#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "io/batch_manifest.hpp"

namespace gts::cli {

struct JobOutcome {
  size_t index = 0;      // in the manifest
  int exit_code = -1;    // the job's exit code (the table of gts --help); -1 not run
  std::string status;    // the "status" of its report (report.json, verification.json,
                         // metrics.json), or "exit N" when it wrote none
  double wall_time = 0;  // [s]
  int rank = 0;          // the MPI rank that ran it
};

struct JobRunOptions {
  std::string out;  // the batch's folder (absolute)
  int workers = 1;  // jobs running at once
  int rank = 0;
  const std::atomic<bool>* interrupt = nullptr;  // raised: no new job; running ones get SIGINT
  std::function<void(const JobOutcome&, const BatchJob&)> finished;  // progress
};

// Runs m.jobs[i] for every i in `indices`, at most o.workers at a time; returns their
// outcomes in the order of `indices`. Jobs not started because of an interrupt keep
// exit_code -1 and status "not run".
std::vector<JobOutcome> run_jobs(const BatchManifest& m, const std::vector<size_t>& indices,
                                 const JobRunOptions& o);

// The "status" field of the report a command wrote into `folder` at or after `since` (a
// report from an earlier run does not count), or "".
std::string job_report_status(const std::string& folder,
                              std::filesystem::file_time_type since = {});

}  // namespace gts::cli
