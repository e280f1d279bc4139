// gts identify [PROBLEM.yaml] [--set key.path=value]... [--out DIR] [--no-plots]
// gts identify --log a.csv [--log b.csv]... --plant known.yaml --free k_l,k_r,alpha_l,alpha_r
//              [--validate c.csv]... [--set identify.key=value]... [--out DIR] [--no-plots]
//
// Without a problem or --log: the built-in synthetic study (kDefaultProblem below), the
// default of the main job. Everything (problem, plant, every log, the synthetic
// experiment's simulation) is read and checked before anything is written: bad input →
// exit 2, nothing written. The fit's outcome is a status: not ok (e.g. not_identifiable) →
// the valid results are still written, exit 3.
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/command.hpp"
#include "cli/interrupt.hpp"
#include "cli/progress.hpp"
#include "identify/identify.hpp"
#include "identify/monte_carlo.hpp"
#include "io/experiment_log.hpp"
#include "io/files.hpp"
#include "io/identify_problem.hpp"
#include "io/output_folder.hpp"
#include "io/synthetic_experiment.hpp"
#include "model/errors.hpp"
#include "report/identify_report.hpp"

namespace gts::cli {

namespace {

namespace fs = std::filesystem;

// The built-in study (issue 5 acceptance): the paper plant under PD with a sine reference,
// logged by the acceptance sensors (problems/identify_paper_pd_sine.yaml), the four
// backlash parameters from guesses off by a factor of 2, a held-out log with another
// reference and sensor seed, and a Monte Carlo over 30 sensor seeds.
const char* kDefaultProblem = R"(name: identify_paper
description: >-
  k_l, k_r, alpha_l, alpha_r of the paper's plant (Table I) from a 20 s log of PD tracking a
  sine (embedded:identify_paper_pd_sine: 1 kHz, 2^16 / 2^18 counts/rev encoders, 1e-5 rad
  noise, 1 % torque noise), initial guesses off by a factor of 2; held-out log: another
  sine and sensor seed; Monte Carlo over sensor seeds 1..30.
plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002, alpha_r: 0.001}
identify:
  synthetic:
    problem: embedded:identify_paper_pd_sine
    validate: [reference.frequency=0.4, reference.amplitude=0.3, sensor.seed=1001]
    monte_carlo: 30
  free:
    k_l: {initial: 0.4}
    k_r: {initial: 0.15}
    alpha_l: {initial: 0.001}
    alpha_r: {initial: 0.002}
)";

struct IdentifyArgs {
  std::string problem;
  std::vector<std::string> sets;
  std::string out;
  std::vector<std::string> logs, validate;
  std::string plant;
  std::string free;
  std::vector<std::string> columns;  // --column MODEL=CSV[,unit=U][,scale=S][,counts_per_rev=N]
  bool motor_only = false;           // --motor-only
  int workers = hardware_threads();
  bool no_plots = false;
};

// --column and --motor-only into the tree's identify block (identify.columns.MODEL,
// identify.sensors), parsed and checked there like the problem file's keys.
void apply_column_options(const IdentifyArgs& a, YNode& tree) {
  const char* form =
      "expected MODEL=CSV[,unit=U][,scale=S][,counts_per_rev=N], e.g. "
      "theta_m=pos,unit=counts,counts_per_rev=131072";
  for (const auto& c : a.columns) {
    const auto eq = c.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--column '" + c + "': " + form);
    const std::string model = c.substr(0, eq);
    std::vector<std::string> items;
    std::stringstream ss(c.substr(eq + 1));
    for (std::string it; std::getline(ss, it, ',');) items.push_back(it);
    if (items.empty() || items[0].empty() || items[0].find('=') != std::string::npos)
      throw InputError("--column '" + c + "': no CSV column name; " + form);
    YAML::Node spec;
    spec["column"] = items[0];
    for (size_t i = 1; i < items.size(); ++i) {
      const auto e = items[i].find('=');
      if (e == std::string::npos || e == 0 || e + 1 == items[i].size())
        throw InputError("--column '" + c + "': '" + items[i] + "' is not key=value; " + form);
      try {
        spec[items[i].substr(0, e)] = YAML::Load(items[i].substr(e + 1));
      } catch (const YAML::Exception&) {
        throw InputError("--column '" + c + "': bad value in '" + items[i] + "'");
      }
    }
    tree.node["identify"]["columns"][model] = spec;
  }
  if (a.motor_only) tree.node["identify"]["sensors"] = "motor_only";
  check_yaml_tree(tree);
}

