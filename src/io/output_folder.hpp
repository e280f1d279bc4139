#pragma once
// A command's output folder, written as one unit (no folder mixes the files of two runs).
//
// Files are written into a staging folder DIR/.gts-staging-<run id>/. commit() then
//   1. writes the journal DIR/.gts-commit (atomically): the run id and the staged files;
//   2. renames each staged file into DIR (rename(2) replaces one file atomically);
//   3. removes the files of the previous run (listed in DIR/.gts-run) that this run did not
//      write, so no stale plot or Pareto point of an earlier run stays beside the new ones;
//   4. writes DIR/.gts-run (this run's id, command and files), removes staging and journal.
// A kill during 2–4 leaves the journal: the next OutputFolder on DIR rolls that commit
// forward first (the staged files were complete before the journal was written). So after
// the next run on DIR no folder mixes two runs' files, and no staging folder or *.tmp.<pid>
// file of a dead process is left. Entries gts did not write — a README beside the results,
// other runs' subfolders — are never touched. Every JSON report carries the run id
// (io/report.hpp), so even a reader between a kill and the next run can tell files apart.
#include <string>
#include <vector>

namespace gts {

// This process's run id, e.g. "20261218T031502Z-4711-9f3a2c1b" (UTC time, pid, random).
const std::string& run_id();

class OutputFolder {
 public:
  // `option` names the folder in messages ("--out"). Checks, before anything is computed,
  // that `dir` is a folder or can be created as one and is writable (InputError naming it);
  // then recovers `dir` from an interrupted earlier commit and removes dead runs' leftovers.
  // Creates nothing when `dir` does not exist yet.
  OutputFolder(std::string dir, std::string command, std::string option = "--out");
  ~OutputFolder();  // an uncommitted staging folder is removed: exit 2 writes nothing
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& dir() const { return dir_; }  // the final folder, for messages
  // The folder to write into (created with `dir` on the first call).
  const std::string& staging();
  // Moves the staged files into `dir` (see above). Throws InputError when a rename fails.
  void commit();
  bool committed() const { return committed_; }

 private:
  std::string dir_, command_, option_, staging_;
  bool committed_ = false;
};

// Rolls an interrupted commit in `dir` forward and removes staging folders and *.tmp.<pid>
// files of processes that are no longer running (OutputFolder's constructor calls it).
void recover_output_folder(const std::string& dir);

}  // namespace gts
