#pragma once
// Subcommand registry of the `gts` command line: each cli/cmd_<name>.cpp registers itself
// with a static RegisterCommand, so commands live in their own files.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "model/errors.hpp"
#include "model/parallel.hpp"

namespace gts::cli {

struct Command {
  std::string name;
  std::string summary;
  // Adds options to `sub` and returns the action run when the subcommand is chosen. The
  // action returns the exit code: 0 ok, 3 algorithm did not succeed. Bad input is thrown
  // as gts::InputError (exit 2, nothing written).
  std::function<std::function<int()>(CLI::App& sub)> setup;
};

std::vector<Command>& registry();

// The one scheme of default output folders: results/<area>/<name>, where <area> is the
// folder of results/ that holds the command's own studies (simulation, tuning,
// identification; verify and reproduce write results/verification and results/paper).
inline std::string default_out_folder(const std::string& area, const std::string& name) {
  return "results/" + area + "/" + name;
}

// --workers N of tune, identify and verify: the threads of the command's parallel parts
// (model/parallel.hpp; results are the same for every N). Default: the hardware threads.
inline const char* kWorkersHelp =
    "threads for the independent runs (default: the hardware threads; results are the same "
    "for any number)";
// Checks --workers (1..1024, else InputError naming it: exit 2) and makes it the process's.
inline int use_workers(int n) {
  if (n < 1 || n > 1024)
    throw InputError("--workers " + std::to_string(n) + ": must be in [1, 1024]");
  set_default_workers(n);
  return n;
}

// Levenshtein distance (for "did you mean" on a mistyped command).
size_t edit_distance(const std::string& a, const std::string& b);

struct RegisterCommand {
  explicit RegisterCommand(Command c) { registry().push_back(std::move(c)); }
};

}  // namespace gts::cli