// The sampling of a log (identify/sampling.hpp) as one terminal line.
std::string sampling_line(const LogFit& f) {
  std::ostringstream os;
  os << "gts identify: log " << f.name << ": " << f.sampling.samples << " samples, median dt "
     << g6(f.sampling.median_dt) << " s, jitter " << g6(f.sampling.jitter_percent) << " %, ";
  if (f.sampling.gaps == 0) {
    os << "no gaps";
  } else {
    os << f.sampling.gaps << " gap(s) > " << g6(f.sampling.gap_factor) << "x median ("
       << g6(f.sampling.gap_time) << " s) at rows";
    for (const auto& g : f.sampling.gap_list) os << " " << g.row + 1 << " (" << g6(g.dt) << " s)";
    if (f.sampling.gap_list.size() < f.sampling.gaps) os << " ...";
  }
  os << "; integrated on the timestamps as logged";
  return os.str();
}

// The shorthand as a problem tree: plant from --plant (its `plant:` block, or the whole
// file when it has none), logs and free names from the options; then --set.
YNode shorthand_tree(const IdentifyArgs& a) {
  if (a.logs.empty())
    throw InputError("gts identify: give a PROBLEM.yaml, or --log with --plant and --free");
  if (a.plant.empty()) throw InputError("gts identify: --plant known.yaml is required with --log");
  if (a.free.empty()) throw InputError("gts identify: --free k_l,k_r,... is required with --log");
  const YNode pf = load_yaml_text(read_text_file(a.plant, "--plant"), a.plant);
  YAML::Node plant = pf.has("plant") ? pf.node["plant"] : pf.node;
  if (!plant.IsMap()) pf.fail("expected a plant: block (the nine parameters)");
  YAML::Node root;
  root["name"] = "identify";
  root["plant"] = plant;
  YAML::Node id;
  for (const auto& l : a.logs) id["logs"].push_back(l);
  for (const auto& v : a.validate) id["validate"].push_back(v);
  for (const auto& n : parse_free_list(a.free)) id["free"][n] = YAML::Node(YAML::NodeType::Map);
  root["identify"] = id;
  YAML::Emitter em;
  em << root;
  return load_yaml_with_overrides(em.c_str(), "(command line; plant from " + a.plant + ")", a.sets);
}

// Log `k` of the problem's list `key`; a bad log's message also names the problem file and
// key (a shorthand's --log names itself).
ExperimentLog read_named_log(const IdentifyProblem& pb, const std::string& key, size_t k,
                             bool with_omega_m, bool with_omega_l) {
  const std::string& f = key == "identify.logs" ? pb.logs[k] : pb.validate[k];
  try {
    return read_experiment_log(f, with_omega_m, with_omega_l, pb.columns);
  } catch (const InputError& e) {
    if (pb.source.empty() || pb.source[0] == '(') throw;
    throw InputError(pb.source + ": " + key + "[" + std::to_string(k) + "]: " + e.what());
  }
}

