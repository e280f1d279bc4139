// gts: gear transmission servo systems with backlash (Zuo, Ju, Ding) — command line.
#include <algorithm>
#include <iostream>

#include "cli/command.hpp"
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
}  // namespace gts::cli

int main(int argc, char** argv) {
  using namespace gts;
  CLI::App app{
      "gts — simulate, tune, identify and verify gear transmission servo systems with an\n"
      "asymmetric deadzone (Zuo, Ju, Ding). Exit codes: 0 ok, 2 bad input, 3 algorithm\n"
      "did not succeed. `gts <command> --help` documents every option and problem key."};
  app.require_subcommand(1);
  auto& cmds = cli::registry();
  std::sort(cmds.begin(), cmds.end(),
            [](const cli::Command& a, const cli::Command& b) { return a.name < b.name; });
  // `gts simulat`: name the unknown command and the nearest one (CLI11 would only say that a
  // subcommand is required).
  if (argc > 1 && argv[1][0] != '-') {
    const std::string given = argv[1];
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
