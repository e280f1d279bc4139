#include "report/reproduce_report.hpp"

#include <cmath>
#include <sstream>

#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/plot.hpp"
#include "io/report.hpp"

namespace gts {

namespace {

std::string fmt(double v, int prec = 3) { return paper_number(v, prec); }
std::string fmt(const std::optional<double>& v, int prec = 3) { return paper_number(v, prec); }

// Column `what` of a run's trajectory, every `every`-th sample.
std::vector<double> column(const PaperRun& r, const std::string& what, size_t every) {
  const Trajectory& tr = r.res.traj;
  std::vector<double> v;
  for (size_t i = 0; i < tr.t.size(); i += every) {
    if (what == "t")
      v.push_back(tr.t[i]);
    else if (what == "ref")
      v.push_back(tr.ref[i]);
    else if (what == "tau")
      v.push_back(tr.tau[i]);
    else if (what == "theta_l")
      v.push_back(tr.x[i][0]);
    else if (what == "omega_l")
      v.push_back(tr.x[i][1]);
    else if (what == "theta")
      v.push_back(tr.theta(i, r.problem.sim.plant.N0));
  }
  return v;
}

PlotSeries line(const std::string& x, const std::string& y, const std::string& title,
                const std::string& color, const std::string& dash = "") {
  PlotSeries s;
  s.x = x;
  s.y = y;
  s.title = title;
  s.color = color;
  s.dash = dash;
  return s;
}

PlotPanel panel(const std::string& xlabel, const std::string& ylabel,
                std::vector<PlotSeries> series) {
  PlotPanel p;
  p.xlabel = xlabel;
  p.ylabel = ylabel;
  p.series = std::move(series);
  return p;
}

PlotSpec figure(const std::string& name, const std::string& title, const std::string& data,
                std::vector<PlotPanel> panels) {
  PlotSpec s;
  s.name = name;
  s.title = title;
  s.data = data;
  s.panels = std::move(panels);
  return s;
}

const char* kBlue = "#1f77b4";
const char* kOrange = "#ff7f0e";
const char* kGreen = "#2ca02c";
const char* kRed = "#d62728";
const char* kGrey = "#555555";

class ReproductionWriter {
 public:
  ReproductionWriter(std::string out, const PaperReproduction& rep)
      : out_(std::move(out)), rep_(rep) {}

  void write() {
    make_dirs(out_);
    fig1();
    step_figures();
    square_figures();
    rho_sweep();
    observer_sweep();
    printed_law_note();
    write_runs_json();
    write_readme();
  }

 private:
  std::string out_;
  const PaperReproduction& rep_;
  std::vector<std::string> extra_;      // extra README sections
  static constexpr size_t kEvery = 10;  // figure CSVs at 10 ms (metrics use 1 ms)

  const PaperRun& run(const std::string& name) const { return rep_.run(name); }

  void plot(PlotSpec s) {
    if (s.panels.size() > 1) s.height = 800;  // stacked panels
    write_plot(out_, s);
  }

  // Fig. 1: Dead and T_s for several soft degrees, k_l = 1, k_r = 2, α_l = 0.5, α_r = 1.5.
  void fig1() {
    const DeadzoneCurves& c = rep_.fig1;
    std::vector<CsvColumn> cols{{"theta", "rad", c.theta}, {"dead", "N*m", c.dead}};
    for (size_t j = 0; j < c.rhos.size(); ++j)
      cols.push_back({"ts_rho" + fmt(c.rhos[j]), "N*m", c.smooth[j]});
    write_csv(out_ + "/fig1_deadzone.csv", cols);
    PlotSpec s;
    s.name = "fig1_deadzone";
    s.title = "Fig. 1: deadzone (2) and smooth model (3), k_l = 1, k_r = 2, α_l = 0.5, α_r = 1.5";
    s.data = "fig1_deadzone.csv";
    PlotPanel pn;
    pn.xlabel = "θ [rad]";
    pn.ylabel = "transmission torque [N·m]";
    pn.key = "top left";
    pn.series.push_back(line("theta", "dead", "Dead[θ] (2)", "#000000"));
    const char* colors[] = {kBlue, kOrange, kGreen};
    for (int j = 0; j < 3; ++j)
      pn.series.push_back(
          line("theta", "ts_rho" + fmt(c.rhos[j]), "T_s, ϱ = " + fmt(c.rhos[j]), colors[j], "2"));
    s.panels.push_back(pn);
    plot(s);
  }