int run_identify(const IdentifyArgs& a) {
  // 1. Parse and read everything; nothing is written before this block completes.
  use_workers(a.workers);
  YNode tree;
  std::string stem = "identify", base = ".", source;
  if (!a.problem.empty()) {
    if (!a.logs.empty() || !a.plant.empty() || !a.free.empty() || !a.validate.empty())
      throw InputError("gts identify: give either PROBLEM.yaml or --log/--plant/--free, not both");
    tree = load_yaml_with_overrides(read_text_file(a.problem, "problem"), a.problem, a.sets);
    const fs::path p(a.problem);
    stem = p.stem().string();
    base = p.parent_path().empty() ? "." : p.parent_path().string();
    source = a.problem;
  } else if (!a.logs.empty() || !a.plant.empty() || !a.free.empty()) {
    tree = shorthand_tree(a);
    source = "(command line)";
  } else {
    tree = load_yaml_with_overrides(kDefaultProblem, "<built-in identify_paper>", a.sets);
    source = "<built-in identify_paper>";
  }
  apply_column_options(a, tree);
  IdentifyProblem pb = parse_identify_problem(tree, stem, base);
  pb.source = source;

  std::vector<ExperimentLog> logs, held;
  std::optional<SimulatedExperiment> train, heldout;
  if (pb.synthetic) {
    train = simulate_experiment(pb.synthetic->problem, {});
    logs.push_back(
        sampled_log(*train, train->pf.sensor, "logs/train.csv", pb.use_omega_m, pb.use_omega_l));
    if (pb.synthetic->has_validate) {
      heldout = simulate_experiment(pb.synthetic->problem, pb.synthetic->validate_set);
      held.push_back(sampled_log(*heldout, heldout->pf.sensor, "logs/validate.csv", false, false));
    }
  } else {
    for (size_t k = 0; k < pb.logs.size(); ++k)
      logs.push_back(read_named_log(pb, "identify.logs", k, pb.use_omega_m, pb.use_omega_l));
  }
  for (size_t k = 0; k < pb.validate.size(); ++k)
    held.push_back(read_named_log(pb, "identify.validate", k, false, false));
  if (pb.synthetic && pb.columns.motor_only)  // the simulated logger without its load encoder
    for (auto* v : {&logs, &held})
      for (auto& l : *v) l.theta_l.clear();
  const std::string out = a.out.empty() ? default_out_folder("identification", pb.name) : a.out;
  OutputFolder folder(out, "identify");  // checked (and recovered) before computing

  // 2. Identify (and the Monte Carlo of a synthetic study). Ctrl-C: the estimates so far and
  // the finished Monte Carlo seeds are written, status interrupted.
  ProgressLog plog;  // cli/progress.hpp
  plog.note("gts identify: " + pb.name + ": " + std::to_string(logs.size()) + " log(s), " +
            std::to_string(pb.options.free.size()) + " free parameter(s), input " +
            (pb.options.hold_auto ? std::string("auto") : std::string(to_string(pb.options.hold))) +
            (pb.columns.motor_only ? ", motor encoder only" : "") +
            " (Ctrl-C stops and keeps the estimates so far) ...");
  InterruptScope interrupt;
  IdentifyOptions opt = pb.options;
  opt.progress = [&plog](const std::string& line) { plog.update(line); };
  opt.interrupt = InterruptScope::flag();
  IdentifyResult r = identify(logs, opt, held);
  std::vector<MonteCarloRun> mc;
  if (pb.synthetic && pb.synthetic->monte_carlo > 0) {
    IdentifyOptions quiet = pb.options;
    quiet.interrupt = InterruptScope::flag();
    // Run k = 1..n fits sensor seed first + k - 1.
    const long first = pb.synthetic->monte_carlo_first_seed;
    const auto log_of_seed = [&](int k) {
      SensorOptions sensor = train->pf.sensor;
      sensor.seed = std::uint64_t(first + k - 1);
      ExperimentLog l = sampled_log(*train, sensor, "seed " + std::to_string(sensor.seed),
                                    pb.use_omega_m, pb.use_omega_l);
      if (pb.columns.motor_only) l.theta_l.clear();  // as the fitted log
      return l;
    };
    const int n = pb.synthetic->monte_carlo;
    mc = identify_monte_carlo(n, log_of_seed, quiet, [n, first, &plog](const MonteCarloRun& run) {
      std::ostringstream os;
      os << "gts identify: monte carlo seed " << first + long(run.seed) - 1 << " (" << run.seed
         << "/" << n << "): " << to_string(run.result.status) << ", " << g6(run.result.wall_time)
         << " s;";
      for (const auto& e : run.result.estimates) os << " " << e.name << " " << g6(e.value);
      plog.update(os.str());
    });
    for (auto& run : mc) run.seed = (unsigned long)(first - 1) + run.seed;  // the sensor seed
    if (InterruptScope::raised() && r.status == Status::ok) {
      r.status = Status::interrupted;
      r.message = "interrupted in the Monte Carlo study: " + std::to_string(mc.size()) + " of " +
                  std::to_string(pb.synthetic->monte_carlo) + " seeds finished (kept)";
    }
  }

  // 3. Write: into the staging folder, moved into place as one unit (io/output_folder.hpp).
  plog.clear();
  YAML::Emitter em;
  em << tree.node;
  const std::vector<std::string> written = write_identify_outputs(
      folder.staging(), pb,
      "# gts identify: the problem as run (after --set), from " + source + "\n" +
          std::string(em.c_str()) + "\n",
      logs, held, r, mc, train ? &*train : nullptr, heldout ? &*heldout : nullptr, a.no_plots);
  folder.commit();

  std::ostringstream done;
  done << "gts identify: " << pb.name << ": status " << to_string(r.status) << ", " << r.iterations
       << " iterations, " << g6(r.wall_time) << " s;";
  for (const auto& e : r.estimates)
    if (e.identifiable)
      done << " " << e.name << " = " << g6(e.value) << " ± " << g6(e.std) << ";";
    else
      done << " " << e.name << ": not identifiable;";
  done << " wrote " << out << "/{";
  for (size_t i = 0; i < written.size(); ++i) done << (i ? "," : "") << written[i];
  done << "}";
  plog.summary(done.str());
  for (const auto& f : r.fits)
    if (!f.held_out) plog.summary(sampling_line(f));
  plog.summary("gts identify: backlash detected: " + r.backlash.note);
  if (r.coulomb_comparison.performed)
    plog.summary("gts identify: Coulomb friction: " + r.coulomb_comparison.note);
  if (r.hold_choice.automatic)
    plog.summary("gts identify: input_hold auto -> " +
                 std::string(to_string(r.hold_choice.chosen)) + " (" + r.hold_choice.method +
                 "): " + r.hold_choice.note);
  else if (!r.hold_choice.note.empty())
    plog.note("gts identify: " + r.hold_choice.note);
  if (r.motor_only || !r.not_identifiable.empty()) {
    std::string ok, bad;
    for (const auto& e : r.estimates) (e.identifiable ? ok : bad) += " " + e.name;
    plog.summary("gts identify: identifiable:" + (ok.empty() ? std::string(" none") : ok) +
                 "; NOT identifiable (no estimate):" + (bad.empty() ? std::string(" none") : bad) +
                 (r.motor_only ? " (motor encoder only)" : ""));
    if (r.motor_only && r.identifiability_note.find("motor encoder only:") != std::string::npos)
      plog.summary("gts identify: " + r.identifiability_note.substr(
                                          r.identifiability_note.find("motor encoder only:")));
  }
  if (r.status != Status::ok) {
    plog.error("gts identify: " + pb.name + ": did not succeed: " + to_string(r.status) + ": " +
               r.message);
    return 3;
  }
  return 0;
}

