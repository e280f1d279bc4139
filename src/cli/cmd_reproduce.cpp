// `gts reproduce`: re-runs the paper's cases (problems/paper_*.yaml, embedded), redraws
// Figs 1–9 into results/paper/ (PNG + CSV + .gp) and writes results/paper/README.md: a
// table of each run's metrics and, per figure, whether the paper's statement holds here.
// Every verdict is computed from the runs; nothing in the README is typed in by hand.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>

#include "analysis/edge_response.hpp"
#include "analysis/metrics.hpp"
#include "cli/command.hpp"
#include "cli/interrupt.hpp"
#include "io/csv.hpp"
#include "io/embedded_problems.hpp"
#include "io/files.hpp"
#include "io/output_folder.hpp"
#include "io/plot.hpp"
#include "io/problem.hpp"
#include "io/report.hpp"
#include "model/deadzone.hpp"

namespace gts::cli {
namespace {

struct Run {
  ProblemFile pf;
  SimulationResult res;
  Metrics m;
};

std::string fmt(double v, int prec = 3) {
  if (!std::isfinite(v)) return "–";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", prec, v);
  return b;
}
std::string fmt(const std::optional<double>& v, int prec = 3) {
  return v ? fmt(*v, prec) : std::string("–");
}

// Column `what` of a run's trajectory, every `every`-th sample.
std::vector<double> column(const Run& r, const std::string& what, size_t every) {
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
      v.push_back(tr.theta(i, r.pf.sim.plant.N0));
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

struct Claim {
  std::string figure, statement, verdict, evidence;
};

class Reproduction {
 public:
  explicit Reproduction(std::string out) : out_(std::move(out)) {}

  void run_all() {
    for (const auto& ep : embedded_problems()) {
      if (ep.name.rfind("paper_", 0) != 0) continue;
      if (InterruptScope::raised()) return;
      std::cerr << "reproduce: simulating " << ep.name << "\n";
      Run r;
      r.pf = load_problem("embedded:" + ep.name);
      r.pf.sim.integrator.interrupt = InterruptScope::flag();
      r.res = simulate(r.pf.sim);
      r.m = compute_metrics(r.pf.sim, r.res, r.pf.metrics);
      if (r.m.status != Status::ok) all_ok_ = false;
      runs_.emplace(ep.name, std::move(r));
    }
  }
  const Run& run(const std::string& name) const {
    auto it = runs_.find(name);
    if (it == runs_.end()) throw InputError("reproduce: embedded problem " + name + " missing");
    return it->second;
  }
  bool all_ok() const { return all_ok_; }

  void write(const std::string& dir) {
    out_ = dir;
    make_dirs(out_);
    // Ctrl-C between the parts: stop (the caller drops the staging folder).
    for (void (Reproduction::*part)() :
         {&Reproduction::fig1, &Reproduction::step_figures, &Reproduction::square_figures,
          &Reproduction::rho_sweep, &Reproduction::observer_sweep, &Reproduction::printed_law_note,
          &Reproduction::write_runs_json, &Reproduction::write_readme}) {
      if (InterruptScope::raised()) return;
      (this->*part)();
    }
  }

 private:
  std::string out_;
  std::map<std::string, Run> runs_;
  std::vector<Claim> claims_;
  std::vector<std::string> extra_;  // extra README sections
  bool all_ok_ = true;
  static constexpr size_t kEvery = 10;  // figure CSVs at 10 ms (metrics use 1 ms)

  void plot(PlotSpec s) {
    if (s.panels.size() > 1) s.height = 800;  // stacked panels
    write_plot(out_, s);
  }

  // Fig. 1: Dead and T_s for several soft degrees, k_l = 1, k_r = 2, α_l = 0.5, α_r = 1.5.
  void fig1() {
    PlantParams p;
    p.k_l = 1;
    p.k_r = 2;
    p.alpha_l = 0.5;
    p.alpha_r = 1.5;
    const double rhos[] = {1.0, 3.0, 10.0};
    std::vector<CsvColumn> cols{{"theta", {}}, {"dead", {}}};
    for (double rho : rhos) cols.push_back({"ts_rho" + fmt(rho), {}});
    double eta_sup[3] = {0, 0, 0};
    const int n = 6001;
    for (int i = 0; i < n; ++i) {
      const double th = -3.0 + 6.0 * i / (n - 1);
      cols[0].values.push_back(th);
      cols[1].values.push_back(dead_hard(th, p));
      for (int j = 0; j < 3; ++j) {
        const double ts = dead_smooth(th, p, rhos[j]);
        cols[2 + j].values.push_back(ts);
        eta_sup[j] = std::max(eta_sup[j], std::abs(dead_hard(th, p) - ts));
      }
    }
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
          line("theta", "ts_rho" + fmt(rhos[j]), "T_s, ϱ = " + fmt(rhos[j]), colors[j], "2"));
    s.panels.push_back(pn);
    plot(s);
    bool decreasing = eta_sup[0] > eta_sup[1] && eta_sup[1] > eta_sup[2];
    bool within = true;
    std::ostringstream ev;
    ev << "sup|η| on θ ∈ [−3, 3] (6001 points): ";
    for (int j = 0; j < 3; ++j) {
      within = within && eta_sup[j] <= std::log(2.0) / rhos[j] * (1 + 1e-12);
      ev << (j ? ", " : "") << "ϱ = " << fmt(rhos[j]) << ": " << fmt(eta_sup[j], 4)
         << " (ln2/ϱ = " << fmt(std::log(2.0) / rhos[j], 4) << ")";
    }
    claims_.push_back({"[Fig. 1](fig1_deadzone.png)",
                       "T_s approximates Dead with any prescribed accuracy as ϱ grows (Theorem 1)",
                       decreasing && within ? "holds" : "fails",
                       ev.str() + "; decreasing in ϱ and below ln2/ϱ."});
  }

  void step_figures() {
    const Run& a = run("paper_fl_step_rho2");
    const Run& b = run("paper_fl_step_rho20");
    const Run& pr = run("paper_fl_printed_step_rho20");
    std::vector<CsvColumn> cols{{"t", column(a, "t", kEvery)},
                                {"ref", column(a, "ref", kEvery)},
                                {"y_rho2", column(a, "theta_l", kEvery)},
                                {"y_rho20", column(b, "theta_l", kEvery)},
                                {"y_printed_rho20", column(pr, "theta_l", kEvery)},
                                {"w_rho2", column(a, "omega_l", kEvery)},
                                {"w_rho20", column(b, "omega_l", kEvery)},
                                {"tau_rho2", column(a, "tau", kEvery)},
                                {"tau_rho20", column(b, "tau", kEvery)},
                                {"tau_printed_rho20", column(pr, "tau", kEvery)}};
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
    p2z.xrange = std::make_pair(5.0, a.pf.sim.t_final);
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

    // Claims of Figs 2–4.
    const double e2 = std::abs(a.m.final_error), e20 = std::abs(b.m.final_error);
    const double s2 = a.m.steady_state_error_worst.value_or(NAN);
    const double s20 = b.m.steady_state_error_worst.value_or(NAN);
    std::ostringstream ev2;
    ev2 << "|r − y(10 s)|: ϱ = 2: " << fmt(e2) << " rad, ϱ = 20: " << fmt(e20)
        << " rad; worst steady-state error over the equilibrium set θ ∈ [−α_l, α_r]: " << fmt(s2)
        << " vs " << fmt(s20) << " rad (ratio " << fmt(s2 / s20) << ").";
    const bool better = e20 < e2 && s20 < s2;
    const bool much_better = s2 / s20 > 2.0;
    claims_.push_back(
        {"[Fig. 2](fig2_output_step.png)", "the tracking accuracy is improved by a larger ϱ",
         !better ? "fails" : (much_better ? "holds" : "holds only marginally"),
         ev2.str() + (much_better
                          ? ""
                          : " With this plant ϱ k (α_l + α_r) ≈ " + fmt(20 * 0.3 * 0.003, 2) +
                                " at ϱ = 20: both soft degrees are in the very soft regime "
                                "where T_s is nearly linear across the gap, so the error "
                                "barely depends on ϱ; see the ϱ sweep below.")});
    const double t2 = a.m.torque_peak, t20 = b.m.torque_peak;
    std::ostringstream ev3;
    ev3 << "torque peak max|τ|: ϱ = 2: " << fmt(t2, 4) << " N·m, ϱ = 20: " << fmt(t20, 4)
        << " N·m (ratio " << fmt(t20 / t2) << " for a 10× larger ϱ).";
    claims_.push_back({"[Fig. 2](fig2_output_step.png)",
                       "…at the cost of a more aggressive transient behaviour",
                       t20 > t2 ? "holds" : "fails", ev3.str()});
    claims_.push_back({"[Fig. 3](fig3_torque_step.png)",
                       "the control effort is proportional to the soft degree",
                       (t20 / t2 > 5 && t20 / t2 < 20) ? "holds" : "fails", ev3.str()});
    std::ostringstream ev4;
    ev4 << "limit cycle on the last " << fmt(100 * a.pf.metrics.tail_fraction, 2)
        << " % of the run: ϱ = 2: " << (a.m.limit_cycle.detected ? "detected" : "none")
        << " (amplitude of y " << fmt(a.m.limit_cycle.amplitude_y)
        << " rad), ϱ = 20: " << (b.m.limit_cycle.detected ? "detected" : "none") << " (amplitude "
        << fmt(b.m.limit_cycle.amplitude_y) << " rad); gear impacts: " << a.m.contact_switches
        << " and " << b.m.contact_switches << ".";
    claims_.push_back(
        {"[Fig. 4](fig4_phase_step.png)", "no limit cycle occurs with the FL controller",
         !a.m.limit_cycle.detected && !b.m.limit_cycle.detected ? "holds" : "fails", ev4.str()});

    // PD, Figs 5–6.
    const Run& pd = run("paper_pd_step");
    write_csv(out_ + "/fig5_6_pd_step.csv", {{"t", column(pd, "t", kEvery)},
                                             {"ref", column(pd, "ref", kEvery)},
                                             {"y", column(pd, "theta_l", kEvery)},
                                             {"w", column(pd, "omega_l", kEvery)},
                                             {"theta", column(pd, "theta", kEvery)}});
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
    p5b.band = std::make_pair(-pd.pf.sim.plant.alpha_l, pd.pf.sim.plant.alpha_r);
    p5b.band_title = "gap [−α_l, α_r]";
    p5b.yrange = std::make_pair(-0.02, 0.02);
    f5.panels.push_back(p5b);
    plot(f5);
    PlotSpec f6 = figure("fig6_pd_phase_step", "Fig. 6: load phase portrait, PD, step r = 2 rad",
                         "fig5_6_pd_step.csv", {});
    PlotPanel p6 = panel("θ_l [rad]", "ω_l [rad/s]", {line("y", "w", "PD", kGreen)});
    f6.panels.push_back(p6);
    plot(f6);
    const LimitCycle& lc = pd.m.limit_cycle;
    std::ostringstream ev5;
    ev5 << "on the last " << fmt(100 * pd.pf.metrics.tail_fraction, 2) << " % of a "
        << fmt(pd.pf.sim.t_final)
        << " s run: " << (lc.detected ? "limit cycle detected" : "no limit cycle detected")
        << ", period " << fmt(lc.period, 4) << " s, amplitude of y " << fmt(lc.amplitude_y)
        << " rad, of θ " << fmt(lc.amplitude_theta) << " rad (gap width "
        << fmt(pd.pf.sim.plant.alpha_l + pd.pf.sim.plant.alpha_r) << " rad), "
        << pd.m.contact_switches << " gear impacts, largest impact speed "
        << fmt(pd.m.impact_speed_max) << " rad/s.";
    claims_.push_back({"[Figs 5–6](fig5_pd_output_step.png)",
                       "PD ends in a constant oscillation: a limit cycle",
                       lc.detected ? "holds" : "fails", ev5.str()});
  }

  void square_figures() {
    const Run& a = run("paper_fl_square_rho2");
    const Run& b = run("paper_fl_square_rho20");
    const Run& pd = run("paper_pd_square");
    const Run& po = run("paper_pd_observer_square");
    write_csv(out_ + "/fig7_9_square.csv", {{"t", column(a, "t", kEvery)},
                                            {"ref", column(a, "ref", kEvery)},
                                            {"y_rho2", column(a, "theta_l", kEvery)},
                                            {"y_rho20", column(b, "theta_l", kEvery)},
                                            {"tau_rho2", column(a, "tau", kEvery)},
                                            {"tau_rho20", column(b, "tau", kEvery)},
                                            {"y_pd", column(pd, "theta_l", kEvery)},
                                            {"y_pd_observer", column(po, "theta_l", kEvery)}});
    const Reference& ref = a.pf.sim.reference;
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

    const double band = a.pf.metrics.settling_band;
    auto summary = [&](const Run& r, double* worst_lag, double* worst_over, bool* all_settle) {
      const auto er = edge_responses(r.res.traj, band);
      *worst_lag = 0;
      *worst_over = 0;
      *all_settle = !er.empty();
      for (const auto& e : er) {
        if (e.settle_lag < 0) *all_settle = false;
        *worst_lag = std::max(*worst_lag, e.settle_lag);
        *worst_over = std::max(*worst_over, e.overshoot / std::abs(e.step));
      }
      return er.size();
    };
    double lag2, ov2, lag20, ov20, lagpd, ovpd, lagpo, ovpo;
    bool s2, s20, spd, spo;
    const size_t ne = summary(a, &lag2, &ov2, &s2);
    summary(b, &lag20, &ov20, &s20);
    summary(pd, &lagpd, &ovpd, &spd);
    summary(po, &lagpo, &ovpo, &spo);
    auto lagtxt = [&](bool settles, double lag) {
      return settles ? fmt(lag) + " s" : std::string("does not settle");
    };
    std::ostringstream ev7;
    ev7 << ne << " reference jumps; worst time to enter and stay in ±" << fmt(band)
        << " rad of the new level: ϱ = 2: " << lagtxt(s2, lag2)
        << ", ϱ = 20: " << lagtxt(s20, lag20) << "; worst overshoot " << fmt(100 * ov2, 2)
        << " % and " << fmt(100 * ov20, 2) << " % of the jump; limit cycle on the tail: "
        << (a.m.limit_cycle.detected || b.m.limit_cycle.detected ? "detected" : "none") << ".";
    const bool ok7 = s2 && s20 && ov2 < 0.1 && ov20 < 0.1 && !a.m.limit_cycle.detected &&
                     !b.m.limit_cycle.detected;
    claims_.push_back({"[Fig. 7](fig7_output_square.png)",
                       "the FL controller tracks the square wave without undesired vibration, "
                       "with a little lag at each switch",
                       ok7 ? "holds" : "fails", ev7.str()});
    // Chattering check: sign changes of τ between consecutive jumps (or run end).
    auto max_sign_changes = [&](const Run& r) {
      const Trajectory& tr = r.res.traj;
      int worst = 0, count = 0;
      double last = 0;
      for (size_t i = 1; i < tr.t.size(); ++i) {
        if (tr.ref[i] != tr.ref[i - 1]) {
          worst = std::max(worst, count);
          count = 0;
          last = 0;
        }
        const double tau = tr.tau[i];
        if (std::abs(tau) < 1e-9) continue;
        if (last != 0 && (tau > 0) != (last > 0)) ++count;
        last = tau;
      }
      return std::max(worst, count);
    };
    const int sc2 = max_sign_changes(a), sc20 = max_sign_changes(b);
    std::ostringstream ev8;
    ev8 << "torque peak on the square wave: ϱ = 2: " << fmt(a.m.torque_peak, 4)
        << " N·m, ϱ = 20: " << fmt(b.m.torque_peak, 4)
        << " N·m, at the jumps (the feedforward k_g Δr through the law); "
        << "most sign changes of τ between two jumps (|τ| > 1e-9 N·m): " << sc2 << " and " << sc20
        << " (no chattering while the gap is crossed).";
    claims_.push_back({"[Fig. 8](fig8_torque_square.png)",
                       "the control torque stays benign while crossing the gap back and forth",
                       (sc2 <= 3 && sc20 <= 3) ? "holds" : "fails", ev8.str()});
    std::ostringstream ev9;
    ev9 << "IAE over " << fmt(a.pf.sim.t_final) << " s: PD " << fmt(pd.m.iae, 4)
        << " rad·s, PD + observer " << fmt(po.m.iae, 4) << " rad·s, FL (ϱ = 20) " << fmt(b.m.iae, 4)
        << " rad·s; worst lag to ±" << fmt(band) << " rad: PD " << lagtxt(spd, lagpd)
        << ", PD + observer " << lagtxt(spo, lagpo) << ", FL " << lagtxt(s20, lag20)
        << "; worst overshoot: PD " << fmt(100 * ovpd, 3) << " %, PD + observer "
        << fmt(100 * ovpo, 3) << " %, FL " << fmt(100 * ov20, 3) << " %.";
    const bool obs_better = po.m.iae < pd.m.iae && (!spd || (spo && lagpo <= lagpd));
    claims_.push_back({"[Fig. 9](fig9_pd_square.png)",
                       "PD with the load observer is superior to pure PD",
                       obs_better ? "holds" : "fails", ev9.str()});
    const bool fl_better = b.m.iae < po.m.iae && s20 && (!spo || lag20 <= lagpo);
    claims_.push_back({"[Fig. 9](fig9_pd_square.png) vs [Fig. 7](fig7_output_square.png)",
                       "the FL controller has faster and better transients than PD + observer",
                       fl_better ? "holds" : "fails", ev9.str()});
  }

  // Equation (23): steady-state error against ϱ on the paper step (FL, poles −3).
  void rho_sweep() {
    const Run& base = run("paper_fl_step_rho20");
    std::ostringstream md;
    md << "## Steady-state error against ϱ (equation (23))\n\n"
       << "Paper plant and step, derived FL law, poles −3 ×4, hard plant, "
       << fmt(base.pf.sim.t_final) << " s. The worst steady-state error is over the whole "
       << "equilibrium set θ ∈ [−α_l, α_r] (every θ in the gap is an equilibrium for a constant "
       << "reference; see README \"Metrics\").\n\n"
       << "| ϱ | ϱ·k_r·(α_l+α_r) | worst steady-state error [rad] | ϱ × worst | |r − y(t_f)| [rad] "
          "| torque peak [N·m] | status |\n"
       << "|---|---|---|---|---|---|---|\n";
    std::vector<CsvColumn> cols{
        {"rho", {}}, {"sse_worst", {}}, {"final_error", {}}, {"torque_peak", {}}};
    const double rhos[] = {2, 20, 200, 2000, 20000, 200000};
    for (double rho : rhos) {
      SimulationProblem pb = base.pf.sim;
      pb.controller.rho = rho;
      std::cerr << "reproduce: rho sweep, rho = " << rho << "\n";
      const SimulationResult res = simulate(pb);
      const Metrics m = compute_metrics(pb, res, base.pf.metrics);
      const double k = pb.plant.k_r * (pb.plant.alpha_l + pb.plant.alpha_r);
      const bool ok = m.status == Status::ok;
      md << "| " << fmt(rho) << " | " << fmt(rho * k) << " | " << fmt(m.steady_state_error_worst)
         << " | " << (m.steady_state_error_worst ? fmt(rho * *m.steady_state_error_worst) : "–")
         << " | " << (ok ? fmt(std::abs(m.final_error)) : "–") << " | "
         << (ok ? fmt(m.torque_peak, 4) : "–") << " | " << to_string(m.status)
         << (ok ? "" : " at t = " + fmt(res.stats.t_end, 4) + " s") << " |\n";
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
    const Run& base = run("paper_pd_observer_square");
    std::ostringstream md;
    md << "## PD + load observer (26) against its compensation gain k_s\n\n"
       << "Square wave of Fig. 9, k_o = " << fmt(base.pf.sim.controller.ko)
       << ", kp = 0.5, kd = 0.05 (k_s = 0 is plain PD).\n\n"
       << "| k_s | IAE [rad·s] | torque peak [N·m] | gear impacts | worst overshoot [% of jump] |\n"
       << "|---|---|---|---|---|\n";
    for (double ks : {0.0, 0.2, 0.4, 0.6, 0.8}) {
      SimulationProblem pb = base.pf.sim;
      pb.controller.ks = ks;
      std::cerr << "reproduce: observer sweep, ks = " << ks << "\n";
      const SimulationResult res = simulate(pb);
      const Metrics m = compute_metrics(pb, res, base.pf.metrics);
      double over = 0;
      for (const auto& e : edge_responses(res.traj, base.pf.metrics.settling_band))
        over = std::max(over, e.overshoot / std::abs(e.step));
      md << "| " << fmt(ks) << " | " << fmt(m.iae, 4) << " | " << fmt(m.torque_peak, 4) << " | "
         << m.contact_switches << " | " << fmt(100 * over, 3) << " |\n";
    }
    extra_.push_back(md.str());
  }

  void printed_law_note() {
    const Run& d = run("paper_fl_step_rho20");
    const Run& p = run("paper_fl_printed_step_rho20");
    std::ostringstream md;
    md << "## The law as printed (17) against the derived law\n\n"
       << "Same case (ϱ = 20, poles −3, step): derived law: |r − y(t_f)| = "
       << fmt(std::abs(d.m.final_error)) << " rad, torque peak " << fmt(d.m.torque_peak, 4)
       << " N·m, settling " << fmt(d.m.settling_time)
       << " s; printed (17): |r − y(t_f)| = " << fmt(std::abs(p.m.final_error))
       << " rad, torque peak " << fmt(p.m.torque_peak, 4) << " N·m, settling "
       << fmt(p.m.settling_time) << " s. The printed law does not "
       << "linearise the model (J_l = " << fmt(d.pf.sim.plant.J_l) << " ≠ 1; see the top-level "
       << "README), so its closed loop is not the designed A − bkᵀ.\n";
    extra_.push_back(md.str());
  }

  void write_runs_json() {
    nlohmann::json j;
    j["status"] = all_ok_ ? "ok" : "failed";
    for (const auto& [name, r] : runs_) j["runs"][name] = metrics_json(r.m, r.res.stats, name);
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
       << fmt(run("paper_fl_step_rho20").pf.metrics.settling_band)
       << " rad; for the step runs y(0) = r, so overshoot and rise time are undefined (–).\n\n"
       << "## The paper's statements\n\n| figure | statement | verdict here | evidence "
          "|\n|---|---|---|---|\n";
    for (const auto& c : claims_)
      md << "| " << c.figure << " | " << c.statement << " | **" << c.verdict << "** | "
         << c.evidence << " |\n";
    md << "\n## Runs\n\n"
       << "| run | controller | ϱ | t_f [s] | status | r − y(t_f) [rad] | worst s.s. error [rad] | "
          "torque peak [N·m] | settling [s] | IAE [rad·s] | impacts | max impact speed [rad/s] | "
          "limit cycle (period, amplitude of y) |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& [name, r] : runs_) {
      const auto& c = r.pf.sim.controller;
      md << "| " << name << " | " << to_string(c.type) << " | " << (c.is_fl() ? fmt(c.rho) : "–")
         << " | " << fmt(r.pf.sim.t_final) << " | " << to_string(r.m.status) << " | "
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

const RegisterCommand kReproduce{Command{
    "reproduce", "Re-run the paper's cases (Figs 1-9) and check its statements → results/paper/",
    [](CLI::App& sub) -> std::function<int()> {
      auto out = std::make_shared<std::string>("results/paper");
      sub.add_option("--out", *out, "output folder (default results/paper)");
      return [out]() {
        OutputFolder folder(*out, "reproduce");  // checked (and recovered) before computing
        InterruptScope interrupt;  // Ctrl-C: stop; the verdicts need every run, so no writing
        Reproduction rep(*out);
        rep.run_all();
        if (InterruptScope::raised()) {
          std::cerr << "reproduce: status interrupted: nothing written; " << *out
                    << " is unchanged\n";
          return 3;
        }
        rep.write(folder.staging());     // its sweeps poll the flag too (the runs' integrator)
        if (InterruptScope::raised()) {  // during the sweeps: the staging folder is dropped
          std::cerr << "reproduce: status interrupted: nothing written; " << *out
                    << " is unchanged\n";
          return 3;
        }
        folder.commit();
        std::cerr << "reproduce: wrote " << *out << "/README.md\n";
        return rep.all_ok() ? 0 : 3;
      };
    }}};

}  // namespace
}  // namespace gts::cli