  void step_figures() {
    const PaperRun& a = run("paper_fl_step_rho2");
    const PaperRun& b = run("paper_fl_step_rho20");
    const PaperRun& pr = run("paper_fl_printed_step_rho20");
    std::vector<CsvColumn> cols{{"t", "s", column(a, "t", kEvery)},
                                {"ref", "rad", column(a, "ref", kEvery)},
                                {"y_rho2", "rad", column(a, "theta_l", kEvery)},
                                {"y_rho20", "rad", column(b, "theta_l", kEvery)},
                                {"y_printed_rho20", "rad", column(pr, "theta_l", kEvery)},
                                {"w_rho2", "rad/s", column(a, "omega_l", kEvery)},
                                {"w_rho20", "rad/s", column(b, "omega_l", kEvery)},
                                {"tau_rho2", "N*m", column(a, "tau", kEvery)},
                                {"tau_rho20", "N*m", column(b, "tau", kEvery)},
                                {"tau_printed_rho20", "N*m", column(pr, "tau", kEvery)}};
    write_csv(out_ + "/fig2_4_step.csv", cols);

    PlotSpec f2 =
        figure("fig2_output_step", "Fig. 2: system output, step r = 2 rad (FL law, poles −3)",
               "fig2_4_step.csv", {});
    PlotPanel p2 = panel("t [s]", "θ_l [rad]",
                         {line("t", "ref", "r", kGrey, "2"), line("t", "y_rho2", "ϱ = 2", kBlue),
                          line("t", "y_rho20", "ϱ = 20", kOrange),
                          line("t", "y_printed_rho20", "printed (17), ϱ = 20", kRed, "3")});
    f2.panels.push_back(p2);
    PlotPanel p2z = p2;  // zoom on the steady state
    p2z.title = "zoom: last 5 s";
    p2z.xrange = std::make_pair(5.0, a.problem.sim.t_final);
    p2z.series.erase(p2z.series.begin());
    p2z.hlines.push_back({a.res.traj.ref.back(), "r", kGrey, "2"});
    p2z.yrange.reset();
    f2.panels.push_back(p2z);
    plot(f2);

    PlotSpec f3 =
        figure("fig3_torque_step", "Fig. 3: control torque, step r = 2 rad", "fig2_4_step.csv", {});
    PlotPanel p3 =
        panel("t [s]", "τ [N·m]",
              {line("t", "tau_rho2", "ϱ = 2", kBlue), line("t", "tau_rho20", "ϱ = 20", kOrange),
               line("t", "tau_printed_rho20", "printed (17), ϱ = 20", kRed, "3")});
    p3.xrange = std::make_pair(0.0, 5.0);
    f3.panels.push_back(p3);
    plot(f3);

    PlotSpec f4 = figure("fig4_phase_step", "Fig. 4: load phase portrait, step r = 2 rad",
                         "fig2_4_step.csv", {});
    PlotPanel p4 = panel(
        "θ_l [rad]", "ω_l [rad/s]",
        {line("y_rho2", "w_rho2", "ϱ = 2", kBlue), line("y_rho20", "w_rho20", "ϱ = 20", kOrange)});
    f4.panels.push_back(p4);
    plot(f4);

    // PD, Figs 5–6.
    const PaperRun& pd = run("paper_pd_step");
    write_csv(out_ + "/fig5_6_pd_step.csv", {{"t", "s", column(pd, "t", kEvery)},
                                             {"ref", "rad", column(pd, "ref", kEvery)},
                                             {"y", "rad", column(pd, "theta_l", kEvery)},
                                             {"w", "rad/s", column(pd, "omega_l", kEvery)},
                                             {"theta", "rad", column(pd, "theta", kEvery)}});
    PlotSpec f5 = figure("fig5_pd_output_step",
                         "Fig. 5: system output, PD (25) kp = 0.5, kd = 0.05, step r = 2 rad",
                         "fig5_6_pd_step.csv", {});
    PlotPanel p5 = panel("t [s]", "θ_l [rad]",
                         {line("t", "ref", "r", kGrey, "2"), line("t", "y", "PD", kGreen)});
    f5.panels.push_back(p5);
    PlotPanel p5b;
    p5b.xlabel = "t [s]";
    p5b.ylabel = "θ [rad]";
    p5b.title = "relative displacement θ = θ_m − N_0 θ_l and the gap";
    p5b.series = {line("t", "theta", "θ", kGreen)};
    p5b.band = std::make_pair(-pd.problem.sim.plant.alpha_l, pd.problem.sim.plant.alpha_r);
    p5b.band_title = "gap [−α_l, α_r]";
    p5b.yrange = std::make_pair(-0.02, 0.02);
    f5.panels.push_back(p5b);
    plot(f5);
    PlotSpec f6 = figure("fig6_pd_phase_step", "Fig. 6: load phase portrait, PD, step r = 2 rad",
                         "fig5_6_pd_step.csv", {});
    PlotPanel p6 = panel("θ_l [rad]", "ω_l [rad/s]", {line("y", "w", "PD", kGreen)});
    f6.panels.push_back(p6);
    plot(f6);
  }