const RegisterCommand reg{Command{
    "identify", "Identify plant parameters (backlash k_l, k_r, alpha_l, alpha_r, ...) from logs",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<IdentifyArgs>();
      sub.add_option("problem", args->problem,
                     "identify problem file (YAML); or --log/--plant/--free; neither: the built-in "
                     "synthetic study (paper plant, 20 s PD log, 30-seed Monte Carlo)");
      sub.add_option("--set", args->sets,
                     "override a problem key, e.g. --set identify.free.k_l.initial=0.4 "
                     "(repeatable; the value is YAML)")
          ->allow_extra_args(false);
      sub.add_option("--out", args->out, "output folder (default results/identification/<name>)");
      sub.add_option("--log", args->logs,
                     "log CSV to fit (repeatable: experiments sharing the plant)")
          ->allow_extra_args(false);
      sub.add_option("--plant", args->plant,
                     "YAML with the known plant (a plant: block, e.g. a gts problem file)");
      sub.add_option("--free", args->free,
                     "comma-separated parameters to identify, e.g. k_l,k_r,alpha_l,alpha_r");
      sub.add_option("--validate", args->validate, "held-out log CSV (repeatable): fit % only")
          ->allow_extra_args(false);
      sub.add_option(
             "--column", args->columns,
             "map a log column onto the CSV: MODEL=CSV[,unit=U][,scale=S][,counts_per_rev=N]"
             " (repeatable; = identify.columns.MODEL), e.g. --column t=time_ms,unit=ms "
             "--column theta_m=pos,unit=counts,counts_per_rev=131072 --column "
             "tau=iq_A,unit=A,scale=0.12")
          ->allow_extra_args(false);
      sub.add_flag("--motor-only", args->motor_only,
                   "the logs have no load encoder (= identify.sensors: motor_only): motor-side "
                   "residuals only; unidentifiable parameters flagged, exit 3");
      sub.add_option("--workers", args->workers, kWorkersHelp);
      sub.add_flag("--no-plots", args->no_plots, "skip the PNG plots and their .gp scripts");
      sub.footer(
          "Method: output error with multiple shooting (each log cut into segments whose initial\n"
          "states are parameters, continuity residuals weighted by the logged torque's noise),\n"
          "the open-loop plant (14) integrated by RK4 on ceres::Jet, the smooth deadzone (3)\n"
          "hardened by continuation in rho, a final check on the hard deadzone (2), standard\n"
          "errors from the covariance at the optimum (robust sandwich by default).\n\n"
          "Free parameters: any of the nine. initial: auto (the default) starts J_m, J_l, c_m,\n"
          "c_l from the equation-error fit of the summed equation tau = J_m w_m' + c_m w_m +\n"
          "(J_l w_l' + c_l w_l)/N0 and k_l, k_r, alpha_l, alpha_r from a line per flank of the\n"
          "estimated transmission torque; N0 has no equation-error start (its plant: value or\n"
          "initial:; identifiable from both encoders, test: all nine free within their\n"
          "intervals). With J_l, c_l free the stiffnesses trade off with the load's scale\n"
          "(correlation ~1): their std grows ~60x (results/identification/README.md).\n"
          "Speeds (use_speeds: true | omega_l | omega_m): fitted with their noise estimated from\n"
          "the data (at least the model's own speed error from the torque noise); a requested\n"
          "column missing from a log -> exit 2. With a noisy logged torque an accurate omega_m\n"
          "mostly measures the model's own error: speeds with 1e-4 rad/s noise made the spread\n"
          "1.6-1.9x larger (omega_l alone: no change), exact speeds 0.3-0.7x (README).\n"
          "identify.model: hard_events ends the continuation early (rho.events_switch) and fits\n"
          "the hard deadzone (2) itself with event-located, mode-locked RK4 on Jets\n"
          "(sim/rk4_events.hpp; sub-steps omega_max·h ≤ 0.25): for stiff gears, where the\n"
          "smooth model at the rho needed makes every impact a kink inside a sub-step.\n"
          "Drive logs: --column / identify.columns read an export's own names and units;\n"
          "irregular timestamps are integrated as logged (median dt, jitter and gaps > 1.5x the\n"
          "median: report.json fit_percent[].sampling and a stderr line); --motor-only fits\n"
          "without the load encoder and names what stays identifiable (report.json\n"
          "identifiable; the others value null, status not_identifiable)\n\n"
          "Writes DIR/identified.yaml (a plant: block for gts simulate / gts tune), "
          "DIR/report.json\n"
          "(status, estimates.<name>.{value,std,ci95,...}, correlation, fit_percent, iterations,\n"
          "wall_time, stages), DIR/fit_<k>.csv with fit_<k>.png (measured vs simulated theta_l,\n"
          "theta_m, theta with the gap) and fit_<k>_residuals.png, validate_<k>.* for held-out "
          "logs,\n"
          "DIR/problem.yaml (the problem as run); synthetic studies also DIR/logs/*.csv and\n"
          "DIR/monte_carlo.{csv,json,png} (spread of the estimates vs their standard errors).\n"
          "Progress on stderr (throttled; --quiet, --verbose: gts --help).\n"
          "Exit codes (the table: gts --help, README.md \"Exit codes\"): 2 names a bad log's row\n"
          "and column; 3 here is a status not ok (e.g. not_identifiable: results written, the\n"
          "parameters named).\n\n" +
          identify_keys_help());
      return [args]() { return run_identify(*args); };
    }}};

}  // namespace

}  // namespace gts::cli
