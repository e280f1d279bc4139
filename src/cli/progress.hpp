#pragma once
// Progress on stderr, one facility for every command. Results go to files; stderr carries a
// header, progress and one final summary line per run.
//
// On a terminal (isatty(stderr)): one status line, rewritten in place (carriage return) at
// most every 2 s, replaced by the summary at the end. Elsewhere (logs, CI, tests): progress
// lines at most one per `gap`, where the gap is a fifth of the time since the command
// started, at least 2 s and at most 60 s: a few lines a second early on, one a minute in a
// long run (a heartbeat for CI), so a 100 s tune writes about 20 lines and a 15 min Pareto
// sweep about 35, however many stages and events the solvers report. An event held back is
// superseded by the next one (the shown line is always the latest state).
//
// --quiet: errors and the summary line only. --verbose: every event on its own line, no
// throttling (on a terminal too).
#include <chrono>
#include <mutex>
#include <string>

namespace gts::cli {

enum class Verbosity { quiet, normal, verbose };

// Set once by main() from --quiet / --verbose, before the command runs.
void set_verbosity(Verbosity v);
Verbosity verbosity();

class ProgressLog {
 public:
  ProgressLog();
  ~ProgressLog();  // ends an open status line
  ProgressLog(const ProgressLog&) = delete;
  ProgressLog& operator=(const ProgressLog&) = delete;

  // A progress event (a whole line, e.g. "gts tune: global it 3, ..."): throttled as above.
  void update(const std::string& line);
  // A line shown unless --quiet: the run's header, notes.
  void note(const std::string& line);
  // The final summary line: always shown.
  void summary(const std::string& line);
  // An error or failure line: always shown.
  void error(const std::string& line);
  // Ends an open terminal status line (before other code writes to stderr).
  void clear();

  // The non-terminal gap after `elapsed` seconds (exposed for the tests).
  static double log_gap(double elapsed);

 private:
  void put(const std::string& line);  // a whole line, after ending the status line
  void clear_locked();
  double seconds() const;

  std::mutex mu_;  // events may come from worker threads
  std::chrono::steady_clock::time_point start_;
  bool terminal_;
  bool status_open_ = false;  // a status line without its newline is on the terminal
  double last_ = -1e300;      // time of the last shown progress line [s since start_]
};

}  // namespace gts::cli
