// gts tune [PROBLEM.yaml] [--solver nlopt|ipopt] [--pareto] [--set key.path=value]... [--out DIR]
//
// Tunes the closed-loop poles of (21) and the soft degree ϱ of (3) for a spec (objective and
// constraints over one or more plant scenarios) with NLopt or Ipopt (src/tune), or sweeps the
// Pareto front of the objective against the torque peak. Everything is parsed and checked
// before anything is written (bad input: exit 2, nothing written). A run that ends
// infeasible, not converged or interrupted (Ctrl-C keeps the best design so far) still
// writes its results with that status and exits 3.
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/command.hpp"
#include "cli/interrupt.hpp"
#include "cli/progress.hpp"
#include "io/output_folder.hpp"
#include "io/tune_problem_file.hpp"
#include "model/errors.hpp"
#include "model/process_map.hpp"
#include "report/tune_report.hpp"
#include "tune/tune_outcome.hpp"
#include "tune/tuner.hpp"

namespace gts::cli {

namespace {

struct TuneArgs {
  std::string problem = "embedded:tune_paper";
  std::string solver;
  std::string plant;
  bool pareto = false;
  std::vector<std::string> sets;
  std::string out;
  int workers = hardware_threads();
  bool no_plots = false;
};

std::string progress_line(const Progress& pr) {
  std::ostringstream os;
  os << "gts tune: " << pr.stage << " it " << pr.iteration << ", " << pr.evaluations
     << " evaluations, best " << std::setprecision(6) << pr.objective << ", current " << pr.current
     << ", violation " << std::setprecision(3) << pr.violation << ", " << std::fixed
     << std::setprecision(1) << pr.elapsed << " s";
  return os.str();
}

int run_tune_cmd(const TuneArgs& a) {
  // 1. Parse and check.
  use_workers(a.workers);
  // Ipopt's multistarts may run in processes of their own (model/process_map.hpp): this
  // command's process has no threads of its own besides gts's pool.
  allow_process_tasks(true);
  std::vector<std::string> sets = a.sets;
  if (!a.solver.empty()) {
    if (a.solver != "nlopt" && a.solver != "ipopt")
      throw InputError("--solver " + a.solver + ": expected nlopt or ipopt");
    sets.push_back("solver.name=" + a.solver);
  }
  if (a.pareto) sets.push_back("pareto.enabled=true");
  // --plant FILE: the nominal plant (the law's model) from identified.yaml of gts identify.
  if (!a.plant.empty()) sets.insert(sets.begin(), plant_override_from_file(a.plant));
  const TuneProblemFile f = load_tune_problem(a.problem, sets);
  TuneProblem p = f.problem;
  prepare_tune_problem(p);  // solver checks and the vs_baseline limits
  const std::string out =
      a.out.empty() ? default_out_folder("tuning", p.name + (p.pareto.enabled ? "_pareto" : ""))
                    : a.out;
  OutputFolder folder(out, "tune");  // checked (and recovered) before computing

  // 2. Tune (progress: cli/progress.hpp).
  ProgressLog log;
  std::ostringstream head;
  head << "gts tune: " << p.name << ": " << p.design.num_free() << " design variables, "
       << p.scenarios.size() << " scenario(s), " << p.constraints.size()
       << " constraint(s), solver " << to_string(p.solver.solver) << ", seed " << p.solver.seed
       << (p.pareto.enabled ? ", Pareto sweep of " + std::to_string(p.pareto.levels) + " levels"
                            : "")
       << " (Ctrl-C stops and keeps the best design)";
  log.note(head.str());
  SolverControl control;
  control.progress = [&log](const Progress& pr) { log.update(progress_line(pr)); };
  InterruptScope interrupt;
  control.interrupt = InterruptScope::flag();
  if (p.pareto.enabled) {
    const ParetoOutcome o = pareto_outcome(p, run_pareto(p, control));
    const ParetoResult& r = o.result;
    log.clear();
    write_pareto_outputs(folder.staging(), p, o, f.source, !a.no_plots);
    folder.commit();
    int kept = 0;
    for (const auto& q : r.points) kept += q.dominated ? 0 : 1;
    std::ostringstream done;
    done << "gts tune: " << p.name << ": Pareto status " << to_string(r.status) << ", " << kept
         << " of " << r.points.size() << " points on the front, " << r.wall_time << " s; wrote "
         << out << "/{pareto.csv,report.json,pareto/point_NN.yaml"
         << (a.no_plots ? "" : ",pareto.png") << "}";
    log.summary(done.str());
    return r.status == Status::ok ? 0 : 3;
  }
  const TuneOutcome o = tune_outcome(p, run_tune(p, control));
  const TuneResult& r = o.result;
  log.clear();
  const std::vector<std::string> scenario_files =
      write_tune_outputs(folder.staging(), p, o, f.source, !a.no_plots);
  folder.commit();
  std::ostringstream done;
  done << "gts tune: " << p.name << ": status " << to_string(r.status) << ", objective "
       << r.best.objective << " (baseline " << r.baseline.objective << ", ×"
       << r.baseline.objective / r.best.objective << "), " << r.solver.evaluations
       << " evaluations, " << r.wall_time << " s; wrote " << out
       << "/{design.yaml,report.json,tuned.csv,baseline.csv" << (a.no_plots ? "" : ",response.png")
       << (scenario_files.empty()
               ? ""
               : ",scenarios/*.yaml (" + std::to_string(scenario_files.size()) + ")")
       << "}";
  log.summary(done.str());
  if (r.status != Status::ok) {
    log.error("gts tune: " + p.name + ": did not succeed: " + to_string(r.status) +
              (r.message.empty() ? "" : ": " + r.message));
    return 3;
  }
  return 0;
}

const RegisterCommand reg{Command{
    "tune", "Tune poles and soft degree for a spec (NLopt or Ipopt), or sweep a Pareto front",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<TuneArgs>();
      sub.add_option("problem", args->problem,
                     "tuning problem (YAML), or embedded:NAME (default embedded:tune_paper; "
                     "also embedded:tune_paper_margins, embedded:tune_robust)");
      sub.add_option("--solver", args->solver, "nlopt or ipopt (overrides solver.name)");
      sub.add_option(
          "--plant", args->plant,
          "take the nominal plant (the law's model, and the simulated plant of scenarios without "
          "their own) from the plant: block of FILE, e.g. identified.yaml of gts identify");
      sub.add_flag("--pareto", args->pareto,
                   "sweep the ε-constraint on the torque peak (pareto.* keys) instead of one tune");
      sub.add_option("--set", args->sets,
                     "override a problem key, e.g. --set solver.seed=3, --set "
                     "constraints.contact_decay_rate=~ "
                     "(removes it); repeatable, the value is YAML")
          ->allow_extra_args(false);
      sub.add_option("--out", args->out,
                     "output folder (default results/tuning/<name>, results/tuning/<name>_pareto)");
      sub.add_option("--workers", args->workers, kWorkersHelp);
      sub.add_flag("--no-plots", args->no_plots, "skip the PNG plots and their .gp scripts");
      sub.footer(
          "Writes DIR/design.yaml (a gts simulate problem with the tuned controller block),\n"
          "DIR/report.json (status ok|infeasible|not_converged|interrupted, objective, metrics,\n"
          "constraint margins, solver, iterations, evaluations, wall_time, seed, the baseline "
          "design,\n"
          "a long-horizon rest check), DIR/tuned.csv, DIR/baseline.csv and DIR/response.png; with\n"
          "several scenarios also DIR/scenarios/<scenario>.yaml, one gts simulate problem per\n"
          "scenario (plant: its true plant, law_plant: the nominal plant, the tuned controller, "
          "its\n"
          "initial state) that reproduces that scenario's metrics in report.json; with\n"
          "--pareto DIR/pareto.csv, DIR/pareto.png, DIR/pareto/point_NN.yaml, DIR/report.json.\n"
          "Progress goes to stderr (throttled; --quiet, --verbose: gts --help).\n"
          "Exit codes (the table: gts --help, README.md \"Exit codes\"): 3 here is infeasible,\n"
          "not converged or interrupted (results written with that status).\n\n" +
          tune_problem_keys_help());
      return [args]() { return run_tune_cmd(*args); };
    }}};

}  // namespace

}  // namespace gts::cli
