// gts simulate PROBLEM.yaml [--set key.path=value]... [--out DIR] [--log FILE] [--no-plots]
//
// Everything is parsed and checked before anything is written (bad input: exit 2, no
// folder created); files are written atomically. A run whose integrator status is not ok
// still writes its valid partial trajectory and metrics.json with that status (exit 3).
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <sstream>

#include "analysis/simulation_run.hpp"
#include "cli/command.hpp"
#include "cli/interrupt.hpp"
#include "cli/progress.hpp"
#include "io/output_folder.hpp"
#include "io/problem.hpp"
#include "io/sensor.hpp"
#include "model/errors.hpp"
#include "report/simulate_report.hpp"

namespace gts::cli {

namespace {

namespace fs = std::filesystem;

struct SimulateArgs {
  std::string problem;
  std::vector<std::string> sets;
  std::string out;
  std::string log;
  bool no_plots = false;
};

std::string describe(const ProblemFile& pf) {
  const SimulationProblem& pb = pf.sim;
  std::ostringstream os;
  os << to_string(pb.controller.type);
  if (pb.controller.is_fl()) os << " (rho " << pb.controller.rho << ")";
  os << " on the " << (pb.plant_model.kind == DeadzoneKind::smooth ? "smooth" : "hard") << " plant"
     << (pb.law_plant ? " (law on law_plant)" : "") << ", " << to_string(pb.reference.type)
     << " reference, t_final " << pb.t_final << " s, ";
  if (pb.method == IntegrationMethod::rk4)
    os << "rk4 dt " << pb.rk4_dt << " s";
  else
    os << integration_method_name(pb) << " rtol " << pb.integrator.rtol << " atol "
       << pb.integrator.atol;
  return os.str();
}

int run_simulate(const SimulateArgs& a) {
  // 1. Parse and check everything; nothing is written before this block completes.
  ProblemFile pf = load_problem(a.problem, a.sets);
  const std::string out = a.out.empty() ? default_out_folder("simulation", pf.name) : a.out;
  bool log_in_out = false;
  if (!a.log.empty()) {
    check_sensor_grid(pf.sensor, pf.sim.integrator.output_dt, pf.source);
    const fs::path lp(a.log);
    std::error_code ec;
    if (fs::is_directory(lp, ec))
      throw InputError("--log " + a.log + ": is a folder, need a file name");
    const fs::path parent = lp.parent_path();
    const bool in_out = !parent.empty() && fs::absolute(parent).lexically_normal() ==
                                               fs::absolute(out).lexically_normal();
    if (!parent.empty() && !in_out && !fs::is_directory(parent, ec))
      throw InputError("--log " + a.log + ": folder " + parent.string() +
                       " does not exist (only the --out folder is created)");
    if (!in_out && !parent.empty() && ::access(parent.c_str(), W_OK | X_OK) != 0)
      throw InputError("--log " + a.log + ": folder " + parent.string() + " is not writable");
    log_in_out = in_out;
    if (!in_out) recover_output_folder(parent.empty() ? "." : parent.string());
  }
  OutputFolder folder(out, "simulate");  // checked (and recovered) before computing

  // 2. Simulate (Ctrl-C: stops with the trajectory so far, status interrupted).
  ProgressLog plog;  // cli/progress.hpp
  plog.note("gts simulate: " + pf.name + ": " + describe(pf) + " ...");
  InterruptScope interrupt;
  pf.sim.integrator.interrupt = InterruptScope::flag();
  const SimulationRun run = run_simulation(pf.sim, pf.metrics);
  const SimulationResult& res = run.result;
  if (run.rest && run.rest->contact_decay_rate < 0) {
    std::ostringstream os;
    os << "gts simulate: " << pf.name << ": note: contact_decay_rate "
       << run.rest->contact_decay_rate
       << " 1/s < 0: at rest the loop is unstable against a soft flank contact, so it can "
          "hunt (a limit cycle) from other initial states or after a disturbance";
    plog.note(os.str());
  }

  // 3. Write: into the staging folder, moved into place as one unit (io/output_folder.hpp).
  const std::string stage = folder.staging();
  std::vector<std::string> written = write_simulation_data(stage, pf, run);
  if (!a.log.empty()) {
    const SensorLog log = sample_sensor(res.traj, pf.sensor, pf.sim.plant);
    const std::string path =
        log_in_out ? (fs::path(stage) / fs::path(a.log).filename()).string() : a.log;
    write_sensor_log(path, log, sensor_log_metadata(pf), pf.sensor, pf.sim.plant);
    std::ostringstream os;
    os << "gts simulate: wrote log " << a.log << " (" << log.size() << " samples at "
       << pf.sensor.rate << " Hz, seed " << pf.sensor.seed << ")";
    plog.note(os.str());
  }
  if (!a.no_plots)
    for (const std::string& f : write_simulation_plots(stage, pf)) written.push_back(f);
  folder.commit();
  if (a.no_plots)  // figures of an earlier run (written before folders had a .gts-run record)
    for (const auto& spec : simulate_plots(pf))
      for (const char* ext : {".png", ".gp"}) fs::remove(fs::path(out) / (spec.name + ext));

  std::ostringstream done;
  done << "gts simulate: " << pf.name << ": status " << to_string(res.stats.status) << ", t_end "
       << res.stats.t_end << " s, " << res.stats.steps_accepted << " steps ("
       << res.stats.steps_rejected << " rejected";
  if (res.stats.steps_stiff > 0) done << ", " << res.stats.steps_stiff << " stiff";
  done << "), " << res.stats.events << " contact events, " << run.wall_time << " s; wrote " << out
       << "/{";
  for (size_t i = 0; i < written.size(); ++i) done << (i ? "," : "") << written[i];
  done << "}";
  plog.summary(done.str());
  if (res.stats.status != Status::ok) {
    plog.error("gts simulate: " + pf.name + ": did not succeed: " + to_string(res.stats.status) +
               (res.stats.message.empty() ? "" : ": " + res.stats.message));
    return 3;
  }
  return 0;
}

const RegisterCommand reg{Command{
    "simulate", "Simulate one closed loop: trajectory.csv, metrics.json, plots (and a sensor log)",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<SimulateArgs>();
      sub.add_option("problem", args->problem,
                     "problem file (YAML), or embedded:NAME for a built-in problem (" +
                         std::string("e.g. embedded:paper_fl_step_rho20)"))
          ->required();
      sub.add_option("--set", args->sets,
                     "override a problem key before checking, e.g. --set controller.rho=2 "
                     "(repeatable; the value is YAML)")
          ->allow_extra_args(false);
      sub.add_option("--out", args->out, "output folder (default results/simulation/<name>)");
      sub.add_option("--log", args->log,
                     "also write a sensor log CSV (t,tau,theta_m,theta_l,omega_m,omega_l) "
                     "through the sensor model of the problem's sensor: block (default: 1 kHz, "
                     "no quantisation, no noise)");
      sub.add_flag("--no-plots", args->no_plots,
                   "skip the PNG plots and their .gp scripts (removes those of an earlier run)");
      sub.footer(
          "Writes DIR/trajectory.csv (t,ref,theta_l,omega_l,theta_m,omega_m,theta,tau and,\n"
          "for pd_observer, omega_m_hat,T_dead_hat), DIR/metrics.json and\n"
          "DIR/{output,torque,theta,phase}.png with their .gp scripts.\n"
          "Exit codes (the table: gts --help, README.md \"Exit codes\"): 3 here is a simulation\n"
          "that did not succeed (partial trajectory and metrics with its status).\n"
          "tau and ref are recorded right-continuous: with controller.sample_time = Ts > 0, tau "
          "at\n"
          "t_k = k·Ts is the law at x(t_k), the torque held on [t_k, t_k+Ts) (so a --log of it is\n"
          "reproduced by gts identify's input_hold: zoh); at a reference edge, the new level.\n"
          "law_plant: gives the control law a plant model other than the simulated plant (model\n"
          "mismatch; e.g. the scenarios/*.yaml files of a robust gts tune).\n\n" +
          problem_keys_help());
      return [args]() { return run_simulate(*args); };
    }}};

}  // namespace

}  // namespace gts::cli