  void square_figures() {
    const PaperRun& a = run("paper_fl_square_rho2");
    const PaperRun& b = run("paper_fl_square_rho20");
    const PaperRun& pd = run("paper_pd_square");
    const PaperRun& po = run("paper_pd_observer_square");
    write_csv(out_ + "/fig7_9_square.csv",
              {{"t", "s", column(a, "t", kEvery)},
               {"ref", "rad", column(a, "ref", kEvery)},
               {"y_rho2", "rad", column(a, "theta_l", kEvery)},
               {"y_rho20", "rad", column(b, "theta_l", kEvery)},
               {"tau_rho2", "N*m", column(a, "tau", kEvery)},
               {"tau_rho20", "N*m", column(b, "tau", kEvery)},
               {"y_pd", "rad", column(pd, "theta_l", kEvery)},
               {"y_pd_observer", "rad", column(po, "theta_l", kEvery)}});
    const Reference& ref = a.problem.sim.reference;
    const std::string sq =
        "square wave ±" + fmt(ref.amplitude) + " rad, period " + fmt(ref.period) + " s";
    PlotSpec f7 = figure("fig7_output_square", "Fig. 7: system output, " + sq + " (FL law)",
                         "fig7_9_square.csv", {});
    PlotPanel p7 = panel("t [s]", "θ_l [rad]",
                         {line("t", "ref", "r", kGrey, "2"), line("t", "y_rho2", "ϱ = 2", kBlue),
                          line("t", "y_rho20", "ϱ = 20", kOrange)});
    f7.panels.push_back(p7);
    plot(f7);
    PlotSpec f8 = figure("fig8_torque_square", "Fig. 8: control torque, " + sq + " (FL law)",
                         "fig7_9_square.csv", {});
    PlotPanel p8 =
        panel("t [s]", "τ [N·m]",
              {line("t", "tau_rho2", "ϱ = 2", kBlue), line("t", "tau_rho20", "ϱ = 20", kOrange)});
    f8.panels.push_back(p8);
    plot(f8);
    PlotSpec f9 = figure("fig9_pd_square", "Fig. 9: PD (25) and PD + load observer (26), " + sq,
                         "fig7_9_square.csv", {});
    PlotPanel p9 = panel("t [s]", "θ_l [rad]",
                         {line("t", "ref", "r", kGrey, "2"), line("t", "y_pd", "PD", kGreen),
                          line("t", "y_pd_observer", "PD + observer (k_o = 1, k_s = 0.6)", kRed),
                          line("t", "y_rho20", "FL, ϱ = 20", kOrange, "3")});
    f9.panels.push_back(p9);
    plot(f9);
  }

