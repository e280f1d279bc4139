#include "analysis/paper_reproduction.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "analysis/edge_response.hpp"
#include "model/deadzone.hpp"
#include "model/errors.hpp"

namespace gts {

std::string paper_number(double v, int prec) {
  if (!std::isfinite(v)) return "–";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", prec, v);
  return b;
}
std::string paper_number(const std::optional<double>& v, int prec) {
  return v ? paper_number(*v, prec) : std::string("–");
}

const PaperRun& PaperReproduction::run(const std::string& name) const {
  auto it = runs.find(name);
  if (it == runs.end()) throw InputError("reproduce: embedded problem " + name + " missing");
  return it->second;
}

namespace {

std::string fmt(double v, int prec = 3) { return paper_number(v, prec); }

// Fig. 1: Dead and T_s for several soft degrees, k_l = 1, k_r = 2, α_l = 0.5, α_r = 1.5;
// Theorem 1: sup|η| ≤ ln2/ϱ, decreasing in ϱ.
void deadzone_claim(PaperReproduction& rep) {
  DeadzoneCurves& c = rep.fig1;
  c.plant.k_l = 1;
  c.plant.k_r = 2;
  c.plant.alpha_l = 0.5;
  c.plant.alpha_r = 1.5;
  c.rhos = {1.0, 3.0, 10.0};
  c.smooth.assign(3, {});
  c.eta_sup.assign(3, 0.0);
  const int n = 6001;
  for (int i = 0; i < n; ++i) {
    const double th = -3.0 + 6.0 * i / (n - 1);
    c.theta.push_back(th);
    c.dead.push_back(dead_hard(th, c.plant));
    for (int j = 0; j < 3; ++j) {
      const double ts = dead_smooth(th, c.plant, c.rhos[j]);
      c.smooth[j].push_back(ts);
      c.eta_sup[j] = std::max(c.eta_sup[j], std::abs(dead_hard(th, c.plant) - ts));
    }
  }
  bool decreasing = c.eta_sup[0] > c.eta_sup[1] && c.eta_sup[1] > c.eta_sup[2];
  bool within = true;
  std::ostringstream ev;
  ev << "sup|η| on θ ∈ [−3, 3] (6001 points): ";
  for (int j = 0; j < 3; ++j) {
    within = within && c.eta_sup[j] <= std::log(2.0) / c.rhos[j] * (1 + 1e-12);
    ev << (j ? ", " : "") << "ϱ = " << fmt(c.rhos[j]) << ": " << fmt(c.eta_sup[j], 4)
       << " (ln2/ϱ = " << fmt(std::log(2.0) / c.rhos[j], 4) << ")";
  }
  rep.claims.push_back({"[Fig. 1](fig1_deadzone.png)",
                        "T_s approximates Dead with any prescribed accuracy as ϱ grows (Theorem 1)",
                        decreasing && within ? "holds" : "fails",
                        ev.str() + "; decreasing in ϱ and below ln2/ϱ."});
}

// Figs 2–4 (FL step at ϱ = 2 and 20).
void fl_step_claims(PaperReproduction& rep) {
  const PaperRun& a = rep.run("paper_fl_step_rho2");
  const PaperRun& b = rep.run("paper_fl_step_rho20");
  const double e2 = std::abs(a.m.final_error), e20 = std::abs(b.m.final_error);
  const double s2 = a.m.steady_state_error_worst.value_or(NAN);
  const double s20 = b.m.steady_state_error_worst.value_or(NAN);
  std::ostringstream ev2;
  ev2 << "|r − y(10 s)|: ϱ = 2: " << fmt(e2) << " rad, ϱ = 20: " << fmt(e20)
      << " rad; worst steady-state error over the equilibrium set θ ∈ [−α_l, α_r]: " << fmt(s2)
      << " vs " << fmt(s20) << " rad (ratio " << fmt(s2 / s20) << ").";
  const bool better = e20 < e2 && s20 < s2;
  const bool much_better = s2 / s20 > 2.0;
  rep.claims.push_back(
      {"[Fig. 2](fig2_output_step.png)", "the tracking accuracy is improved by a larger ϱ",
       !better ? "fails" : (much_better ? "holds" : "holds only marginally"),
       ev2.str() + (much_better ? ""
                                : " With this plant ϱ k (α_l + α_r) ≈ " + fmt(20 * 0.3 * 0.003, 2) +
                                      " at ϱ = 20: both soft degrees are in the very soft regime "
                                      "where T_s is nearly linear across the gap, so the error "
                                      "barely depends on ϱ; see the ϱ sweep below.")});
  const double t2 = a.m.torque_peak, t20 = b.m.torque_peak;
  std::ostringstream ev3;
  ev3 << "torque peak max|τ|: ϱ = 2: " << fmt(t2, 4) << " N·m, ϱ = 20: " << fmt(t20, 4)
      << " N·m (ratio " << fmt(t20 / t2) << " for a 10× larger ϱ).";
  rep.claims.push_back({"[Fig. 2](fig2_output_step.png)",
                        "…at the cost of a more aggressive transient behaviour",
                        t20 > t2 ? "holds" : "fails", ev3.str()});
  rep.claims.push_back({"[Fig. 3](fig3_torque_step.png)",
                        "the control effort is proportional to the soft degree",
                        (t20 / t2 > 5 && t20 / t2 < 20) ? "holds" : "fails", ev3.str()});
  std::ostringstream ev4;
  ev4 << "limit cycle on the last " << fmt(100 * a.problem.metrics.tail_fraction, 2)
      << " % of the run: ϱ = 2: " << (a.m.limit_cycle.detected ? "detected" : "none")
      << " (amplitude of y " << fmt(a.m.limit_cycle.amplitude_y)
      << " rad), ϱ = 20: " << (b.m.limit_cycle.detected ? "detected" : "none") << " (amplitude "
      << fmt(b.m.limit_cycle.amplitude_y) << " rad); gear impacts: " << a.m.contact_switches
      << " and " << b.m.contact_switches << ".";
  rep.claims.push_back(
      {"[Fig. 4](fig4_phase_step.png)", "no limit cycle occurs with the FL controller",
       !a.m.limit_cycle.detected && !b.m.limit_cycle.detected ? "holds" : "fails", ev4.str()});
}

// Figs 5–6 (PD step): a limit cycle.
void pd_step_claim(PaperReproduction& rep) {
  const PaperRun& pd = rep.run("paper_pd_step");
  const LimitCycle& lc = pd.m.limit_cycle;
  std::ostringstream ev5;
  ev5 << "on the last " << fmt(100 * pd.problem.metrics.tail_fraction, 2) << " % of a "
      << fmt(pd.problem.sim.t_final)
      << " s run: " << (lc.detected ? "limit cycle detected" : "no limit cycle detected")
      << ", period " << fmt(lc.period, 4) << " s, amplitude of y " << fmt(lc.amplitude_y)
      << " rad, of θ " << fmt(lc.amplitude_theta) << " rad (gap width "
      << fmt(pd.problem.sim.plant.alpha_l + pd.problem.sim.plant.alpha_r) << " rad), "
      << pd.m.contact_switches << " gear impacts, largest impact speed "
      << fmt(pd.m.impact_speed_max) << " rad/s.";
  rep.claims.push_back({"[Figs 5–6](fig5_pd_output_step.png)",
                        "PD ends in a constant oscillation: a limit cycle",
                        lc.detected ? "holds" : "fails", ev5.str()});
}

// Worst lag and overshoot over a run's reference jumps (analysis/edge_response.hpp).
struct JumpSummary {
  size_t jumps = 0;
  double worst_lag = 0, worst_over = 0;
  bool all_settle = false;
};
JumpSummary jump_summary(const PaperRun& r, double band) {
  const auto er = edge_responses(r.res.traj, band);
  JumpSummary s;
  s.all_settle = !er.empty();
  for (const auto& e : er) {
    if (e.settle_lag < 0) s.all_settle = false;
    s.worst_lag = std::max(s.worst_lag, e.settle_lag);
    s.worst_over = std::max(s.worst_over, e.overshoot / std::abs(e.step));
  }
  s.jumps = er.size();
  return s;
}

// Chattering check: the most sign changes of τ between consecutive jumps (or run end).
int max_sign_changes(const PaperRun& r) {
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
}

// Figs 7–9 (square wave: FL at ϱ = 2 and 20, PD, PD + observer).
void square_claims(PaperReproduction& rep) {
  const PaperRun& a = rep.run("paper_fl_square_rho2");
  const PaperRun& b = rep.run("paper_fl_square_rho20");
  const PaperRun& pd = rep.run("paper_pd_square");
  const PaperRun& po = rep.run("paper_pd_observer_square");
  const double band = a.problem.metrics.settling_band;
  const JumpSummary j2 = jump_summary(a, band), j20 = jump_summary(b, band),
                    jpd = jump_summary(pd, band), jpo = jump_summary(po, band);
  const double lag2 = j2.worst_lag, ov2 = j2.worst_over, lag20 = j20.worst_lag,
               ov20 = j20.worst_over, lagpd = jpd.worst_lag, ovpd = jpd.worst_over,
               lagpo = jpo.worst_lag, ovpo = jpo.worst_over;
  const bool s2 = j2.all_settle, s20 = j20.all_settle, spd = jpd.all_settle, spo = jpo.all_settle;
  auto lagtxt = [&](bool settles, double lag) {
    return settles ? fmt(lag) + " s" : std::string("does not settle");
  };
  std::ostringstream ev7;
  ev7 << j2.jumps << " reference jumps; worst time to enter and stay in ±" << fmt(band)
      << " rad of the new level: ϱ = 2: " << lagtxt(s2, lag2) << ", ϱ = 20: " << lagtxt(s20, lag20)
      << "; worst overshoot " << fmt(100 * ov2, 2) << " % and " << fmt(100 * ov20, 2)
      << " % of the jump; limit cycle on the tail: "
      << (a.m.limit_cycle.detected || b.m.limit_cycle.detected ? "detected" : "none") << ".";
  const bool ok7 = s2 && s20 && ov2 < 0.1 && ov20 < 0.1 && !a.m.limit_cycle.detected &&
                   !b.m.limit_cycle.detected;
  rep.claims.push_back({"[Fig. 7](fig7_output_square.png)",
                        "the FL controller tracks the square wave without undesired vibration, "
                        "with a little lag at each switch",
                        ok7 ? "holds" : "fails", ev7.str()});
  const int sc2 = max_sign_changes(a), sc20 = max_sign_changes(b);
  std::ostringstream ev8;
  ev8 << "torque peak on the square wave: ϱ = 2: " << fmt(a.m.torque_peak, 4)
      << " N·m, ϱ = 20: " << fmt(b.m.torque_peak, 4)
      << " N·m, at the jumps (the feedforward k_g Δr through the law); "
      << "most sign changes of τ between two jumps (|τ| > 1e-9 N·m): " << sc2 << " and " << sc20
      << " (no chattering while the gap is crossed).";
  rep.claims.push_back({"[Fig. 8](fig8_torque_square.png)",
                        "the control torque stays benign while crossing the gap back and forth",
                        (sc2 <= 3 && sc20 <= 3) ? "holds" : "fails", ev8.str()});
  std::ostringstream ev9;
  ev9 << "IAE over " << fmt(a.problem.sim.t_final) << " s: PD " << fmt(pd.m.iae, 4)
      << " rad·s, PD + observer " << fmt(po.m.iae, 4) << " rad·s, FL (ϱ = 20) " << fmt(b.m.iae, 4)
      << " rad·s; worst lag to ±" << fmt(band) << " rad: PD " << lagtxt(spd, lagpd)
      << ", PD + observer " << lagtxt(spo, lagpo) << ", FL " << lagtxt(s20, lag20)
      << "; worst overshoot: PD " << fmt(100 * ovpd, 3) << " %, PD + observer "
      << fmt(100 * ovpo, 3) << " %, FL " << fmt(100 * ov20, 3) << " %.";
  const bool obs_better = po.m.iae < pd.m.iae && (!spd || (spo && lagpo <= lagpd));
  rep.claims.push_back({"[Fig. 9](fig9_pd_square.png)",
                        "PD with the load observer is superior to pure PD",
                        obs_better ? "holds" : "fails", ev9.str()});
  const bool fl_better = b.m.iae < po.m.iae && s20 && (!spo || lag20 <= lagpo);
  rep.claims.push_back({"[Fig. 9](fig9_pd_square.png) vs [Fig. 7](fig7_output_square.png)",
                        "the FL controller has faster and better transients than PD + observer",
                        fl_better ? "holds" : "fails", ev9.str()});
}

// Equation (23): steady-state error against ϱ on the paper step (FL, poles −3).
void rho_sweep(PaperReproduction& rep, const std::function<void(const std::string&)>& progress) {
  const PaperRun& base = rep.run("paper_fl_step_rho20");
  for (double rho : {2.0, 20.0, 200.0, 2000.0, 20000.0, 200000.0}) {
    SimulationProblem pb = base.problem.sim;
    pb.controller.rho = rho;
    if (progress) {
      std::ostringstream os;
      os << "reproduce: rho sweep, rho = " << rho;
      progress(os.str());
    }
    const SimulationResult res = simulate(pb);
    RhoSweepRow row;
    row.rho = rho;
    row.gap_stiffness = pb.plant.k_r * (pb.plant.alpha_l + pb.plant.alpha_r);
    row.m = compute_metrics(pb, res, base.problem.metrics);
    row.t_end = res.stats.t_end;
    rep.rho_sweep.push_back(row);
  }
}

// Fig. 9 elaborated: the observer's compensation gain k_s on the square wave (k_s = 0 is
// plain PD: the observer then has no effect on τ).
void observer_sweep(PaperReproduction& rep,
                    const std::function<void(const std::string&)>& progress) {
  const PaperRun& base = rep.run("paper_pd_observer_square");
  for (double ks : {0.0, 0.2, 0.4, 0.6, 0.8}) {
    SimulationProblem pb = base.problem.sim;
    pb.controller.ks = ks;
    if (progress) {
      std::ostringstream os;
      os << "reproduce: observer sweep, ks = " << ks;
      progress(os.str());
    }
    const SimulationResult res = simulate(pb);
    ObserverSweepRow row;
    row.ks = ks;
    row.m = compute_metrics(pb, res, base.problem.metrics);
    for (const auto& e : edge_responses(res.traj, base.problem.metrics.settling_band))
      row.overshoot = std::max(row.overshoot, e.overshoot / std::abs(e.step));
    rep.observer_sweep.push_back(row);
  }
}

}  // namespace

PaperReproduction reproduce_paper(std::vector<PaperCase> cases, const std::atomic<bool>* interrupt,
                                  const std::function<void(const std::string&)>& progress) {
  PaperReproduction rep;
  auto raised = [&] { return rep.interrupted = interrupt && interrupt->load(); };
  for (PaperCase& c : cases) {
    if (raised()) return rep;
    if (progress) progress("reproduce: simulating " + c.name);
    PaperRun r;
    r.res = simulate(c.sim);
    r.m = compute_metrics(c.sim, r.res, c.metrics);
    if (r.m.status != Status::ok) rep.all_ok = false;
    r.problem = std::move(c);
    const std::string name = r.problem.name;
    rep.runs.emplace(name, std::move(r));
  }
  // Ctrl-C between the parts (the sweeps' runs poll the cases' integrator flag too).
  for (void (*part)(PaperReproduction&) :
       {&deadzone_claim, &fl_step_claims, &pd_step_claim, &square_claims}) {
    if (raised()) return rep;
    part(rep);
  }
  if (raised()) return rep;
  rho_sweep(rep, progress);
  if (raised()) return rep;
  observer_sweep(rep, progress);
  raised();
  return rep;
}

}  // namespace gts
