// gts verify [PROBLEM.yaml] [--design FILE] [--set key.path=value]... [--out DIR]
//            [--scenarios N] [--workers N] [--no-plots]
//
// Checks the paper's claims (Theorems 1-4, (4), (7), (8), the ι range, (17), (18), Lemma 1,
// (22), (23)) for the problem's plant and FL design, runs the scenario set against the
// corrected Theorem-4 bounds, checks that the design comes to rest (claim 8.6) and writes
// README.md, verification.json, CSVs and plots.
// Exit 0 when every toolkit check ("must hold") passes, 3 when one fails, 2 on bad input
// (nothing written).
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "analysis/verification_run.hpp"
#include "cli/command.hpp"
#include "cli/interrupt.hpp"
#include "cli/progress.hpp"
#include "io/output_folder.hpp"
#include "io/verify_inputs.hpp"
#include "model/errors.hpp"
#include "report/verify_report.hpp"

namespace gts::cli {

namespace {

namespace fs = std::filesystem;

struct VerifyArgs {
  std::string problem = "embedded:paper_fl_step_rho20";
  std::string design;
  std::vector<std::string> sets;
  std::string out = "results/verification";
  int scenarios = 0;
  int workers = hardware_threads();
  bool no_plots = false;
};

int run_verify(const VerifyArgs& a) {
  // 1. Parse and check everything before writing anything.
  const LoadedVerifyInputs loaded = load_verify_inputs(a.problem, a.sets, a.design);
  const VerifyInputs& in = loaded.inputs;
  const std::string& design_source = loaded.design_source;
  if (a.scenarios < 0)
    throw InputError("--scenarios " + std::to_string(a.scenarios) + ": must be ≥ 0");
  use_workers(a.workers);
  OutputFolder folder(a.out, "verify");  // checked (and recovered) before computing

  // 2. Verify (Ctrl-C: stops; a verification needs every scenario, so nothing is written).
  InterruptScope interrupt;
  ProgressLog log;  // cli/progress.hpp
  VerifyOptions o;
  o.max_scenarios = a.scenarios;
  o.workers = a.workers;
  o.interrupt = o.sim.interrupt = InterruptScope::flag();
  o.log = [&log](const std::string& s) { log.update("gts verify: " + s); };
  std::ostringstream head;
  head << "gts verify: problem " << loaded.problem_name
       << (design_source.empty() ? "" : ", design " + design_source) << ", rho " << in.design.rho;
  log.note(head.str());
  const VerificationReport rep = run_verification(in, o);
  if (rep.interrupted || InterruptScope::raised()) {
    log.error(
        "gts verify: status interrupted: nothing written (the claims need every "
        "scenario); " +
        a.out + " is unchanged");
    return 3;
  }
  log.clear();

  // 3. Write.
  VerifyReportInfo info;
  info.problem_name = loaded.problem_name;
  info.problem_source = loaded.problem_source;
  info.design_source = design_source;
  info.plots = !a.no_plots;
  std::ostringstream cmd;
  cmd << "gts verify";
  if (a.problem != VerifyArgs{}.problem) cmd << " " << a.problem;
  if (!a.design.empty()) cmd << " --design " << a.design;
  for (const auto& s : a.sets) cmd << " --set " << s;
  if (a.scenarios > 0) cmd << " --scenarios " << a.scenarios;
  cmd << " --out " << a.out;
  info.command = cmd.str();
  const auto files = write_verification_report(folder.staging(), rep, in, info);
  folder.commit();
  std::ostringstream done;
  done << "gts verify: " << rep.must_hold - rep.must_hold_failed << "/" << rep.must_hold
       << " toolkit checks pass; " << rep.scenarios.outcomes.size() << " scenarios; " << rep.seconds
       << " s; wrote " << a.out << " (" << files.size() << " files)";
  log.summary(done.str());
  if (!rep.passed()) {
    for (const auto& r : rep.rows)
      if (r.must_hold && !r.passed)
        log.error("gts verify: FAILED check " + r.id + ": " + r.claim + " — " + r.toolkit);
    return 3;
  }
  return 0;
}

const RegisterCommand reg{Command{
    "verify",
    "Check the paper's claims and a design against corrected Theorem-4 bounds (README.md, "
    "verification.json, plots)",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<VerifyArgs>();
      sub.add_option(
          "problem", args->problem,
          "problem file (YAML) or embedded:NAME whose plant, FL design (controller.type fl), "
          "initial_state and reference are verified (default embedded:paper_fl_step_rho20)");
      sub.add_option("--design", args->design,
                     "design.yaml (as written by gts tune): controller: block (type fl, rho, poles "
                     "or k [, k_g]), "
                     "optional plant:, initial_state:, reference:, simulation: (its t_final is "
                     "the horizon), metrics: (checked), name:, description:, tune: "
                     "(free-form, not read); "
                     "replaces the problem's");
      sub.add_option("--set", args->sets,
                     "override a problem key, e.g. --set controller.rho=200 (repeatable)")
          ->allow_extra_args(false);
      sub.add_option("--out", args->out, "output folder (default results/verification)");
      sub.add_option("--scenarios", args->scenarios,
                     "run a seeded subset of N scenarios of the scenario set (default 0: all)");
      sub.add_option("--workers", args->workers, kWorkersHelp);
      sub.add_flag("--no-plots", args->no_plots, "skip the PNG plots and their .gp scripts");
      sub.footer(
          "Writes DIR/README.md (one row per claim: claim, paper's number, toolkit's number, "
          "verdict,\n"
          "evidence; then the toolkit checks), DIR/verification.json (status, every claim and "
          "check,\n"
          "the design's bound, every scenario), DIR/*.csv (hunting_runs.csv: the long runs of "
          "claim\n"
          "8.6) and DIR/{eta_vs_theta, eta_sup_vs_rho, iota_range, sigma_bound, scenario_bounds,\n"
          "steady_state_vs_rho, contact_rate_vs_stiffness}.png with their .gp scripts.\n"
          "Exit codes (the table: gts --help, README.md \"Exit codes\"): 0 here is every toolkit\n"
          "check passing (whatever the verdicts on the paper's claims), 3 a toolkit check failed\n"
          "(the report says which) or an interrupted run (nothing written).\n\n"
          "Problem keys used: plant.*, controller.{type, rho, poles | k, k_g, torque_limit, "
          "sample_time,\n"
          "iota_min}, initial_state.*, reference.*, simulation.t_final (see gts simulate --help).");
      return [args]() { return run_verify(*args); };
    }}};

}  // namespace

}  // namespace gts::cli
