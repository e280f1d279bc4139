// gts: gear transmission servo systems with backlash (Zuo, Ju, Ding) — command line.
#include <algorithm>
#include <iostream>

#include "cli/command.hpp"
#include "model/errors.hpp"

namespace gts::cli {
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