  // Equation (23): steady-state error against ϱ on the paper step (FL, poles −3).
  void rho_sweep() {
    const PaperRun& base = run("paper_fl_step_rho20");
    std::ostringstream md;
    md << "## Steady-state error against ϱ (equation (23))\n\n"
       << "Paper plant and step, derived FL law, poles −3 ×4, hard plant, "
       << fmt(base.problem.sim.t_final) << " s. The worst steady-state error is over the whole "
       << "equilibrium set θ ∈ [−α_l, α_r] (every θ in the gap is an equilibrium for a constant "
       << "reference; see README \"Metrics\").\n\n"
       << "| ϱ | ϱ·k_r·(α_l+α_r) | worst steady-state error [rad] | ϱ × worst | |r − y(t_f)| [rad] "
          "| torque peak [N·m] | status |\n"
       << "|---|---|---|---|---|---|---|\n";
    std::vector<CsvColumn> cols{
        {"rho", "1/(N*m)"}, {"sse_worst", "rad"}, {"final_error", "rad"}, {"torque_peak", "N*m"}};
    for (const RhoSweepRow& row : rep_.rho_sweep) {
      const double rho = row.rho, k = row.gap_stiffness;
      const Metrics& m = row.m;
      const bool ok = m.status == Status::ok;
      md << "| " << fmt(rho) << " | " << fmt(rho * k) << " | " << fmt(m.steady_state_error_worst)
         << " | " << (m.steady_state_error_worst ? fmt(rho * *m.steady_state_error_worst) : "–")
         << " | " << (ok ? fmt(std::abs(m.final_error)) : "–") << " | "
         << (ok ? fmt(m.torque_peak, 4) : "–") << " | " << to_string(m.status)
         << (ok ? "" : " at t = " + fmt(row.t_end, 4) + " s") << " |\n";
      if (!ok) continue;
      cols[0].values.push_back(rho);
      cols[1].values.push_back(m.steady_state_error_worst.value_or(NAN));
      cols[2].values.push_back(std::abs(m.final_error));
      cols[3].values.push_back(m.torque_peak);
    }
    write_csv(out_ + "/rho_sweep.csv", cols);
    PlotSpec s;
    s.name = "rho_sweep";
    s.title = "Steady-state error and torque peak against ϱ (paper step, FL, poles −3)";
    s.data = "rho_sweep.csv";
    PlotPanel p;
    p.xlabel = "ϱ";
    p.ylabel = "[rad] or [N·m]";
    p.logx = p.logy = true;
    p.key = "bottom left";
    p.series = {line("rho", "sse_worst", "worst steady-state error [rad]", kBlue),
                line("rho", "final_error", "|r − y(t_f)| [rad]", kOrange, "2"),
                line("rho", "torque_peak", "torque peak [N·m]", kRed)};
    for (auto& se : p.series) se.style = "linespoints";
    s.panels.push_back(p);
    plot(s);
    md << "\n![rho sweep](rho_sweep.png)\n";
    extra_.push_back(md.str());
  }

  // Fig. 9 elaborated: the observer's compensation gain k_s on the square wave (k_s = 0 is
  // plain PD: the observer then has no effect on τ).
  void observer_sweep() {
    const PaperRun& base = run("paper_pd_observer_square");
    std::ostringstream md;
    md << "## PD + load observer (26) against its compensation gain k_s\n\n"
       << "Square wave of Fig. 9, k_o = " << fmt(base.problem.sim.controller.ko)
       << ", kp = 0.5, kd = 0.05 (k_s = 0 is plain PD).\n\n"
       << "| k_s | IAE [rad·s] | torque peak [N·m] | gear impacts | worst overshoot [% of jump] |\n"
       << "|---|---|---|---|---|\n";
    for (const ObserverSweepRow& row : rep_.observer_sweep) {
      const Metrics& m = row.m;
      md << "| " << fmt(row.ks) << " | " << fmt(m.iae, 4) << " | " << fmt(m.torque_peak, 4) << " | "
         << m.contact_switches << " | " << fmt(100 * row.overshoot, 3) << " |\n";
    }
    extra_.push_back(md.str());
  }

