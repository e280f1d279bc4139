// Claim 8 of `gts verify`: the steady state of (23) against ϱ — equilibrium-set analysis
// (worst case over the whole equilibrium interval θ ∈ [−α_l, α_r]) and long simulations on
// the hard plant — and the torque it costs.
#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/claims.hpp"
#include "analysis/equilibrium.hpp"
#include "analysis/theorem4_bounds.hpp"

namespace gts {

void claims_steady_state(const ClaimContext& ctx, std::vector<ClaimRow>& rows,
                         std::vector<DataTable>& tables) {
  const VerifyInputs& in = ctx.in;
  const PlantParams& p = in.plant;
  const double r_star = in.reference.type == Reference::Type::step ? in.reference.value : 2.0;
  const double sq_amp = in.reference.type == Reference::Type::square ? in.reference.amplitude : 2.0;
  const double sq_period =
      in.reference.type == Reference::Type::square ? in.reference.period : 20.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const ClosedLoopNorms nrm = closed_loop_norms(in.design.gains.k);

  struct Point {
    double rho, worst, emin, emax, e_sim, settled_speed, tau_step, tau_square, dev_bound;
    bool singular, sim_ok;
  };
  std::vector<Point> pts;
  for (double rho : ctx.rho_grid) {
    ControllerSpec c = in.design;
    c.rho = rho;
    Point pt{};
    pt.rho = rho;
    const EquilibriumSet es = equilibrium_set(r_star, p, c);
    pt.singular = es.singular;
    pt.worst = es.singular ? nan : es.worst;
    pt.emin = INFINITY;
    pt.emax = -INFINITY;
    for (double e : es.error) {
      pt.emin = std::min(pt.emin, e);
      pt.emax = std::max(pt.emax, e);
    }
    SimulationProblem pb;
    pb.plant = p;
    pb.controller = c;
    pb.reference.type = Reference::Type::step;
    pb.reference.value = r_star;
    pb.x0 = in.x0;
    pb.t_final = in.t_steady;
    pb.integrator.output_dt = 1e-2;
    pb.integrator.max_steps = 1'000'000;
    const SimulationResult res = simulate(pb);
    pt.sim_ok = res.stats.status == Status::ok;
    pt.tau_step = res.traj.torque_peak_all_steps;
    if (pt.sim_ok && !res.traj.x.empty()) {
      const auto& xe = res.traj.x.back();
      pt.e_sim = r_star - xe[0];
      pt.settled_speed = std::max(std::abs(xe[1]), std::abs(xe[3]));
    } else {
      pt.e_sim = pt.settled_speed = nan;
    }
    SimulationProblem pq = pb;
    pq.reference = Reference{};
    pq.reference.type = Reference::Type::square;
    pq.reference.amplitude = sq_amp;
    pq.reference.offset = 0.0;
    pq.reference.period = sq_period;
    pq.t_final = 2.0 * sq_period;
    const SimulationResult rq = simulate(pq);
    pt.tau_square = rq.stats.status == Status::ok ? rq.traj.torque_peak_all_steps : nan;
    pt.dev_bound = combine_bound(p, c, softening_ingredients(p, rho), nrm, in.x0, std::abs(r_star))
                       .deviation_bound;
    pts.push_back(pt);
  }
  DataTable t{
      "steady_state_vs_rho",
      {"rho", "worst_equilibrium_error", "equilibrium_error_min", "equilibrium_error_max",
       "simulated_final_error", "deviation_bound", "torque_peak_step", "torque_peak_square"},
      {}};
  for (const auto& q : pts)
    t.rows.push_back(
        {q.rho, q.worst, q.emin, q.emax, q.e_sim, q.dev_bound, q.tau_step, q.tau_square});
  tables.push_back(t);

  auto at = [&](double rho) -> const Point& {
    size_t best = 0;
    for (size_t i = 0; i < pts.size(); ++i)
      if (std::abs(std::log(pts[i].rho / rho)) < std::abs(std::log(pts[best].rho / rho))) best = i;
    return pts[best];
  };
  // Peak of the worst error, the local log-log slope and where the 1/ϱ regime starts.
  size_t i_peak = 0;
  int increases = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (std::isfinite(pts[i].worst) &&
        (!std::isfinite(pts[i_peak].worst) || pts[i].worst > pts[i_peak].worst))
      i_peak = i;
    if (i > 0 && pts[i].worst > pts[i - 1].worst) ++increases;
  }
  double rho_regime = nan;
  for (size_t i = i_peak + 1; i < pts.size(); ++i) {
    const double s =
        std::log(pts[i].worst / pts[i - 1].worst) / std::log(pts[i].rho / pts[i - 1].rho);
    if (s < -0.5) {
      rho_regime = pts[i - 1].rho;
      break;
    }
  }
  const Point& first = pts.front();
  const Point& last = pts.back();
  const double slope_end = pts.size() > 1 ? std::log(last.worst / pts[pts.size() - 2].worst) /
                                                std::log(last.rho / pts[pts.size() - 2].rho)
                                          : nan;
  {
    ClaimRow r;
    r.id = "8.1";
    r.claim = "(23): y_ss depends on ϱ and lim_{ϱ→∞} y_ss = r*";
    r.paper = "y_ss → r*";
    r.toolkit = "worst steady-state error over the equilibrium set: " + fmt(first.worst, 3) +
                " rad at ϱ = " + fmt(first.rho) + ", " + fmt(last.worst, 3) +
                " at ϱ = " + fmt(last.rho) + " (local slope " + fmt(slope_end, 3) +
                " in log-log); 1/ϱ regime from ϱ ≈ " + fmt(rho_regime, 3);
    r.verdict = last.worst < pts[i_peak].worst && slope_end < -0.5 ? "holds" : "fails";
    r.evidence =
        "every θ ∈ [−α_l, α_r] is an equilibrium; e(θ) = r* − y*(θ) from the law at rest; ϱ "
        "k_m(α_l+α_r) = " +
        fmt(rho_regime * std::min(p.k_l, p.k_r) * (p.alpha_l + p.alpha_r), 3) +
        " where the regime starts";
    r.numbers = {{"worst_first", first.worst},
                 {"worst_last", last.worst},
                 {"slope_end", slope_end},
                 {"rho_regime_start", rho_regime}};
    rows.push_back(r);
  }
  {
    const Point& a = at(2.0);
    const Point& b = at(20.0);
    ClaimRow r;
    r.id = "8.2";
    r.claim =
        "Fig. 2 / Remark 5: tracking accuracy improves with larger ϱ (ϱ = 20 better than ϱ = 2)";
    r.paper = "larger ϱ → smaller steady-state error";
    r.toolkit = "worst error " + fmt(a.worst, 4) + " rad at ϱ = " + fmt(a.rho, 3) + " vs " +
                fmt(b.worst, 4) + " at ϱ = " + fmt(b.rho, 3) +
                " (simulated from x0: " + fmt(a.e_sim, 4) + " vs " + fmt(b.e_sim, 4) +
                "); the worst error rises to " + fmt(pts[i_peak].worst, 4) +
                " at ϱ = " + fmt(pts[i_peak].rho) + " (" + std::to_string(increases) +
                " increases along the sweep)";
    r.verdict = increases == 0
                    ? "holds"
                    : "holds only for ϱ ≥ " + fmt(pts[i_peak].rho, 3) + " (not monotone below)";
    r.evidence =
        "ϱ k (α_l+α_r) ≪ 1 up to ϱ ~ 1/(k(α_l+α_r)): T_s barely changes with ϱ there, while ι in "
        "the gap falls";
    r.numbers = {{"worst_rho2", a.worst},
                 {"worst_rho20", b.worst},
                 {"peak_rho", pts[i_peak].rho},
                 {"peak_worst", pts[i_peak].worst},
                 {"increases", double(increases)}};
    rows.push_back(r);
  }
  {
    const Point& a = at(2.0);
    const Point& b = at(20.0);
    const Point& c = at(1e3);
    const double slope_hi = std::log(last.tau_step / c.tau_step) / std::log(last.rho / c.rho);
    ClaimRow r;
    r.id = "8.3";
    r.claim = "Fig. 3: the control effort is proportional to the soft degree";
    r.paper = "τ ∝ ϱ";
    r.toolkit = "torque peak (step from x0) " + fmt(a.tau_step, 3) +
                " N·m at ϱ = " + fmt(a.rho, 3) + ", " + fmt(b.tau_step, 3) + " at " +
                fmt(b.rho, 3) + ", " + fmt(c.tau_step, 3) + " at " + fmt(c.rho, 3) + ", " +
                fmt(last.tau_step, 3) + " at " + fmt(last.rho, 3) +
                " (square wave: " + fmt(last.tau_square, 3) + "); log-log slope " +
                fmt(slope_hi, 3) + " over [" + fmt(c.rho, 3) + ", " + fmt(last.rho, 3) + "]";
    const bool prop =
        std::abs(std::log(b.tau_step / a.tau_step) / std::log(b.rho / a.rho) - 1.0) < 0.25 &&
        std::abs(slope_hi - 1.0) < 0.25;
    r.verdict = prop ? "holds" : "fails";
    r.evidence =
        "at small ϱ the peak is set by the initial transient and hardly depends on ϱ; at large ϱ "
        "it grows faster than ϱ (the law divides by ι, which falls like e^{−ϱk·dist} in the gap)";
    r.numbers = {{"tau_rho2", a.tau_step},
                 {"tau_rho20", b.tau_step},
                 {"tau_rho_max", last.tau_step},
                 {"slope_high", slope_hi}};
    rows.push_back(r);
  }
  {
    bool ok = true;
    int checked = 0;
    double worst_ratio = 0;
    for (const auto& q : pts) {
      if (q.singular) continue;
      ++checked;
      worst_ratio = std::max(worst_ratio, q.worst / q.dev_bound);
      if (q.worst > q.dev_bound * (1 + 1e-9)) ok = false;
    }
    ClaimRow r;
    r.id = "8.4";
    r.claim =
        "toolkit: the worst equilibrium error is below the corrected deviation bound (at rest y − "
        "r = −cᵀA_c⁻¹σ(θ))";
    r.paper = "—";
    r.toolkit = "max over " + std::to_string(checked) +
                " ϱ of worst error / deviation bound = " + fmt(worst_ratio, 4);
    r.verdict = ok ? "holds" : "fails";
    r.evidence =
        "two independent computations: equilibrium_set (law at rest) and the Theorem-4 bound";
    r.must_hold = true;
    r.passed = ok && checked > 0;
    r.numbers = {{"worst_ratio", worst_ratio}};
    rows.push_back(r);
  }
  {
    bool ok = true;
    int checked = 0;
    double worst_out = -INFINITY;
    for (const auto& q : pts) {
      if (q.singular || !q.sim_ok || !(q.settled_speed < 1e-6)) continue;
      ++checked;
      const double tol = 1e-6 + 1e-3 * (q.emax - q.emin);
      worst_out = std::max({worst_out, q.e_sim - q.emax, q.emin - q.e_sim});
      if (q.e_sim > q.emax + tol || q.e_sim < q.emin - tol) ok = false;
    }
    ClaimRow r;
    r.id = "8.5";
    r.claim =
        "toolkit: the simulated final error (settled runs) lies in the equilibrium set's error "
        "range";
    r.paper = "—";
    r.toolkit = std::to_string(checked) + " settled runs of " + fmt(in.t_steady) +
                " s; largest distance outside the range " + fmt(worst_out, 3) +
                " rad (≤ 0 expected)";
    r.verdict = ok ? "holds" : "fails";
    r.evidence = "settled: |ω_l|, |ω_m| < 1e-6 rad/s at the end";
    r.must_hold = true;
    r.passed = ok && checked > 0;
    r.numbers = {{"checked", double(checked)}, {"worst_outside", worst_out}};
    rows.push_back(r);
  }
}

}  // namespace gts
