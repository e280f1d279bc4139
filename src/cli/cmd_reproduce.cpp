// `gts reproduce`: re-runs the paper's cases (problems/paper_*.yaml, embedded), redraws
// Figs 1–9 into results/paper/ (PNG + CSV + .gp) and writes results/paper/README.md: a
// table of each run's metrics and, per figure, whether the paper's statement holds here.
// Every verdict is computed from the runs (analysis/paper_reproduction.hpp); nothing in the
// README is typed in by hand (report/reproduce_report.hpp formats it).
#include <iostream>
#include <memory>

#include "analysis/paper_reproduction.hpp"
#include "cli/command.hpp"
#include "cli/interrupt.hpp"
#include "cli/progress.hpp"
#include "io/embedded_problems.hpp"
#include "io/output_folder.hpp"
#include "io/problem.hpp"
#include "report/reproduce_report.hpp"

namespace gts::cli {
namespace {

// The embedded paper_* problems, each polling the interrupt flag.
std::vector<PaperCase> paper_cases() {
  std::vector<PaperCase> cases;
  for (const auto& ep : embedded_problems()) {
    if (ep.name.rfind("paper_", 0) != 0) continue;
    const ProblemFile pf = load_problem("embedded:" + ep.name);
    PaperCase c{ep.name, pf.sim, pf.metrics};
    c.sim.integrator.interrupt = InterruptScope::flag();
    cases.push_back(std::move(c));
  }
  return cases;
}

int run_reproduce(const std::string& out) {
  OutputFolder folder(out, "reproduce");  // checked (and recovered) before computing
  InterruptScope interrupt;  // Ctrl-C: stop; the verdicts need every run, so no writing
  ProgressLog log;           // cli/progress.hpp
  const PaperReproduction rep = reproduce_paper(
      paper_cases(), InterruptScope::flag(), [&log](const std::string& line) { log.update(line); });
  const std::string interrupted =
      "reproduce: status interrupted: nothing written; " + out + " is unchanged";
  if (rep.interrupted || InterruptScope::raised()) {
    log.error(interrupted);
    return 3;
  }
  log.clear();
  write_reproduction(folder.staging(), rep);
  if (InterruptScope::raised()) {  // while writing: the staging folder is dropped
    log.error(interrupted);
    return 3;
  }
  folder.commit();
  log.summary("reproduce: wrote " + out + "/README.md");
  return rep.all_ok ? 0 : 3;
}

const RegisterCommand kReproduce{Command{
    "reproduce", "Re-run the paper's cases (Figs 1-9) and check its statements → results/paper/",
    [](CLI::App& sub) -> std::function<int()> {
      auto out = std::make_shared<std::string>("results/paper");
      sub.add_option("--out", *out, "output folder (default results/paper)");
      sub.footer(
          "Writes DIR/README.md (each run's metrics; per figure, whether the paper's statement\n"
          "holds here) and the figures (PNG, CSV, .gp). Exit codes (the table: gts --help,\n"
          "README.md \"Exit codes\"): 3 here is a run that did not succeed, or an interrupted run\n"
          "(nothing written).");
      return [out]() { return run_reproduce(*out); };
    }}};

}  // namespace
}  // namespace gts::cli