  void printed_law_note() {
    const PaperRun& d = run("paper_fl_step_rho20");
    const PaperRun& p = run("paper_fl_printed_step_rho20");
    std::ostringstream md;
    md << "## The law as printed (17) against the derived law\n\n"
       << "Same case (ϱ = 20, poles −3, step): derived law: |r − y(t_f)| = "
       << fmt(std::abs(d.m.final_error)) << " rad, torque peak " << fmt(d.m.torque_peak, 4)
       << " N·m, settling " << fmt(d.m.settling_time)
       << " s; printed (17): |r − y(t_f)| = " << fmt(std::abs(p.m.final_error))
       << " rad, torque peak " << fmt(p.m.torque_peak, 4) << " N·m, settling "
       << fmt(p.m.settling_time) << " s. The printed law does not "
       << "linearise the model (J_l = " << fmt(d.problem.sim.plant.J_l)
       << " ≠ 1; see the top-level "
       << "README), so its closed loop is not the designed A − bkᵀ.\n";
    extra_.push_back(md.str());
  }

  void write_runs_json() {
    nlohmann::json j;
    j["status"] = rep_.all_ok ? "ok" : "failed";
    for (const auto& [name, r] : rep_.runs) j["runs"][name] = metrics_json(r.m, r.res.stats, name);
    write_json(out_ + "/runs.json", j);
  }

  void write_readme() {
    std::ostringstream md;
    md << "# Reproduction of the paper's simulations\n\n"
       << "Generated by `gts reproduce` (the main job, `make`) from the embedded problems "
       << "`problems/paper_*.yaml`; every number and verdict below is computed by that run. "
       << "Plant: Table I; x0 = (2, 0.5, 10, 1); all runs on the true, non-smooth plant (2), "
       << "adaptive Dormand–Prince 5(4), rtol 1e-8, events at the break points.\n\n"
       << "**Square wave (our choice, the paper gives neither):** r = ±2 rad, period 20 s "
       << "(starts at +2, first jump at 10 s), 40 s runs. Metric conventions: see the top-level "
       << "README (\"Metrics\"); the settling band is ±"
       << fmt(run("paper_fl_step_rho20").problem.metrics.settling_band)
       << " rad; for the step runs y(0) = r, so overshoot and rise time are undefined (–).\n\n"
       << "## The paper's statements\n\n| figure | statement | verdict here | evidence "
          "|\n|---|---|---|---|\n";
    for (const auto& c : rep_.claims)
      md << "| " << c.figure << " | " << c.statement << " | **" << c.verdict << "** | "
         << c.evidence << " |\n";
    md << "\n## Runs\n\n"
       << "| run | controller | ϱ | t_f [s] | status | r − y(t_f) [rad] | worst s.s. error [rad] | "
          "torque peak [N·m] | settling [s] | IAE [rad·s] | impacts | max impact speed [rad/s] | "
          "limit cycle (period, amplitude of y) |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& [name, r] : rep_.runs) {
      const auto& c = r.problem.sim.controller;
      md << "| " << name << " | " << to_string(c.type) << " | " << (c.is_fl() ? fmt(c.rho) : "–")
         << " | " << fmt(r.problem.sim.t_final) << " | " << to_string(r.m.status) << " | "
         << fmt(r.m.final_error) << " | " << fmt(r.m.steady_state_error_worst) << " | "
         << fmt(r.m.torque_peak, 4) << " | " << fmt(r.m.settling_time) << " | " << fmt(r.m.iae, 4)
         << " | " << r.m.contact_switches << " | " << fmt(r.m.impact_speed_max) << " | "
         << (r.m.limit_cycle.detected ? "yes (" + fmt(r.m.limit_cycle.period, 4) + " s, " +
                                            fmt(r.m.limit_cycle.amplitude_y) + " rad)"
                                      : std::string("no"))
         << " |\n";
    }
    md << "\nMetrics of every run as JSON: [runs.json](runs.json).\n\n";
    for (const auto& e : extra_) md << e << "\n";
    md << "## Figures\n\n";
    for (const char* f : {"fig1_deadzone", "fig2_output_step", "fig3_torque_step",
                          "fig4_phase_step", "fig5_pd_output_step", "fig6_pd_phase_step",
                          "fig7_output_square", "fig8_torque_square", "fig9_pd_square"})
      md << "![" << f << "](" << f << ".png)\n\n";
    write_file_atomic(out_ + "/README.md", md.str());
  }
};

}  // namespace

void write_reproduction(const std::string& dir, const PaperReproduction& rep) {
  ReproductionWriter(dir, rep).write();
}

}  // namespace gts
