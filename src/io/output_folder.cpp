#include "io/output_folder.hpp"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <random>
#include <sstream>
#include <thread>

#include "io/files.hpp"
#include "model/errors.hpp"

namespace gts {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStagingPrefix = ".gts-staging-";
constexpr const char* kJournal = ".gts-commit";
constexpr const char* kManifest = ".gts-run";

// The pid inside a run id "<time>-<pid>-<random>", or 0.
long pid_of_run(const std::string& id) {
  const auto a = id.find('-'), b = id.rfind('-');
  if (a == std::string::npos || b <= a) return 0;
  try {
    return std::stol(id.substr(a + 1, b - a - 1));
  } catch (...) {
    return 0;
  }
}

bool process_alive(long pid) {
  if (pid <= 0) return false;
  return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}

// Journal and manifest: line 1 the run id, line 2 the command, then one relative path per
// line. Plain text: readable by a human, by `cat`, and with no parser that could fail.
struct FileList {
  std::string run_id, command;
  std::vector<std::string> files;
};

std::string format_list(const FileList& l) {
  std::string s = l.run_id + "\n" + l.command + "\n";
  for (const auto& f : l.files) s += f + "\n";
  return s;
}

bool read_list(const fs::path& p, FileList& l) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return false;
  std::istringstream in(read_text_file(p.string(), "output-folder record"));
  std::getline(in, l.run_id);
  std::getline(in, l.command);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) l.files.push_back(line);
  return !l.run_id.empty();
}

// Every regular file under `root`, relative to it, sorted.
std::vector<std::string> files_under(const fs::path& root) {
  std::vector<std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::end(it);
       it.increment(ec))
    if (it->is_regular_file(ec)) out.push_back(fs::relative(it->path(), root, ec).string());
  std::sort(out.begin(), out.end());
  return out;
}

void rename_or_throw(const fs::path& from, const fs::path& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0)
    throw InputError(to.string() + ": cannot move the result into place (" + std::strerror(errno) +
                     ")");
}

// Fault injection for the kill -9 test (tests/test_output_folder_kill.cpp): with
// GTS_FAULT_DELAY_MS=N set, each rename of a commit waits N ms, so that random kills land
// inside commits. Unset (always, outside that test) it costs one getenv per commit.
void fault_delay() {
  static const long ms = [] {
    const char* v = std::getenv("GTS_FAULT_DELAY_MS");
    return v ? std::strtol(v, nullptr, 10) : 0L;
  }();
  if (ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

// Steps 2–4 of the commit (output_folder.hpp), idempotent: a file already moved is skipped.
void roll_forward(const fs::path& dir, const FileList& journal) {
  const fs::path staging = dir / (kStagingPrefix + journal.run_id);
  std::error_code ec;
  for (const auto& f : journal.files) {
    fault_delay();
    const fs::path from = staging / f, to = dir / f;
    if (!fs::exists(from, ec)) continue;  // moved before the kill
    fs::create_directories(to.parent_path(), ec);
    if (fs::is_directory(to, ec))  // never delete a folder that is in the way
      throw InputError(to.string() + ": is a folder; gts writes a file of that name here");
    rename_or_throw(from, to);
  }
  FileList previous;
  // (After a kill past step 4's manifest write the manifest is this journal's: nothing goes.)
  if (read_list(dir / kManifest, previous))
    for (const auto& f : previous.files)
      if (std::find(journal.files.begin(), journal.files.end(), f) == journal.files.end()) {
        fs::remove(dir / f, ec);
        // Folders the previous run created and left empty (e.g. pareto/) go too.
        for (fs::path p = (dir / f).parent_path(); p != dir && fs::is_empty(p, ec);
             p = p.parent_path())
          fs::remove(p, ec);
      }
  write_file_atomic((dir / kManifest).string(), format_list(journal));
  fs::remove_all(staging, ec);
  fs::remove(dir / kJournal, ec);
}

}  // namespace

const std::string& run_id() {
  static const std::string id = [] {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
    std::random_device rd;
    char rnd[16];
    std::snprintf(rnd, sizeof rnd, "%08x", unsigned(rd()));
    return std::string(stamp) + "-" + std::to_string(long(::getpid())) + "-" + rnd;
  }();
  return id;
}

void recover_output_folder(const std::string& dir_name) {
  const fs::path dir(dir_name);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  FileList journal;
  if (read_list(dir / kJournal, journal) && !process_alive(pid_of_run(journal.run_id)))
    roll_forward(dir, journal);
  // Staging folders of dead runs (killed while computing or writing) and temporary files of
  // dead processes (write_file_atomic: NAME.tmp.<pid>) in DIR and its subfolders gts writes
  // (scenarios/, pareto/, logs/): two levels, not a whole tree someone pointed --out at.
  std::vector<fs::path> doomed;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (it.depth() >= 1) it.disable_recursion_pending();
    const std::string name = it->path().filename().string();
    if (it->is_directory(ec) && name.rfind(kStagingPrefix, 0) == 0) {
      if (!process_alive(pid_of_run(name.substr(std::strlen(kStagingPrefix)))))
        doomed.push_back(it->path());
      it.disable_recursion_pending();
      continue;
    }
    const auto t = name.rfind(".tmp.");
    if (t != std::string::npos && it->is_regular_file(ec)) {
      long pid = 0;
      try {
        pid = std::stol(name.substr(t + 5));
      } catch (...) {
        continue;
      }
      if (!process_alive(pid)) doomed.push_back(it->path());
    }
  }
  for (const auto& p : doomed) fs::remove_all(p, ec);
}

OutputFolder::OutputFolder(std::string dir, std::string command, std::string option)
    : dir_(std::move(dir)), command_(std::move(command)), option_(std::move(option)) {
  if (dir_.empty()) throw InputError(option_ + ": empty folder name");
  std::error_code ec;
  const fs::path d(dir_);
  if (fs::exists(d, ec) && !fs::is_directory(d, ec))
    throw InputError(option_ + " " + dir_ + ": exists and is not a folder");
  // The nearest existing ancestor must be a writable folder (nothing is created yet).
  fs::path probe = fs::absolute(d, ec);
  while (!probe.empty() && !fs::exists(probe, ec) && probe != probe.parent_path())
    probe = probe.parent_path();
  if (!fs::is_directory(probe, ec))
    throw InputError(option_ + " " + dir_ + ": cannot be created (" + probe.string() +
                     " is not a folder)");
  // Try it (permission bits do not tell for root, /proc or a read-only mount): make and
  // remove an empty folder there.
  const fs::path trial = probe / (".gts-probe-" + run_id());
  if (::mkdir(trial.c_str(), 0700) != 0)
    throw InputError(option_ + " " + dir_ + ": cannot be written (" + probe.string() + ": " +
                     std::strerror(errno) + ")");
  ::rmdir(trial.c_str());
  recover_output_folder(dir_);
}

OutputFolder::~OutputFolder() {
  if (committed_ || staging_.empty()) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

const std::string& OutputFolder::staging() {
  if (staging_.empty()) {
    const fs::path s = fs::path(dir_) / (kStagingPrefix + run_id());
    make_dirs(s.string());
    staging_ = s.string();
  }
  return staging_;
}

void OutputFolder::commit() {
  if (committed_) return;
  const fs::path dir(dir_);
  FileList journal{run_id(), command_, files_under(staging())};
  write_file_atomic((dir / kJournal).string(), format_list(journal));
  roll_forward(dir, journal);
  committed_ = true;
}

}  // namespace gts
