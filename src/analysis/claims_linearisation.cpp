// Claims 4-6 of `gts verify`: exactness of the coordinate change (15) with the law (17),
// the modelling error σ of (18) along hard-plant trajectories, and Lemma 1.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "analysis/claims.hpp"
#include "analysis/linear_response.hpp"
#include "analysis/modelling_error.hpp"
#include "analysis/theorem4_bounds.hpp"
#include "control/fl_law.hpp"
#include "control/pole_placement.hpp"

namespace gts {

namespace {

bool same_plant(const PlantParams& a, const PlantParams& b) {
  for (int i = 0; i < kNumAllPlantParams; ++i)
    if (plant_param(a, i) != plant_param(b, i)) return false;
  return true;
}

struct SmoothRun {
  Status status = Status::ok;
  double t_end = 0.0;
  double residual = 0.0;     // max ‖ż − (Az + bu)‖∞ on the smooth plant
  double residual_z4 = 0.0;  // max |ż4 − u|
  double zdot_scale = 0.0;   // max ‖ż‖∞
  double u_scale = 0.0;      // max |u|
  double deviation = std::numeric_limits<double>::quiet_NaN();  // max |y − y_lin|
  double t_at = 0.0;                                            // time of the largest residual
};

SmoothRun run_smooth(const VerifyInputs& in, ControllerType type) {
  SimulationProblem pb;
  pb.plant = in.plant;
  pb.plant_model = PlantModel{DeadzoneKind::smooth, in.design.rho};
  pb.controller = in.design;
  pb.controller.type = type;
  pb.reference = in.reference;
  pb.x0 = in.x0;
  pb.t_final = in.t_final;
  pb.integrator.rtol = 1e-10;
  pb.integrator.atol = 1e-12;
  pb.integrator.output_dt = 1e-3;
  pb.integrator.max_steps = 2'000'000;
  const SimulationResult res = simulate(pb);
  SmoothRun r;
  r.status = res.stats.status;
  r.t_end = res.stats.t_end;
  const auto& tr = res.traj;
  const double rho = in.design.rho;
  for (size_t i = 0; i < tr.t.size(); ++i) {
    const PlantState<double> x = tr.x[i].head<4>();
    const FlCoordinates<double> c = fl_coordinates(x, in.plant, rho);
    const double u = -in.design.gains.k.dot(c.z) + in.design.gains.k_g * tr.ref[i];
    const Eigen::Vector4d res4 =
        linearisation_residual(x, tr.tau[i], u, in.plant, rho, pb.plant_model);
    const Eigen::Vector4d zd = res4 + chain_A() * c.z + chain_b() * u;
    if (res4.cwiseAbs().maxCoeff() > r.residual) {
      r.residual = res4.cwiseAbs().maxCoeff();
      r.t_at = tr.t[i];
    }
    r.residual_z4 = std::max(r.residual_z4, std::abs(res4[3]));
    r.zdot_scale = std::max(r.zdot_scale, zd.cwiseAbs().maxCoeff());
    r.u_scale = std::max(r.u_scale, std::abs(u));
  }
  if (piecewise_constant(in.reference) && !tr.t.empty()) {
    const Eigen::Vector4d z0 = fl_coordinates(in.x0, in.plant, rho).z;
    const std::vector<double> yl =
        linear_response(in.design.gains.k, in.design.gains.k_g, z0, in.reference, tr.t);
    r.deviation = 0.0;
    for (size_t i = 0; i < tr.t.size(); ++i)
      r.deviation = std::max(r.deviation, std::abs(tr.x[i][0] - yl[i]));
  }
  return r;
}

}  // namespace

void claims_linearisation(const ClaimContext& ctx, std::vector<ClaimRow>& rows,
                          std::vector<DataTable>& tables) {
  const VerifyInputs& in = ctx.in;
  const PlantParams& p = in.plant;
  const double rho_d = in.design.rho;

  // ---- 4 exactness on the smooth plant -------------------------------------------------------
  const SmoothRun sd = run_smooth(in, ControllerType::fl);
  const SmoothRun sp = run_smooth(in, ControllerType::fl_printed);
  {
    const bool ok = sd.status == Status::ok && sd.residual <= 1e-9 * std::max(1.0, sd.zdot_scale) &&
                    (std::isnan(sd.deviation) || sd.deviation <= 1e-6);
    ClaimRow r;
    r.id = "4.1";
    r.claim =
        "toolkit: (15) with the DERIVED law gives ż = A z + b u exactly on the smooth plant (D = "
        "T_s), for any J_l";
    r.paper = "—";
    r.toolkit =
        "max‖ż − (Az + bu)‖∞ = " + fmt(sd.residual, 2) + " (max‖ż‖∞ = " + fmt(sd.zdot_scale, 3) +
        "); max|y − y_lin| = " + fmt(sd.deviation, 2) + " rad over " + fmt(in.t_final) + " s";
    r.verdict = ok ? "holds" : "fails";
    r.evidence =
        "ż by the chain rule (∂z/∂x)·ẋ at every 1 ms sample; y_lin exact (matrix exponential); "
        "status " +
        std::string(to_string(sd.status));
    r.must_hold = true;
    r.passed = ok;
    r.numbers = {
        {"residual", sd.residual}, {"zdot_scale", sd.zdot_scale}, {"deviation", sd.deviation}};
    rows.push_back(r);
  }
  {
    const bool exact = sp.residual <= 1e-9 * std::max(1.0, sp.zdot_scale);
    ClaimRow r;
    r.id = "4.2";
    r.claim =
        "(15) with the law (17) AS PRINTED transforms (14) into (18) (exact on the smooth plant)";
    r.paper = "ż = A z + b u (+ σ from η only)";
    r.toolkit = "max|ż4 − u| = " + fmt(sp.residual_z4, 3) + " (max|u| = " + fmt(sp.u_scale, 3) +
                "); max|y − y_lin| = " + fmt(sp.deviation, 3) + " rad; status " +
                to_string(sp.status);
    r.verdict = exact ? "holds" : (p.J_l == 1.0 ? "fails" : "holds only when J_l = 1");
    r.evidence =
        "J_l = " + fmt(p.J_l) +
        ": (17) lacks the factor J_l on u and 1/J_l on c_l N0 ι θ̇; largest residual at t = " +
        fmt(sp.t_at) + " s";
    r.numbers = {
        {"residual_z4", sp.residual_z4}, {"u_scale", sp.u_scale}, {"deviation", sp.deviation}};
    rows.push_back(r);
  }

  // ---- 5 σ of (18) along hard-plant trajectories -------------------------------------------
  {
    double mis_d = 0, mis_p = 0, sig_scale = 0, worst_rel_d = 0;
    int id_p = -1, n = 0;
    bool ok = true;
    for (const auto& o : ctx.scenarios.outcomes) {
      if (o.samples == 0) continue;
      ++n;
      mis_d = std::max(mis_d, o.sigma_mismatch_derived);
      worst_rel_d = std::max(worst_rel_d, o.sigma_mismatch_derived / std::max(1.0, o.zdot_scale));
      if (o.sigma_mismatch_derived > 1e-9 * std::max(1.0, o.zdot_scale)) ok = false;
      if (o.sigma_mismatch_paper > mis_p) {
        mis_p = o.sigma_mismatch_paper;
        id_p = o.id;
        sig_scale = o.sigma_scale;
      }
    }
    ClaimRow r;
    r.id = "5.1";
    r.claim =
        "(18): σ = [0, N0η/J_l, −c_l N0η/J_l², −N0ιη/(J_l J_m) + (c_l²/J_l² − N0ι/J_l) N0η/J_l]ᵀ";
    r.paper = "σ4 with N0 ι/J_l";
    r.toolkit = "measured ż − (Az + bu) differs from the printed σ by up to " + fmt(mis_p, 3) +
                " (scenario " + std::to_string(id_p) + ", where max|σ| = " + fmt(sig_scale, 3) +
                "); the derived σ4 = (c_l²/J_l² − N0²ι/J_l)N0η/J_l − N0ιη/(J_l J_m) matches to " +
                fmt(mis_d, 2);
    r.verdict = p.N0 == 1.0 ? "holds (N0 = 1 here)" : "holds only when N0 = 1";
    r.evidence =
        "chain rule along " + std::to_string(n) + " hard-plant trajectories of the scenario set";
    r.numbers = {{"mismatch_paper_max", mis_p}, {"mismatch_derived_max", mis_d}};
    rows.push_back(r);
    ClaimRow t;
    t.id = "5.2";
    t.claim =
        "toolkit: the derived σ(θ) equals ż − (Az + bu) on the hard plant under the derived law";
    t.paper = "—";
    t.toolkit = "max‖σ_meas − σ_derived‖∞ / max(1, ‖ż‖∞) = " + fmt(worst_rel_d, 2) + " over " +
                std::to_string(n) + " scenarios";
    t.verdict = ok ? "holds" : "fails";
    t.evidence = "tolerance 1e-9 (rounding of ż4 − u, which cancel)";
    t.must_hold = true;
    t.passed = ok;
    t.numbers = {{"worst_relative_mismatch", worst_rel_d}};
    rows.push_back(t);
  }

  // ---- 6 Lemma 1 ---------------------------------------------------------------------------
  {
    DataTable tab{
        "sigma_bound_vs_rho",
        {"rho", "paper_sigma_star_over_rho_abs", "corrected_lemma1", "sup_theta_norm_sigma"},
        {}};
    int fail_theta = 0;
    double worst_ratio = 0, worst_rho = 0, worst_theta = 0;
    bool ok = true;
    for (double rho : ctx.rho_grid) {
      const SofteningIngredients s = softening_ingredients(p, rho);
      const double paper_abs = std::abs(s.lemma1.bound_paper);
      tab.rows.push_back({rho, paper_abs, s.lemma1.bound_corrected, s.lemma1.sup_norm_exact});
      if (s.lemma1.sup_norm_exact > paper_abs) ++fail_theta;
      const double ratio = s.lemma1.sup_norm_exact / paper_abs;
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        worst_rho = rho;
        worst_theta = s.sigma.theta_norm;
      }
      if (s.lemma1.sup_norm_exact > s.lemma1.bound_corrected * (1 + 1e-12)) ok = false;
    }
    tables.push_back(tab);
    DataTable meas{"sigma_measured_scenarios",
                   {"rho", "sup_t_norm_sigma", "sup_theta_norm_sigma", "paper_abs"},
                   {}};
    int fail_traj = 0, n_traj = 0, worst_id = -1;
    double worst_traj_ratio = 0, worst_meas_excess = -INFINITY;
    for (size_t i = 0; i < ctx.scenarios.outcomes.size(); ++i) {
      const auto& o = ctx.scenarios.outcomes[i];
      const auto& b = ctx.scenarios.bounds[i];
      if (o.samples == 0) continue;
      ++n_traj;
      const double paper_abs = std::abs(b.paper_sigma_star) / b.rho;
      if (o.sigma_measured_norm_sup > paper_abs) ++fail_traj;
      if (o.sigma_measured_norm_sup / paper_abs > worst_traj_ratio) {
        worst_traj_ratio = o.sigma_measured_norm_sup / paper_abs;
        worst_id = o.id;
      }
      const double tol = 1e-9 * std::max(1.0, o.zdot_scale);
      worst_meas_excess = std::max(worst_meas_excess, o.sigma_measured_norm_sup - b.sigma_norm_sup);
      if (o.sigma_measured_norm_sup > b.sigma_norm_sup + tol) ok = false;
      if (same_plant(ctx.scenarios.scenarios[i].plant, p))
        meas.rows.push_back({b.rho, o.sigma_measured_norm_sup, b.sigma_norm_sup, paper_abs});
    }
    tables.push_back(meas);
    const SofteningIngredients sdz = softening_ingredients(p, rho_d);
    ClaimRow r;
    r.id = "6.1";
    r.claim = "Lemma 1 (19): ‖σ(t)‖ ≤ σ*/ϱ with σ* as printed";
    r.paper = "σ*/ϱ = " + fmt(sdz.lemma1.bound_paper) + " at ϱ = " + fmt(rho_d);
    r.toolkit = "σ* < 0 at every ϱ (ln((1+e^{−ϱk_m w})/2) < 0): no norm is below it";
    r.verdict = "fails";
    r.evidence = "sup_θ‖σ(θ)‖ = " + fmt(sdz.lemma1.sup_norm_exact) + " > σ*/ϱ";
    r.numbers = {{"sigma_star_paper", sdz.lemma1.sigma_star_paper},
                 {"bound_paper", sdz.lemma1.bound_paper}};
    rows.push_back(r);
    ClaimRow a;
    a.id = "6.2";
    a.claim = "Lemma 1 with |σ*|: ‖σ(t)‖ ≤ |σ*|/ϱ";
    a.paper = "|σ*|/ϱ = " + fmt(std::abs(sdz.lemma1.bound_paper)) + " at ϱ = " + fmt(rho_d);
    a.toolkit = "sup_θ‖σ(θ)‖ = " + fmt(sdz.lemma1.sup_norm_exact) + "; exceeds |σ*|/ϱ at " +
                std::to_string(fail_theta) + "/" + std::to_string(ctx.rho_grid.size()) +
                " ϱ (up to " + fmt(worst_ratio, 3) + "×, ϱ = " + fmt(worst_rho) +
                ", θ = " + fmt(worst_theta) + "); measured sup_t‖σ(t)‖ exceeds it in " +
                std::to_string(fail_traj) + "/" + std::to_string(n_traj) + " scenarios";
    a.verdict = fail_theta == 0 && fail_traj == 0 ? "holds" : "fails";
    a.evidence = "worst trajectory: scenario " + std::to_string(worst_id) + " (" +
                 fmt(worst_traj_ratio, 3) +
                 "×); causes: sup|η| from (8) (claim 1.5), ι ≤ k_M (claim 2.1), N0 k_M/J_l for "
                 "N0²ι/J_l, c_l²/J_l for c_l²/J_l²";
    a.numbers = {{"rho_fail_count", double(fail_theta)},
                 {"scenario_fail_count", double(fail_traj)},
                 {"worst_ratio_theta", worst_ratio},
                 {"worst_ratio_trajectory", worst_traj_ratio}};
    rows.push_back(a);
    ClaimRow c;
    c.id = "6.3";
    c.claim =
        "toolkit: corrected Lemma 1, ‖σ(t)‖ ≤ sup_θ‖σ(θ)‖ ≤ (N0 sup|η|/J_l)√(1 + c_l²/J_l² + G²), "
        "G = max|c_l²/J_l² − ι(1/J_m + N0²/J_l)| over the true ι range";
    c.paper = "—";
    c.toolkit =
        "at ϱ = " + fmt(rho_d) + ": sup_θ‖σ‖ = " + fmt(sdz.lemma1.sup_norm_exact) + " ≤ " +
        fmt(sdz.lemma1.bound_corrected) + " (G = " + fmt(sdz.lemma1.g_max) +
        "); max over scenarios of sup_t‖σ(t)‖ − sup_θ‖σ(θ)‖ = " + fmt(worst_meas_excess, 3) +
        " (≤ 0 up to rounding)";
    c.verdict = ok ? "holds" : "fails";
    c.evidence =
        std::to_string(ctx.rho_grid.size()) + " ϱ and " + std::to_string(n_traj) + " trajectories";
    c.must_hold = true;
    c.passed = ok;
    c.numbers = {{"sup_norm_exact", sdz.lemma1.sup_norm_exact},
                 {"bound_corrected", sdz.lemma1.bound_corrected},
                 {"g_max", sdz.lemma1.g_max},
                 {"worst_measured_excess", worst_meas_excess}};
    rows.push_back(c);
  }
}

}  // namespace gts
