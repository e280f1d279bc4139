#include "report/simulate_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "io/files.hpp"
#include "io/report.hpp"
#include "io/trajectory_io.hpp"

namespace gts {

namespace fs = std::filesystem;

namespace {

std::string fmt_g(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// The four figures of a run, all drawn from trajectory.csv.
}  // namespace

std::vector<PlotSpec> simulate_plots(const ProblemFile& pf) {
  const PlantParams& p = pf.sim.plant;
  const std::string data = "trajectory.csv";
  const std::string who =
      plot_literal(pf.name) + " (" + plot_literal(to_string(pf.sim.controller.type)) + ")";
  std::vector<PlotSpec> plots;
  {
    // Top: y and r; bottom: the tracking error on a log scale, where steady-state errors and
    // limit cycles far below the scale of r show.
    PlotSpec s{"output", "Output y = θ_l and reference r — " + who, data, {}, 900, 800};
    PlotPanel pn;
    pn.xlabel = "t [s]";
    pn.ylabel = "angle [rad]";
    pn.series.push_back({"t", "ref", "reference r", "lines", 1.5, "#d62728", "2", ""});
    pn.series.push_back({"t", "theta_l", "output y = θ_l", "lines", 1.8, "#1f77b4", "", ""});
    s.panels.push_back(pn);
    PlotPanel err;
    err.xlabel = "t [s]";
    err.ylabel = "|r − y| [rad] (log scale)";
    err.logy = true;
    err.series.push_back({"t", "(abs(column(\"ref\") - column(\"theta_l\")))",
                          "tracking error |r − y|", "lines", 1.5, "#1f77b4", "", ""});
    s.panels.push_back(err);
    plots.push_back(s);
  }
  {
    PlotSpec s{"torque", "Motor torque τ — " + who, data, {}, 900, 550};
    PlotPanel pn;
    pn.xlabel = "t [s]";
    pn.ylabel = "τ [N·m]";
    pn.series.push_back({"t", "tau", "τ", "lines", 1.5, "#2ca02c", "", ""});
    if (std::isfinite(pf.sim.controller.torque_limit)) {
      pn.hlines.push_back({pf.sim.controller.torque_limit, "torque limit", "#555555", "2"});
      pn.hlines.push_back({-pf.sim.controller.torque_limit, "", "#555555", "2"});
    }
    s.panels.push_back(pn);
    plots.push_back(s);
  }
  {
    // Top: the whole run; bottom: zoom on the gap, where a run under FL comes to rest.
    PlotSpec s{"theta", "Relative displacement θ = θ_m − N_0 θ_l and the deadzone — " + who,
               data,    {},
               900,     800};
    PlotPanel full;
    full.title = "whole run";
    full.xlabel = "t [s]";
    full.ylabel = "θ [rad]";
    full.key = "bottom right";
    full.series.push_back({"t", "theta", "θ", "lines", 1.5, "#9467bd", "", ""});
    full.band = std::make_pair(-p.alpha_l, p.alpha_r);
    full.band_title = "gap (−α_l, α_r)";
    PlotPanel zoom = full;
    zoom.title = "zoom on the gap";
    const double w = std::max(p.alpha_l + p.alpha_r, 1e-12);
    zoom.yrange = std::make_pair(-p.alpha_l - 1.5 * w, p.alpha_r + 1.5 * w);
    zoom.band_title.clear();
    zoom.hlines.push_back({p.alpha_r, "α_r = " + fmt_g(p.alpha_r) + " rad", "#d62728", "2"});
    zoom.hlines.push_back({-p.alpha_l, "−α_l = −" + fmt_g(p.alpha_l) + " rad", "#ff7f0e", "2"});
    s.panels.push_back(full);
    s.panels.push_back(zoom);
    plots.push_back(s);
  }
  {
    PlotSpec s{"phase", "Load phase portrait θ_l – ω_l — " + who, data, {}, 900, 550};
    PlotPanel pn;
    pn.xlabel = "θ_l [rad]";
    pn.ylabel = "ω_l [rad/s]";
    pn.series.push_back({"theta_l", "omega_l", "trajectory", "lines", 1.2, "#1f77b4", "", ""});
    s.panels.push_back(pn);
    plots.push_back(s);
  }
  return plots;
}

nlohmann::json simulation_metrics_json(const ProblemFile& pf, const SimulationRun& run) {
  const SimulationResult& res = run.result;
  const Metrics& m = run.metrics;
  nlohmann::json report = metrics_json(m, res.stats, pf.name);
  report["description"] = pf.description;
  report["source"] = pf.source;
  report["controller"] = to_string(pf.sim.controller.type);
  if (pf.sim.law_plant) {  // the law's model of the plant, when it is not the plant
    nlohmann::json lp;
    for (int i = 0; i < kNumAllPlantParams; ++i)
      if (plant_param_listed(*pf.sim.law_plant, i))
        lp[plant_param_names()[i]] = plant_param(*pf.sim.law_plant, i);
    report["law_plant"] = lp;
  }
  // The loop at rest (FL laws, step reference): does it attract, and can it hunt?
  if (const auto& rs = run.rest) {
    report["rest_decay_rate"] = json_number(rs->rest_decay_rate);
    report["contact_decay_rate"] = json_number(rs->contact_decay_rate);
    report["contact_stiffness"] = {rs->contact_lo, rs->contact_hi};
  } else {
    report["rest_decay_rate"] = nullptr;
    report["contact_decay_rate"] = nullptr;
  }
  report["wall_time"] = run.wall_time;
  return report;
}

std::vector<std::string> write_simulation_data(const std::string& dir, const ProblemFile& pf,
                                               const SimulationRun& run) {
  write_trajectory_csv((fs::path(dir) / "trajectory.csv").string(), run.result.traj, pf.sim.plant);
  write_json((fs::path(dir) / "metrics.json").string(), simulation_metrics_json(pf, run));
  return {"trajectory.csv", "metrics.json"};
}

std::vector<std::string> write_simulation_plots(const std::string& dir, const ProblemFile& pf) {
  std::vector<std::string> written;
  for (const auto& spec : simulate_plots(pf)) {
    const PlotOutcome o = write_plot(dir, spec);
    written.push_back(spec.name + (o == PlotOutcome::drawn ? ".png" : ".gp"));
  }
  return written;
}

}  // namespace gts
