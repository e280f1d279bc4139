#include "report/identify_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>

#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/plot.hpp"
#include "io/report.hpp"

namespace gts {

namespace fs = std::filesystem;

std::string g6(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

std::string identified_yaml(const IdentifyProblem& pb, const IdentifyResult& r) {
  std::ostringstream os;
  os.precision(10);
  os << "# gts identify: " << pb.name << " — status " << to_string(r.status) << "\n";
  os << "# " << r.message << "\n";
  os << "# free parameters (value ± std, 95 % interval, " << r.covariance_method
     << " covariance):\n";
  for (const auto& e : r.estimates) {
    os << "#   " << e.name << " = " << e.value;
    if (!e.identifiable)
      os << "  NOT IDENTIFIABLE from these logs: where the fit stopped, not an estimate";
    else if (std::isfinite(e.std))
      os << " ± " << g6(e.std) << "  [" << g6(e.ci_low) << ", " << g6(e.ci_high) << "]";
    else
      os << "  (not identifiable)";
    os << "\n";
  }
  os << "# backlash detected: " << r.backlash.note << "\n";
  if (r.coulomb_comparison.performed)
    os << "# Coulomb friction: " << r.coulomb_comparison.note << "\n";
  os << "name: " << pb.name << "_identified\n";
  os << "plant:\n";
  for (int i = 0; i < kNumAllPlantParams; ++i) {
    if (!plant_param_listed(r.plant, i)) continue;
    os << "  " << plant_param_names()[i] << ": " << plant_param(r.plant, i);
    for (const auto& e : r.estimates)
      if (e.name == plant_param_names()[i] && !e.identifiable) os << "  # NOT IDENTIFIABLE";
    os << "\n";
  }
  return os.str();
}

nlohmann::json identify_report_json(const IdentifyProblem& pb, const IdentifyResult& r,
                                    const std::vector<std::string>& fit_files,
                                    const PlantParams* truth) {
  using nlohmann::json;
  json j;
  j["problem"] = pb.name;
  j["source"] = pb.source;
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  json est = json::object();
  for (const auto& e : r.estimates) {
    json x;
    // Not identifiable: no value passed off as an estimate (value null; where the fit
    // stopped is value_at_stop).
    // "estimated" only from a fit that succeeded; else the fit's status (not_converged, ...).
    x["status"] = !e.identifiable          ? "not_identifiable"
                  : r.status == Status::ok ? "estimated"
                                           : to_string(r.status);
    x["value"] = e.identifiable ? json_number(e.value) : json();
    if (!e.identifiable) x["value_at_stop"] = json_number(e.value);
    x["std"] = json_number(e.std);
    x["ci95"] = json::array({json_number(e.ci_low), json_number(e.ci_high)});
    x["std_model"] = json_number(e.std_model);
    x["std_robust"] = json_number(e.std_robust);
    if (std::isfinite(e.std_bootstrap)) {
      x["std_bootstrap"] = json_number(e.std_bootstrap);
      x["ci95_basic"] = json::array({json_number(e.ci_basic_low), json_number(e.ci_basic_high)});
    }
    x["initial"] = json_number(e.initial);
    x["initial_source"] = e.initial_source;
    x["lower"] = json_number(e.lower);
    x["upper"] = json_number(e.upper);
    x["identifiable"] = e.identifiable;
    x["at_bound"] = e.at_bound;
    if (truth) {
      const double t = plant_param(*truth, plant_param_index(e.name));
      x["truth"] = t;
      x["error_relative"] = json_number((e.value - t) / t);
      x["z"] = json_number((e.value - t) / e.std);
      x["ci95_covers_truth"] =
          std::isfinite(e.std) ? json(e.ci_low <= t && t <= e.ci_high) : json();
    }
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
  if (r.covariance_method == "bootstrap") {
    json b;
    b["samples"] = r.bootstrap_samples;
    b["failures"] = r.bootstrap_failures;
    b["seed"] = r.bootstrap_seed;
    b["wall_time"] = r.bootstrap_wall_time;
    b["method"] =
        "linearised parametric bootstrap (one Gauss-Newton step per sample); ci95 = value +- "
        "1.96 std, ci95_basic = the basic bootstrap interval";
    auto arr = [](const std::vector<double>& v) {
      json a = json::array();
      for (double x : v) a.push_back(json_number(x));
      return a;
    };
    b["quantum_theta_m"] = arr(r.bootstrap_quantum_theta_m);
    b["quantum_theta_l"] = arr(r.bootstrap_quantum_theta_l);
    b["dither_theta_m"] = arr(r.bootstrap_dither_theta_m);
    b["dither_theta_l"] = arr(r.bootstrap_dither_theta_l);
    j["bootstrap"] = b;
  }
  j["not_identifiable"] = r.not_identifiable;
  json subset = json::array();
  for (const auto& e : r.estimates)
    if (e.identifiable) subset.push_back(e.name);
  j["identifiable"] = subset;
  j["sensors"] = r.motor_only ? "motor_only" : "both";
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
    if (i < fit_files.size()) x["data"] = fit_files[i];  // none from the Python module
    if (!f.held_out) {
      x["rms_residual_theta_m"] = json_number(f.rms_theta_m);
      x["rms_residual_theta_l"] = json_number(f.rms_theta_l);
      x["noise_theta_m"] = json_number(f.noise_theta_m);
      x["noise_theta_l"] = json_number(f.noise_theta_l);
      if (f.noise_omega_m > 0) x["noise_omega_m"] = json_number(f.noise_omega_m);
      if (f.noise_omega_l > 0) x["noise_omega_l"] = json_number(f.noise_omega_l);
      x["torque_noise"] = json_number(f.torque_noise);
      x["torque_noise_relative"] = json_number(f.torque_noise_relative);
      x["samples_per_segment"] = f.samples_per_segment;
      x["segments"] = f.segments;
    }
    x["substeps"] = f.substeps;
    x["motor_only"] = f.motor_only;
    json gaps = json::array();
    for (const auto& g : f.sampling.gap_list)
      gaps.push_back({{"row", g.row + 1}, {"t", g.t}, {"dt", g.dt}});
    x["sampling"] = {{"samples", f.sampling.samples},
                     {"median_dt", json_number(f.sampling.median_dt)},
                     {"min_dt", json_number(f.sampling.min_dt)},
                     {"max_dt", json_number(f.sampling.max_dt)},
                     {"jitter_percent", json_number(f.sampling.jitter_percent)},
                     {"gap_factor", f.sampling.gap_factor},
                     {"gaps", f.sampling.gaps},
                     {"gap_time", json_number(f.sampling.gap_time)},
                     {"gap_list", gaps},
                     {"integration", "on the timestamps as logged (no resampling)"}};
    fitlist.push_back(x);
  }
  j["fit_percent"] = fitlist;
  j["iterations"] = r.iterations;
  j["wall_time"] = r.wall_time;
  json st = json::array();
  for (const auto& s : r.stages)
    st.push_back({{"rho", s.rho},
                  {"iterations", s.iterations},
                  {"cost", json_number(s.cost)},
                  {"mismatch", json_number(s.mismatch)},
                  {"model", s.hard_events ? "hard_events" : "smooth"},
                  {"termination", s.termination}});
  j["stages"] = st;
  j["hard_model_check"] = {{"rms_smooth", json_number(r.rms_smooth)},
                           {"rms_hard", json_number(r.rms_hard)}};
  j["sigma2"] = json_number(r.sigma2);
  j["num_residuals"] = r.num_residuals;
  j["num_parameters"] = r.num_parameters;
  j["covariance_crosscheck"] = json_number(r.covariance_crosscheck);
  j["equation_error_note"] = r.equation_error_note;
  j["input_hold"] = to_string(r.hold_choice.chosen);
  {
    const HoldChoice& h = r.hold_choice;
    json names = json::object();
    for (size_t i = 0; i < h.alternative_names.size(); ++i)
      names[h.alternative_names[i]] = json_number(h.alternative_values[i]);
    j["input_hold_choice"] = {{"requested", h.automatic ? "auto" : to_string(h.chosen)},
                              {"chosen", to_string(h.chosen)},
                              {"method", h.method},
                              {"repeated_torque_fraction", json_number(h.repeated_fraction)},
                              {"score_linear", json_number(h.score_linear)},
                              {"score_zoh", json_number(h.score_zoh)},
                              {"delta", json_number(h.delta)},
                              {"alternative_estimates", names},
                              {"note", h.note}};
  }
  const BacklashDetection& d = r.backlash;
  j["backlash"] = {{"tested", d.tested},
                   {"detected", d.detected},
                   {"width", json_number(d.width)},
                   {"std", json_number(d.std)},
                   {"ci95", json::array({json_number(d.ci_low), json_number(d.ci_high)})},
                   {"note", d.note}};
  if (r.coulomb_comparison.performed) {
    const CoulombComparison& c = r.coulomb_comparison;
    auto score = [](const ModelScore& m) {
      json est = json::object();
      for (size_t i = 0; i < m.names.size(); ++i) est[m.names[i]] = json_number(m.values[i]);
      return json{{"status", m.status},
                  {"neg2_log_likelihood", json_number(m.neg2_log_likelihood)},
                  {"parameters", m.parameters},
                  {"residuals", m.residuals},
                  {"aic", json_number(m.aic)},
                  {"bic", json_number(m.bic)},
                  {"estimates", est}};
    };
    j["coulomb_comparison"] = {{"chosen", c.chosen},
                               {"criterion", "bic"},
                               {"delta_bic", json_number(c.delta_bic)},
                               {"delta_aic", json_number(c.delta_aic)},
                               {"coulomb", score(c.coulomb)},
                               {"no_coulomb", score(c.no_coulomb)},
                               {"note", c.note}};
  }
  j["model"] = to_string(pb.options.model);
  j["plant"] = json::object();
  for (int i = 0; i < kNumAllPlantParams; ++i)
    if (plant_param_listed(r.plant, i))
      j["plant"][plant_param_names()[i]] = plant_param(r.plant, i);
  return j;
}

namespace {

// The unit of a plant parameter (the problem files' units, ASCII as in the CSV units line).
std::string plant_param_unit(const std::string& name) {
  static const std::array<const char*, kNumAllPlantParams> u = {
      "kg*m^2", "kg*m^2", "N*m*s/rad", "N*m*s/rad", "1",   "N*m/rad",  "N*m/rad", "rad",
      "rad",    "N*m",    "N*m",       "rad/s",     "rad", "N*m/unit", "N*m"};
  const int i = plant_param_index(name);
  return i < 0 ? "" : u[size_t(i)];
}

void write_fit_csv(const std::string& path, const ExperimentLog& log, const LogFit& f, double N0) {
  std::vector<CsvColumn> c = {{"t", "s", log.t},          {"theta_l", "rad", log.theta_l},
                              {"theta_l_sim", "rad"},     {"theta_m", "rad", log.theta_m},
                              {"theta_m_sim", "rad"},     {"theta", "rad"},
                              {"theta_sim", "rad"},       {"tau", "N*m", log.tau},
                              {"seg_res_theta_l", "rad"}, {"seg_res_theta_m", "rad"}};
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
  // 10 significant digits (1e-10 rad at 1 rad: far below any encoder), half the size of the
  // round-trip format: these files feed the plots, the logs themselves keep full precision.
  write_csv(path, c,
            {"gts identify: " + log.name +
             " measured vs free-run simulation (hard model); seg_res_*: multiple-shooting "
             "residuals"},
            10);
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

// The legend of every fit panel sits below it (on the data it hid the peaks), and the free
// run's fit % (identify.hpp LogFit, as MATLAB's compare) is in its entry.
std::vector<PlotSpec> fit_plots(const std::string& stem, const std::string& label,
                                const PlantParams& p, const LogFit& fit,
                                const std::optional<std::pair<double, double>>& zoom) {
  const std::string data = stem + ".csv";
  const std::string who = plot_literal(label);
  const bool has_segments = !fit.held_out;
  auto fit_entry = [](const std::string& what, double pct) {
    std::ostringstream os;
    os << "simulated " << what << " (fit " << std::fixed << std::setprecision(2) << pct << " %)";
    return os.str();
  };
  const std::string below = "below horizontal";
  std::vector<PlotSpec> plots;
  {
    PlotSpec s{stem, "Measured vs simulated (identified plant, hard deadzone) — " + who,
               data, {},
               900,  1150};
    PlotPanel l;
    l.xlabel = "t [s]";
    l.ylabel = "θ_l [rad]";
    l.series.push_back({"t", "theta_l", "measured θ_l", "lines", 2.5, "#999999", "", ""});
    l.series.push_back(
        {"t", "theta_l_sim", fit_entry("θ_l", fit.fit_theta_l), "lines", 1.2, "#1f77b4", "", ""});
    l.key = below;
    PlotPanel m;
    m.xlabel = "t [s]";
    m.ylabel = "θ_m [rad]";
    m.series.push_back({"t", "theta_m", "measured θ_m", "lines", 2.5, "#999999", "", ""});
    m.series.push_back(
        {"t", "theta_m_sim", fit_entry("θ_m", fit.fit_theta_m), "lines", 1.2, "#2ca02c", "", ""});
    m.key = below;
    PlotPanel th;
    th.title = "θ = θ_m − N_0 θ_l";
    th.xlabel = "t [s]";
    th.ylabel = "θ [rad]";
    th.series.push_back({"t", "theta", "measured θ", "lines", 2.5, "#999999", "", ""});
    th.series.push_back(
        {"t", "theta_sim", fit_entry("θ", fit.fit_theta), "lines", 1.2, "#9467bd", "", ""});
    th.key = below;
    th.band = std::make_pair(-p.alpha_l, p.alpha_r);
    th.band_title = "identified gap (−α_l, α_r)";
    s.panels = {l, m, th};
    if (zoom) {
      PlotPanel z = th;
      z.title = "zoom on the first crossing of the gap (a reversal: contact changes flank)";
      z.series[0].style = "linespoints";
      z.xrange = zoom;
      const double w = std::max(p.alpha_l + p.alpha_r, 1e-12);
      z.yrange = std::make_pair(-p.alpha_l - 2.0 * w, p.alpha_r + 2.0 * w);
      z.hlines.push_back({p.alpha_r, "α_r = " + g6(p.alpha_r) + " rad", "#d62728", "2"});
      z.hlines.push_back({-p.alpha_l, "−α_l = −" + g6(p.alpha_l) + " rad", "#ff7f0e", "2"});
      z.band_title.clear();
      z.key = "outside right top vertical";  // four entries: beside the zoom, not below it
      s.panels.push_back(z);
      s.height = 1500;
    }
    plots.push_back(s);
  }
  {
    PlotSpec s{stem + "_residuals", "Residuals — " + who, data, {}, 900, 860};
    if (has_segments) {
      PlotPanel r;
      r.title = "multiple-shooting residuals (what the fit minimises)";
      r.xlabel = "t [s]";
      r.ylabel = "measured − model [rad]";
      r.series.push_back({"t", "seg_res_theta_m", "θ_m", "lines", 1.0, "#2ca02c", "", ""});
      r.series.push_back({"t", "seg_res_theta_l", "θ_l", "lines", 1.0, "#1f77b4", "", ""});
      r.key = below;
      s.panels.push_back(r);
    }
    PlotPanel f;
    f.title = "free-run simulation error";
    f.xlabel = "t [s]";
    f.ylabel = "measured − simulated [rad]";
    f.series.push_back({"t", "(column(\"theta_m\") - column(\"theta_m_sim\"))", "θ_m", "lines", 1.0,
                        "#2ca02c", "", ""});
    f.series.push_back({"t", "(column(\"theta_l\") - column(\"theta_l_sim\"))", "θ_l", "lines", 1.0,
                        "#1f77b4", "", ""});
    f.series.push_back(
        {"t", "(column(\"theta\") - column(\"theta_sim\"))", "θ", "lines", 1.0, "#9467bd", "", ""});
    f.key = below;
    s.panels.push_back(f);
    plots.push_back(s);
  }
  return plots;
}

}  // namespace

std::vector<std::string> write_fit_outputs(const std::string& out,
                                           const std::vector<ExperimentLog>& logs,
                                           const std::vector<ExperimentLog>& held,
                                           const IdentifyResult& r, bool no_plots,
                                           std::vector<std::string>& written) {
  std::vector<std::string> files;
  for (size_t i = 0; i < r.fits.size(); ++i) {
    const ExperimentLog& given = i < logs.size() ? logs[i] : held[i - logs.size()];
    // Motor only: the load encoder's columns are written as NaN (nothing measured).
    ExperimentLog filled;
    if (given.motor_only()) {
      filled = given;
      filled.theta_l.assign(given.size(), NAN);
    }
    const ExperimentLog& log = given.motor_only() ? filled : given;
    const std::string stem = r.fits[i].held_out ? "validate_" + std::to_string(i - logs.size() + 1)
                                                : "fit_" + std::to_string(i + 1);
    write_fit_csv((fs::path(out) / (stem + ".csv")).string(), log, r.fits[i], r.plant.N0);
    files.push_back(stem + ".csv");
    written.push_back(stem + ".csv");
    for (const auto& spec :
         fit_plots(stem, log.name, r.plant, r.fits[i], crossing_window(log, r.plant))) {
      if (no_plots) {
        for (const char* ext : {".png", ".gp"}) fs::remove(fs::path(out) / (spec.name + ext));
        continue;
      }
      const PlotOutcome o = write_plot(out, spec);
      written.push_back(spec.name + (o == PlotOutcome::drawn ? ".png" : ".gp"));
    }
  }
  return files;
}

nlohmann::json write_monte_carlo(const std::string& out, const PlantParams& truth,
                                 const std::vector<MonteCarloRun>& runs, bool no_plots,
                                 std::vector<std::string>& written) {
  using nlohmann::json;
  json summary;
  if (runs.empty()) return summary;
  // The parameters of the run with the most (with compare_coulomb a seed whose choice is the
  // model without Coulomb friction has no T_cm, T_cl: NaN in its row, not in the statistics).
  const std::vector<ParameterEstimate>* most = &runs.front().result.estimates;
  for (const auto& run : runs)
    if (run.result.estimates.size() > most->size()) most = &run.result.estimates;
  const auto& first = *most;
  const size_t P = first.size();
  auto find = [](const IdentifyResult& r, const std::string& name) -> const ParameterEstimate* {
    for (const auto& e : r.estimates)
      if (e.name == name) return &e;
    return nullptr;
  };
  // One row per seed: status, detection, model choice, then per parameter value, std,
  // std_model, std_robust, z.
  std::vector<CsvColumn> cols = {{"seed", "1"},
                                 {"ok", "1"},
                                 {"iterations", "1"},
                                 {"wall_time", "s"},
                                 {"backlash_detected", "1"},
                                 {"coulomb_chosen", "1"},
                                 {"hold_zoh", "1"}};
  constexpr size_t kC = 7;  // columns before the parameters'
  int n_detected = 0, n_coulomb = 0, n_compared = 0, n_auto_hold = 0, n_zoh = 0;
  for (const auto& e : first)
    for (const char* k : {"", "_std", "_std_model", "_std_robust", "_z"})
      cols.emplace_back(e.name + k, *k == '\0' || k[1] == 's' ? plant_param_unit(e.name) : "1");
  int n_ok = 0;
  for (const auto& run : runs) {
    const IdentifyResult& r = run.result;
    const bool ok = r.status == Status::ok;
    n_ok += ok;
    cols[0].values.push_back(double(run.seed));
    cols[1].values.push_back(ok ? 1.0 : 0.0);
    cols[2].values.push_back(r.iterations);
    cols[3].values.push_back(r.wall_time);
    cols[4].values.push_back(r.backlash.detected ? 1.0 : 0.0);
    const bool compared = r.coulomb_comparison.performed;
    const bool coulomb = compared && r.coulomb_comparison.chosen == "coulomb";
    cols[5].values.push_back(compared ? (coulomb ? 1.0 : 0.0) : NAN);
    n_detected += r.backlash.detected, n_compared += compared, n_coulomb += coulomb;
    // input_hold auto: 1 when zoh was chosen, 0 linear (NaN: the hold was given).
    const bool zoh = r.hold_choice.chosen == InputHold::zoh;
    cols[6].values.push_back(r.hold_choice.automatic ? (zoh ? 1.0 : 0.0) : NAN);
    n_auto_hold += r.hold_choice.automatic, n_zoh += r.hold_choice.automatic && zoh;
    for (size_t i = 0; i < P; ++i) {
      const ParameterEstimate* e = find(r, first[i].name);
      const double t = plant_param(truth, plant_param_index(first[i].name));
      cols[kC + 5 * i].values.push_back(e ? e->value : NAN);
      cols[kC + 1 + 5 * i].values.push_back(e ? e->std : NAN);
      cols[kC + 2 + 5 * i].values.push_back(e ? e->std_model : NAN);
      cols[kC + 3 + 5 * i].values.push_back(e ? e->std_robust : NAN);
      cols[kC + 4 + 5 * i].values.push_back(e ? (e->value - t) / e->std : NAN);
    }
  }
  write_csv((fs::path(out) / "monte_carlo.csv").string(), cols,
            {"gts identify: Monte Carlo over sensor seeds (synthetic experiment); z = (value - "
             "truth)/std"});
  written.push_back("monte_carlo.csv");
  summary["runs"] = runs.size();
  summary["runs_ok"] = n_ok;
  summary["backlash_detected"] = n_detected;
  if (n_compared > 0) summary["coulomb_chosen"] = n_coulomb;
  if (n_auto_hold > 0) summary["hold_zoh_chosen"] = n_zoh;
  json params = json::object();
  for (size_t i = 0; i < P; ++i) {
    const std::string& name = first[i].name;
    const double t = plant_param(truth, plant_param_index(name));
    double m = 0, m2 = 0, s_std = 0, s_model = 0, s_robust = 0, worst = 0;
    int cover = 0, cover_model = 0, cover_robust = 0, cover_basic = 0, n = 0, n_robust = 0;
    for (const auto& run : runs) {
      const ParameterEstimate* found = find(run.result, name);
      if (run.result.status != Status::ok || !found) continue;
      const auto& e = *found;
      m += e.value, m2 += e.value * e.value, s_std += e.std, s_model += e.std_model, ++n;
      if (std::isfinite(e.std_robust)) s_robust += e.std_robust, ++n_robust;
      cover += e.ci_low <= t && t <= e.ci_high;  // the reported interval
      if (std::isfinite(e.ci_basic_low)) cover_basic += e.ci_basic_low <= t && t <= e.ci_basic_high;
      cover_model += std::abs(e.value - t) <= 1.96 * e.std_model;
      cover_robust += std::abs(e.value - t) <= 1.96 * e.std_robust;
      worst = std::max(worst, std::abs(e.value - t) / t);
    }
    if (n == 0) continue;
    m /= n;
    const double spread = n > 1 ? std::sqrt(std::max(0.0, (m2 - n * m * m) / (n - 1))) : NAN;
    json x;
    x["truth"] = t;
    x["mean"] = m;
    x["bias_relative"] = (m - t) / t;
    x["spread"] = json_number(spread);
    x["mean_std"] = s_std / n;
    x["spread_over_std"] = json_number(spread / (s_std / n));
    x["coverage95"] = double(cover) / n;
    x["mean_std_model"] = s_model / n;
    x["spread_over_std_model"] = json_number(spread / (s_model / n));
    x["coverage95_model"] = double(cover_model) / n;
    // The sandwich is unavailable with fewer than 4·(free) clusters (uncertainty.hpp).
    x["mean_std_robust"] = n_robust ? json_number(s_robust / n_robust) : json();
    x["coverage95_robust"] = n_robust ? json(double(cover_robust) / n_robust) : json();
    if (std::isfinite(first[i].ci_basic_low))
      x["coverage95_bootstrap_basic"] = double(cover_basic) / n;
    x["max_error_relative"] = worst;
    params[name] = x;
  }
  summary["parameters"] = params;
  write_json((fs::path(out) / "monte_carlo.json").string(), summary);
  written.push_back("monte_carlo.json");
  if (!no_plots) {
    PlotSpec s{"monte_carlo",
               "Monte Carlo over sensor seeds: z = (estimate − truth)/std",
               "monte_carlo.csv",
               {},
               900,
               550};
    PlotPanel pn;
    pn.xlabel = "sensor seed";
    pn.ylabel = "z [-]";
    const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                            "#8c564b", "#e377c2", "#7f7f7f", "#17becf"};
    for (size_t i = 0; i < P; ++i)
      pn.series.push_back({"seed", first[i].name + "_z", plot_literal(first[i].name), "linespoints",
                           1.0, colors[i % 9], "", ""});
    pn.hlines.push_back({1.96, "±1.96 (95 % interval)", "#555555", "2"});
    pn.hlines.push_back({-1.96, "", "#555555", "2"});
    pn.yrange = std::make_pair(-4.0, 4.0);
    s.panels.push_back(pn);
    const PlotOutcome o = write_plot(out, s);
    written.push_back(std::string("monte_carlo") + (o == PlotOutcome::drawn ? ".png" : ".gp"));
  }
  return summary;
}

std::vector<std::string> write_identify_outputs(
    const std::string& dir, const IdentifyProblem& pb, const std::string& problem_yaml,
    const std::vector<ExperimentLog>& logs, const std::vector<ExperimentLog>& held,
    const IdentifyResult& r, const std::vector<MonteCarloRun>& mc, const SimulatedExperiment* train,
    const SimulatedExperiment* heldout, bool no_plots) {
  std::vector<std::string> written = {"identified.yaml", "report.json", "problem.yaml"};
  if (train) {
    make_dirs((fs::path(dir) / "logs").string());
    write_sensor_log((fs::path(dir) / "logs" / "train.csv").string(),
                     sample_sensor(train->res.traj, train->pf.sensor, train->pf.sim.plant),
                     sensor_log_metadata(train->pf), train->pf.sensor, train->pf.sim.plant);
    written.push_back("logs/train.csv");
    if (heldout) {
      write_sensor_log((fs::path(dir) / "logs" / "validate.csv").string(),
                       sample_sensor(heldout->res.traj, heldout->pf.sensor, heldout->pf.sim.plant),
                       sensor_log_metadata(heldout->pf), heldout->pf.sensor, heldout->pf.sim.plant);
      written.push_back("logs/validate.csv");
    }
  }
  const std::vector<std::string> fit_files =
      write_fit_outputs(dir, logs, held, r, no_plots, written);
  const PlantParams* truth = train ? &train->pf.sim.plant : nullptr;
  nlohmann::json report = identify_report_json(pb, r, fit_files, truth);
  if (!mc.empty()) report["monte_carlo"] = write_monte_carlo(dir, *truth, mc, no_plots, written);
  write_file_atomic((fs::path(dir) / "identified.yaml").string(), identified_yaml(pb, r));
  write_json((fs::path(dir) / "report.json").string(), report);
  write_file_atomic((fs::path(dir) / "problem.yaml").string(), problem_yaml);
  return written;
}

}  // namespace gts
