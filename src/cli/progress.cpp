#include "cli/progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <iostream>

namespace gts::cli {

namespace {
Verbosity g_verbosity = Verbosity::normal;
constexpr double kTerminalGap = 2.0;  // [s] between rewrites of the status line

// The terminal's width: a status line longer than that would wrap, and the carriage return
// would then rewrite only its last row.
size_t terminal_columns() {
  winsize w{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 1) return w.ws_col;
  return 80;
}
}  // namespace

void set_verbosity(Verbosity v) { g_verbosity = v; }
Verbosity verbosity() { return g_verbosity; }

ProgressLog::ProgressLog()
    : start_(std::chrono::steady_clock::now()), terminal_(::isatty(STDERR_FILENO) == 1) {}

ProgressLog::~ProgressLog() { clear(); }

double ProgressLog::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double ProgressLog::log_gap(double elapsed) { return std::clamp(elapsed / 5.0, 2.0, 60.0); }

void ProgressLog::clear() {
  const std::lock_guard<std::mutex> lock(mu_);
  clear_locked();
}

void ProgressLog::clear_locked() {
  if (!status_open_) return;
  std::cerr << "\r\033[K" << std::flush;
  status_open_ = false;
}

void ProgressLog::put(const std::string& line) {
  clear_locked();
  std::cerr << line << std::endl;
}

void ProgressLog::update(const std::string& line) {
  if (g_verbosity == Verbosity::quiet) return;
  const std::lock_guard<std::mutex> lock(mu_);
  if (g_verbosity == Verbosity::verbose) return put(line);
  const double now = seconds();
  const double gap = terminal_ ? kTerminalGap : log_gap(now);
  if (now - last_ < gap) return;
  last_ = now;
  if (!terminal_) return put(line);
  size_t width = std::min(line.size(), terminal_columns() - 1);
  while (width > 0 && width < line.size() && (line[width] & 0xC0) == 0x80) --width;  // UTF-8
  std::cerr << "\r\033[K" << line.substr(0, width) << std::flush;  // the status line, overwritten
  status_open_ = true;
}

void ProgressLog::note(const std::string& line) {
  if (g_verbosity == Verbosity::quiet) return;
  const std::lock_guard<std::mutex> lock(mu_);
  put(line);
}

void ProgressLog::summary(const std::string& line) {
  const std::lock_guard<std::mutex> lock(mu_);
  put(line);
}

void ProgressLog::error(const std::string& line) { summary(line); }

}  // namespace gts::cli
