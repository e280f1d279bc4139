// gts identify PROBLEM.yaml [--set key.path=value]... [--out DIR] [--no-plots]
// gts identify --log a.csv [--log b.csv]... --plant known.yaml --free k_l,k_r,alpha_l,alpha_r
//              [--validate c.csv]... [--set identify.key=value]... [--out DIR] [--no-plots]
//
// Everything (problem, plant, every log) is read and checked before anything is written:
// bad input → exit 2, nothing written. The fit's outcome is a status: not ok (e.g.
// not_identifiable) → the valid results are still written, exit 3.
#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "cli/command.hpp"
#include "identify/identify.hpp"
#include "io/csv.hpp"
#include "io/experiment_log.hpp"
#include "io/files.hpp"
#include "io/identify_problem.hpp"
#include "io/plot.hpp"
#include "io/problem.hpp"
#include "io/report.hpp"
#include "model/errors.hpp"

namespace gts::cli {

namespace {

namespace fs = std::filesystem;

struct IdentifyArgs {
  std::string problem;
  std::vector<std::string> sets;
  std::string out;
  std::vector<std::string> logs, validate;
  std::string plant;
  std::string free;
  bool no_plots = false;
};

std::string g(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

// The shorthand as a problem tree: plant from --plant (its `plant:` block, or the whole
// file when it has none), logs and free names from the options; then --set.
IdentifyProblem shorthand_problem(const IdentifyArgs& a) {
  if (a.logs.empty()) throw InputError("gts identify: give a PROBLEM.yaml, or --log with --plant and --free");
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
  const YNode tree = load_yaml_with_overrides(em.c_str(), "(command line; plant from " + a.plant + ")", a.sets);
  return parse_identify_problem(tree, "identify", ".");
}

std::string identified_yaml(const IdentifyProblem& pb, const IdentifyResult& r) {
  std::ostringstream os;
  os.precision(10);
  os << "# gts identify: " << pb.name << " — status " << to_string(r.status) << "\n";
  os << "# " << r.message << "\n";
  os << "# free parameters (value ± std, 95 % interval, " << r.covariance_method << " covariance):\n";
  for (const auto& e : r.estimates) {
    os << "#   " << e.name << " = " << e.value;
    if (std::isfinite(e.std))
      os << " ± " << g(e.std) << "  [" << g(e.ci_low) << ", " << g(e.ci_high) << "]";
    else
      os << "  (not identifiable)";
    os << "\n";
  }
  os << "name: " << pb.name << "_identified\n";
  os << "plant:\n";
  for (int i = 0; i < kNumPlantParams; ++i)
    os << "  " << plant_param_names()[i] << ": " << plant_param(r.plant, i) << "\n";
  return os.str();
}

nlohmann::json report_json(const IdentifyProblem& pb, const IdentifyResult& r,
                           const std::vector<std::string>& fit_files) {
  using nlohmann::json;
  json j;
  j["problem"] = pb.name;
  j["source"] = pb.source;
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  json est = json::object();
  for (const auto& e : r.estimates) {
    json x;
    x["value"] = json_number(e.value);
    x["std"] = json_number(e.std);
    x["ci95"] = json::array({json_number(e.ci_low), json_number(e.ci_high)});
    x["std_model"] = json_number(e.std_model);
    x["std_robust"] = json_number(e.std_robust);
    x["initial"] = json_number(e.initial);
    x["initial_source"] = e.initial_source;
    x["lower"] = json_number(e.lower);
    x["upper"] = json_number(e.upper);
    x["identifiable"] = e.identifiable;
    x["at_bound"] = e.at_bound;
    est[e.name] = x;
  }
  j["estimates"] = est;
  json names = json::array(), corr = json::array();
  for (const auto& e : r.estimates) names.push_back(e.name);
  for (int a = 0; a < r.correlation.rows(); ++a) {
    json row = json::array();
    for (int b = 0; b < r.correlation.cols(); ++b) row.push_back(json_number(r.correlation(a, b)));
    corr.push_back(row);
  }
  j["correlation"] = {{"names", names}, {"matrix", corr}};
  j["covariance_method"] = r.covariance_method;
  j["clusters"] = r.clusters;
  j["not_identifiable"] = r.not_identifiable;
  j["identifiability_note"] = r.identifiability_note;
  json fits = json::object(), fitlist = json::array();
  for (size_t i = 0; i < r.fits.size(); ++i) {
    const LogFit& f = r.fits[i];
    json x;
    x["log"] = f.name;
    x["held_out"] = f.held_out;
    x["theta_l"] = json_number(f.fit_theta_l);
    x["theta_m"] = json_number(f.fit_theta_m);
    x["theta"] = json_number(f.fit_theta);
    x["data"] = fit_files[i];
    if (!f.held_out) {
      x["rms_residual_theta_m"] = json_number(f.rms_theta_m);
      x["rms_residual_theta_l"] = json_number(f.rms_theta_l);
      x["noise_theta_m"] = json_number(f.noise_theta_m);
      x["noise_theta_l"] = json_number(f.noise_theta_l);
      x["torque_noise"] = json_number(f.torque_noise);
      x["torque_noise_relative"] = json_number(f.torque_noise_relative);
      x["samples_per_segment"] = f.samples_per_segment;
      x["segments"] = f.segments;
    }
    x["substeps"] = f.substeps;
    fitlist.push_back(x);
  }
  j["fit_percent"] = fitlist;
  j["iterations"] = r.iterations;
  j["wall_time"] = r.wall_time;
  json st = json::array();
  for (const auto& s : r.stages)
    st.push_back({{"rho", s.rho}, {"iterations", s.iterations}, {"cost", json_number(s.cost)},
                  {"mismatch", json_number(s.mismatch)}, {"termination", s.termination}});
  j["stages"] = st;
  j["hard_model_check"] = {{"rms_smooth", json_number(r.rms_smooth)},
                           {"rms_hard", json_number(r.rms_hard)}};
  j["sigma2"] = json_number(r.sigma2);
  j["num_residuals"] = r.num_residuals;
  j["num_parameters"] = r.num_parameters;
  j["covariance_crosscheck"] = json_number(r.covariance_crosscheck);
  j["equation_error_note"] = r.equation_error_note;
  j["input_hold"] = to_string(pb.options.hold);
  j["plant"] = json::object();
  for (int i = 0; i < kNumPlantParams; ++i) j["plant"][plant_param_names()[i]] = plant_param(r.plant, i);
  return j;
}

void write_fit_csv(const std::string& path, const ExperimentLog& log, const LogFit& f, double N0) {
  std::vector<CsvColumn> c = {{"t", log.t},
                              {"theta_l", log.theta_l},
                              {"theta_l_sim", {}},
                              {"theta_m", log.theta_m},
                              {"theta_m_sim", {}},
                              {"theta", {}},
                              {"theta_sim", {}},
                              {"tau", log.tau},
                              {"seg_res_theta_l", {}},
                              {"seg_res_theta_m", {}}};
  for (size_t k = 0; k < log.size(); ++k) {
    const auto& x = f.simulated[k];
    c[2].values.push_back(x[0]);
    c[4].values.push_back(x[2]);
    c[5].values.push_back(log.theta_m[k] - N0 * log.theta_l[k]);
    c[6].values.push_back(x[2] - N0 * x[0]);
    const bool seg = k < f.segment_prediction.size();
    c[8].values.push_back(seg ? log.theta_l[k] - f.segment_prediction[k][0] : NAN);
    c[9].values.push_back(seg ? log.theta_m[k] - f.segment_prediction[k][2] : NAN);
  }
  write_csv(path, c, {"gts identify: " + log.name + " measured vs free-run simulation (hard model)"});
}

// Time window around the first full crossing of the gap by the measured θ (from one
// flank to the other), for a zoomed panel; none when θ never crosses.
std::optional<std::pair<double, double>> crossing_window(const ExperimentLog& log,
                                                         const PlantParams& p) {
  int side = 0;
  size_t last = 0;
  for (size_t k = 0; k < log.size(); ++k) {
    const double th = log.theta_m[k] - p.N0 * log.theta_l[k];
    const int s = th >= p.alpha_r ? 1 : (th <= -p.alpha_l ? -1 : 0);
    if (s == 0) continue;
    if (side != 0 && s != side) {
      const double span = log.t[k] - log.t[last];
      const double mid = 0.5 * (log.t[k] + log.t[last]);
      const double half = std::max(3.0 * span, 10.0 * (log.t[1] - log.t[0]));
      return std::make_pair(mid - half, mid + half);
    }
    side = s;
    last = k;
  }
  return std::nullopt;
}

std::vector<PlotSpec> fit_plots(const std::string& stem, const std::string& label,
                                const PlantParams& p, bool has_segments,
                                const std::optional<std::pair<double, double>>& zoom) {
  const std::string data = stem + ".csv";
  const std::string who = plot_literal(label);
  std::vector<PlotSpec> plots;
  {
    PlotSpec s{stem, "Measured vs simulated (identified plant, hard deadzone) — " + who, data, {}, 900, 1050};
    PlotPanel l;
    l.xlabel = "t [s]";
    l.ylabel = "θ_l [rad]";
    l.series.push_back({"t", "theta_l", "measured θ_l", "lines", 2.5, "#999999", "", ""});
    l.series.push_back({"t", "theta_l_sim", "simulated θ_l", "lines", 1.2, "#1f77b4", "", ""});
    PlotPanel m;
    m.xlabel = "t [s]";
    m.ylabel = "θ_m [rad]";
    m.series.push_back({"t", "theta_m", "measured θ_m", "lines", 2.5, "#999999", "", ""});
    m.series.push_back({"t", "theta_m_sim", "simulated θ_m", "lines", 1.2, "#2ca02c", "", ""});
    PlotPanel th;
    th.title = "θ = θ_m − N_0 θ_l";
    th.xlabel = "t [s]";
    th.ylabel = "θ [rad]";
    th.series.push_back({"t", "theta", "measured θ", "lines", 2.5, "#999999", "", ""});
    th.series.push_back({"t", "theta_sim", "simulated θ", "lines", 1.2, "#9467bd", "", ""});
    th.band = std::make_pair(-p.alpha_l, p.alpha_r);
    th.band_title = "identified gap (−α_l, α_r)";
    s.panels = {l, m, th};
    if (zoom) {
      PlotPanel z = th;
      z.title = "zoom on the first crossing of the gap";
      z.series[0].style = "linespoints";
      z.xrange = zoom;
      const double w = std::max(p.alpha_l + p.alpha_r, 1e-12);
      z.yrange = std::make_pair(-p.alpha_l - 2.0 * w, p.alpha_r + 2.0 * w);
      z.hlines.push_back({p.alpha_r, "α_r = " + g(p.alpha_r) + " rad", "#d62728", "2"});
      z.hlines.push_back({-p.alpha_l, "−α_l = −" + g(p.alpha_l) + " rad", "#ff7f0e", "2"});
      z.band_title.clear();
      s.panels.push_back(z);
      s.height = 1350;
    }
    plots.push_back(s);
  }
  {
    PlotSpec s{stem + "_residuals", "Residuals — " + who, data, {}, 900, 800};
    if (has_segments) {
      PlotPanel r;
      r.title = "multiple-shooting residuals (what the fit minimises)";
      r.xlabel = "t [s]";
      r.ylabel = "measured − model [rad]";
      r.series.push_back({"t", "seg_res_theta_m", "θ_m", "lines", 1.0, "#2ca02c", "", ""});
      r.series.push_back({"t", "seg_res_theta_l", "θ_l", "lines", 1.0, "#1f77b4", "", ""});
      s.panels.push_back(r);
    }
    PlotPanel f;
    f.title = "free-run simulation error";
    f.xlabel = "t [s]";
    f.ylabel = "measured − simulated [rad]";
    f.series.push_back({"t", "(column(\"theta_m\") - column(\"theta_m_sim\"))", "θ_m", "lines", 1.0, "#2ca02c", "", ""});
    f.series.push_back({"t", "(column(\"theta_l\") - column(\"theta_l_sim\"))", "θ_l", "lines", 1.0, "#1f77b4", "", ""});
    f.series.push_back({"t", "(column(\"theta\") - column(\"theta_sim\"))", "θ", "lines", 1.0, "#9467bd", "", ""});
    s.panels.push_back(f);
    plots.push_back(s);
  }
  return plots;
}

int run_identify(const IdentifyArgs& a) {
  // 1. Parse and read everything; nothing is written before this block completes.
  IdentifyProblem pb;
  if (!a.problem.empty()) {
    if (!a.logs.empty() || !a.plant.empty() || !a.free.empty() || !a.validate.empty())
      throw InputError("gts identify: give either PROBLEM.yaml or --log/--plant/--free, not both");
    pb = load_identify_problem(a.problem, a.sets);
  } else {
    pb = shorthand_problem(a);
  }
  std::vector<ExperimentLog> logs, held;
  for (const auto& f : pb.logs) logs.push_back(read_experiment_log(f, pb.use_speeds));
  for (const auto& f : pb.validate) held.push_back(read_experiment_log(f, false));
  const std::string out =
      a.out.empty() ? (fs::path("results") / "identify" / pb.name).string() : a.out;
  {
    std::error_code ec;
    if (fs::exists(out, ec) && !fs::is_directory(out, ec))
      throw InputError("--out " + out + ": exists and is not a folder");
  }

  // 2. Identify.
  std::cerr << "gts identify: " << pb.name << ": " << logs.size() << " log(s), "
            << pb.options.free.size() << " free parameter(s), input " << to_string(pb.options.hold)
            << " ..." << std::endl;
  pb.options.progress = [](const std::string& line) { std::cerr << line << std::endl; };
  const IdentifyResult r = identify(logs, pb.options, held);

  // 3. Write.
  make_dirs(out);
  std::vector<std::string> written, fit_files;
  for (size_t i = 0; i < r.fits.size(); ++i) {
    const ExperimentLog& log = i < logs.size() ? logs[i] : held[i - logs.size()];
    const std::string stem =
        (r.fits[i].held_out ? "validate_" + std::to_string(i - logs.size() + 1)
                            : "fit_" + std::to_string(i + 1));
    write_fit_csv((fs::path(out) / (stem + ".csv")).string(), log, r.fits[i], r.plant.N0);
    fit_files.push_back(stem + ".csv");
    written.push_back(stem + ".csv");
    for (const auto& spec : fit_plots(stem, log.name, r.plant, !r.fits[i].held_out,
                                      crossing_window(log, r.plant))) {
      if (a.no_plots) {
        for (const char* ext : {".png", ".gp"}) fs::remove(fs::path(out) / (spec.name + ext));
        continue;
      }
      const PlotOutcome o = write_plot(out, spec);
      written.push_back(spec.name + (o == PlotOutcome::drawn ? ".png" : ".gp"));
    }
  }
  write_file_atomic((fs::path(out) / "identified.yaml").string(), identified_yaml(pb, r));
  write_json((fs::path(out) / "report.json").string(), report_json(pb, r, fit_files));
  written.insert(written.begin(), {"identified.yaml", "report.json"});

  std::ostringstream done;
  done << "gts identify: " << pb.name << ": status " << to_string(r.status) << ", "
       << r.iterations << " iterations, " << g(r.wall_time) << " s;";
  for (const auto& e : r.estimates)
    done << " " << e.name << " = " << g(e.value) << " ± " << g(e.std) << ";";
  done << " wrote " << out << "/{";
  for (size_t i = 0; i < written.size(); ++i) done << (i ? "," : "") << written[i];
  done << "}";
  std::cerr << done.str() << std::endl;
  if (r.status != Status::ok) {
    std::cerr << "gts identify: " << pb.name << ": did not succeed: " << to_string(r.status) << ": "
              << r.message << std::endl;
    return 3;
  }
  return 0;
}

const RegisterCommand reg{Command{
    "identify",
    "Identify plant parameters (backlash k_l, k_r, alpha_l, alpha_r, ...) from logs",
    [](CLI::App& sub) -> std::function<int()> {
      auto args = std::make_shared<IdentifyArgs>();
      sub.add_option("problem", args->problem, "identify problem file (YAML); or use --log/--plant/--free");
      sub.add_option("--set", args->sets,
                     "override a problem key, e.g. --set identify.free.k_l.initial=0.4 "
                     "(repeatable; the value is YAML)")
          ->allow_extra_args(false);
      sub.add_option("--out", args->out, "output folder (default results/identify/<name>)");
      sub.add_option("--log", args->logs, "log CSV to fit (repeatable: experiments sharing the plant)")
          ->allow_extra_args(false);
      sub.add_option("--plant", args->plant,
                     "YAML with the known plant (a plant: block, e.g. a gts problem file)");
      sub.add_option("--free", args->free, "comma-separated parameters to identify, e.g. k_l,k_r,alpha_l,alpha_r");
      sub.add_option("--validate", args->validate, "held-out log CSV (repeatable): fit % only")
          ->allow_extra_args(false);
      sub.add_flag("--no-plots", args->no_plots, "skip the PNG plots and their .gp scripts");
      sub.footer(
          "Method: output error with multiple shooting (each log cut into segments whose initial\n"
          "states are parameters, continuity residuals weighted by the logged torque's noise),\n"
          "the open-loop plant (14) integrated by RK4 on ceres::Jet, the smooth deadzone (3)\n"
          "hardened by continuation in rho, a final check on the hard deadzone (2), standard\n"
          "errors from the covariance at the optimum (robust sandwich by default).\n\n"
          "Writes DIR/identified.yaml (a plant: block for gts simulate / gts tune), DIR/report.json\n"
          "(status, estimates.<name>.{value,std,ci95,...}, correlation, fit_percent, iterations,\n"
          "wall_time, stages), DIR/fit_<k>.csv with fit_<k>.png (measured vs simulated theta_l,\n"
          "theta_m, theta with the gap) and fit_<k>_residuals.png, validate_<k>.* for held-out logs.\n"
          "Progress on stderr. Exit codes: 0 ok, 2 bad input (nothing written; a bad log names its\n"
          "row and column), 3 not ok (e.g. not_identifiable: results written, the parameters named).\n\n" +
          identify_keys_help());
      return [args]() { return run_identify(*args); };
    }}};

}  // namespace

}  // namespace gts::cli
