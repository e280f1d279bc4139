#pragma once
// Running the real `gts` binary (GTS_CLI) from a test: a scratch folder per test case and
// the exit code, stdout and stderr of one command.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace gts::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string shell_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

// A fresh scratch folder, removed at the end of the test case.
struct ScratchDir {
  std::filesystem::path dir;
  explicit ScratchDir(const std::string& tag) {
    dir = std::filesystem::temp_directory_path() /
          ("gts_test_" + tag + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
};

struct CliRun {
  int rc = -1;
  std::string out, err;
};

// `PREFIX gts ARGS` run inside `s.dir`: PREFIX may be shell commands ending in `&&`, a
// wrapper (`timeout 60`) or both.
inline CliRun run_cli_env(const std::string& prefix, const std::string& args, const ScratchDir& s) {
  CliRun r;
  const auto o = s.dir / "stdout.txt", e = s.dir / "stderr.txt";
  const std::string cmd = "cd " + shell_quote(s.dir.string()) + " && " + prefix + " " +
                          shell_quote(GTS_CLI) + " " + args + " >" + shell_quote(o.string()) +
                          " 2>" + shell_quote(e.string());
  const int st = std::system(cmd.c_str());
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(o);
  r.err = slurp(e);
  return r;
}

// `gts ARGS` run inside `s.dir`.
inline CliRun run_cli(const std::string& args, const ScratchDir& s) {
  CliRun r;
  const auto o = s.dir / "stdout.txt", e = s.dir / "stderr.txt";
  const std::string cmd = "cd " + shell_quote(s.dir.string()) + " && " + shell_quote(GTS_CLI) +
                          " " + args + " >" + shell_quote(o.string()) + " 2>" +
                          shell_quote(e.string());
  const int st = std::system(cmd.c_str());
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(o);
  r.err = slurp(e);
  return r;
}

}  // namespace gts::test
