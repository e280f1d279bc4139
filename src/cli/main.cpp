// gts: gear transmission servo systems with backlash (Zuo, Ju, Ding) — command line.
#include <algorithm>
#include <iostream>

#include "cli/command.hpp"
#include "cli/progress.hpp"
#include "model/errors.hpp"

namespace gts::cli {
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}

namespace {
// The one table of exit codes (also README.md, "Exit codes"; the commands' --help refers to
// it). 4 stays apart from 2 and 3: it is neither the user's input nor the algorithm's
// outcome but an exception nobody expected (a bug, or the system: memory, disk), and a
// script retrying or fixing its input should not mistake it for either.
const char* kFooter =
    "Run `gts <command> --help` for a command's options, files and problem keys. --quiet and\n"
    "--verbose also go after the command (gts tune --quiet). Results go to files; stderr\n"
    "carries progress (throttled) and one summary line per run.\n"
    "\n"
    "Exit codes (README.md, \"Exit codes\"):\n"
    "  0  ok\n"
    "  2  bad input: a file, key, value or option is wrong (the message names it); nothing\n"
    "     written\n"
    "  3  ran but did not succeed: the status is in the report (infeasible, not_converged,\n"
    "     interrupted, a failed toolkit check, ...) with the valid results kept (verify and\n"
    "     reproduce write nothing when interrupted)\n"
    "  4  internal error: an unexpected failure (a bug, or the system: memory, disk); please\n"
    "     report it with the command line";

// The first argument that is not an option (the command), or null.
const char* command_argument(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (argv[i][0] != '-') return argv[i];
  return nullptr;
}
}  // namespace
}  // namespace gts::cli

int main(int argc, char** argv) {
  using namespace gts;
  CLI::App app{"gts " GTS_VERSION
               " — simulate, tune, identify and verify gear transmission servo systems with an\n"
               "asymmetric deadzone (Zuo, Ju, Ding)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "gts " GTS_VERSION);
  bool quiet = false, verbose = false;
  app.add_flag("-q,--quiet", quiet, "only errors and the final summary line on stderr");
  app.add_flag("-v,--verbose", verbose, "every progress line, not throttled");
  app.fallthrough();  // the global flags also after the command (inherited by subcommands)
  app.footer(cli::kFooter);
  auto& cmds = cli::registry();
  std::sort(cmds.begin(), cmds.end(),
            [](const cli::Command& a, const cli::Command& b) { return a.name < b.name; });
  // `gts simulat`: name the unknown command and the nearest one (CLI11 would only say that a
  // subcommand is required).
  if (const char* cmd = cli::command_argument(argc, argv)) {
    const std::string given = cmd;
    std::string names, nearest;
    size_t best = size_t(-1);
    bool known = false;
    for (const auto& c : cmds) {
      known = known || c.name == given;
      names += (names.empty() ? "" : ", ") + c.name;
      const size_t d = cli::edit_distance(given, c.name);
      if (d < best) best = d, nearest = c.name;
    }
    if (!known) {
      std::cerr << "gts: error: unknown command '" << given << "' (commands: " << names << ")"
                << (best <= 2 ? "; did you mean '" + nearest + "'?" : std::string()) << "\n";
      return 2;
    }
  }
  std::function<int()> action;
  for (auto& c : cmds) {
    CLI::App* sub = app.add_subcommand(c.name, c.summary);
    auto act = c.setup(*sub);
    sub->callback([&action, act]() { action = act; });
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const InputError& e) {
    std::cerr << "gts: error: " << e.what() << "\n";
    return 2;
  }
  if (quiet && verbose) {
    std::cerr << "gts: error: --quiet and --verbose exclude each other\n";
    return 2;
  }
  cli::set_verbosity(quiet     ? cli::Verbosity::quiet
                     : verbose ? cli::Verbosity::verbose
                               : cli::Verbosity::normal);
  try {
    return action ? action() : 0;
  } catch (const InputError& e) {
    std::cerr << "gts: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gts: internal error: " << e.what() << "\n";
    return 4;
  }
}
