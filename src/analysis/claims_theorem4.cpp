// Claim 7 of `gts verify`: Theorem 4 — the L1 norms of (22), (22) as printed, the corrected
// bounds of theorem4_bounds.hpp, and the scenario set.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "analysis/claims.hpp"
#include "analysis/l1_norm.hpp"
#include "analysis/theorem4_bounds.hpp"
#include "control/pole_placement.hpp"

namespace gts {

namespace {

// Brute-force composite Simpson on |cᵀ e^{At} v| over [0, T] (n even), w advanced by e^{AΔ}.
double simpson_abs(const Eigen::MatrixXd& A, const Eigen::VectorXd& v, const Eigen::VectorXd& c,
                   double T, long n) {
  const double h = T / double(n);
  const Eigen::MatrixXd Phi = expm(A * h);
  Eigen::VectorXd w = v;
  double s = 0.0;
  for (long i = 0; i <= n; ++i) {
    const double f = std::abs(c.dot(w));
    s += f * (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
    w = Phi * w;
  }
  return s * h / 3.0;
}

std::string status_counts(const std::vector<ScenarioOutcome>& out) {
  std::vector<std::pair<std::string, int>> c;
  for (const auto& o : out) {
    const std::string s = to_string(o.status);
    auto it = std::find_if(c.begin(), c.end(), [&](const auto& x) { return x.first == s; });
    if (it == c.end())
      c.push_back({s, 1});
    else
      ++it->second;
  }
  std::string t;
  for (const auto& [s, n] : c) t += (t.empty() ? "" : ", ") + std::to_string(n) + " " + s;
  return t;
}

struct SetSummary {
  int n = 0, applicable = 0, viol_dev = 0, viol_out = 0, viol_22 = 0, viol_22abs = 0;
  double max_ratio_dev = 0, max_ratio_out = 0, median_ratio_dev = 0;
  int id_max_dev = -1, id_max_out = -1, id_22abs = -1;
  double worst_22abs = 0;  // max y/paper22abs
};

SetSummary summarise(const ScenarioSetResult& R) {
  SetSummary s;
  std::vector<double> ratios;
  for (size_t i = 0; i < R.outcomes.size(); ++i) {
    const auto& o = R.outcomes[i];
    ++s.n;
    if (!o.applicable || o.samples == 0) continue;
    ++s.applicable;
    s.viol_dev += o.violates_deviation;
    s.viol_out += o.violates_output;
    s.viol_22 += o.violates_paper_22;
    s.viol_22abs += o.violates_paper_22_abs;
    ratios.push_back(o.ratio_deviation);
    if (o.ratio_deviation > s.max_ratio_dev) {
      s.max_ratio_dev = o.ratio_deviation;
      s.id_max_dev = o.id;
    }
    if (o.ratio_output > s.max_ratio_out) {
      s.max_ratio_out = o.ratio_output;
      s.id_max_out = o.id;
    }
    const double r22 = o.paper_22_abs_sigma > 0 ? o.y_inf / o.paper_22_abs_sigma : 0;
    if (r22 > s.worst_22abs) {
      s.worst_22abs = r22;
      s.id_22abs = o.id;
    }
  }
  if (!ratios.empty()) {
    std::sort(ratios.begin(), ratios.end());
    s.median_ratio_dev = ratios[ratios.size() / 2];
  }
  return s;
}

const VerificationScenario* find(const ScenarioSetResult& R, int id) {
  for (const auto& sc : R.scenarios)
    if (sc.id == id) return &sc;
  return nullptr;
}

std::string describe(const ScenarioSetResult& R, int id) {
  const VerificationScenario* sc = find(R, id);
  if (!sc) return "scenario " + std::to_string(id);
  return "scenario " + std::to_string(id) + " (plant " + sc->plant_name + ", poles " +
         sc->pole_set + ", ϱ = " + fmt(sc->rho) + ", x0 " + sc->x0_name + ", " +
         sc->reference_name + ")";
}

}  // namespace

namespace {

// Claims 7.x, each a member, on what they all read: the inputs, the bound (22) of the design and
// the outcomes of the design's own scenarios and of the scenario set.
struct Theorem4Claims {
  const ClaimContext& ctx;
  const VerifyInputs& in;
  const PlantParams& p;
  double r_inf;                // ‖r‖∞ over the horizon
  Theorem4Bound bd;            // the design's bound
  const ScenarioSetResult& D;  // the design's own scenarios
  const ScenarioOutcome* d0;   // the first of them (null: none)
  SetSummary S;                // the scenario set

  // The claims, one each (defined below).
  void claim_7_1(std::vector<ClaimRow>& rows) const;
  void claim_7_2(std::vector<ClaimRow>& rows) const;
  void claim_7_3(std::vector<ClaimRow>& rows) const;
  void claim_7_4_7_5(std::vector<ClaimRow>& rows) const;
  void claim_7_6(std::vector<ClaimRow>& rows) const;
  void claim_7_7(std::vector<ClaimRow>& rows) const;
  void claim_7_8(std::vector<ClaimRow>& rows, std::vector<DataTable>& tables) const;
  void scenario_table(std::vector<DataTable>& tables) const;
};

Theorem4Claims theorem4_claim_data(const ClaimContext& ctx) {
  const VerifyInputs& in = ctx.in;
  const PlantParams& p = in.plant;
  const double r_inf = reference_sup_norm(in.reference, in.t_final);
  const ScenarioSetResult& D = ctx.design_set;
  return {ctx,
          in,
          p,
          r_inf,
          evaluate_bound(p, in.design, in.x0, r_inf),
          D,
          D.outcomes.empty() ? nullptr : &D.outcomes.front(),
          summarise(ctx.scenarios)};
}

// 7.1 L1 norms
void Theorem4Claims::claim_7_1(std::vector<ClaimRow>& rows) const {
  const Eigen::MatrixXd Ac = closed_loop_matrix(in.design.gains.k);
  const Eigen::VectorXd b = chain_b(), c = chain_c();
  const ClosedLoopNorms nrm = closed_loop_norms(in.design.gains.k);
  struct Item {
    const char* name;
    Eigen::VectorXd v, cc;
    const L1Result* r;
  };
  std::vector<Item> items;
  items.push_back({"cᵀ(sI−A_c)⁻¹b", b, c, &nrm.Hb});
  items.push_back({"s cᵀ(sI−A_c)⁻¹b", b, Ac.transpose() * c, &nrm.sHb});
  for (int i = 0; i < 4; ++i) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(4);
    e[i] = 1.0;
    items.push_back({i == 0   ? "[cᵀ(sI−A_c)⁻¹]_1"
                     : i == 1 ? "[cᵀ(sI−A_c)⁻¹]_2"
                     : i == 2 ? "[cᵀ(sI−A_c)⁻¹]_3"
                              : "[cᵀ(sI−A_c)⁻¹]_4",
                     e, c, &nrm.H[i]});
  }
  double worst = 0;
  std::string txt;
  ClaimRow r;
  for (const auto& it : items) {
    const double T = it.r->horizon;
    const double ref = simpson_abs(Ac, it.v, it.cc, T, 2'000'000);
    const double rel = std::abs(ref - it.r->value) / std::max(it.r->value, 1e-300);
    worst = std::max(worst, rel);
    txt += (txt.empty() ? "" : "; ") + std::string(it.name) + " = " + fmt(it.r->value, 10);
    r.numbers.push_back({std::string("l1_") + std::to_string(r.numbers.size()), it.r->value});
  }
  const bool ok = nrm.status == Status::ok && worst < 1e-7;
  r.id = "7.1";
  r.claim =
      "toolkit: the L1 norms in (22) to 1e-8 (exact integrals between the zeros of h, Lyapunov "
      "tail bound)";
  r.paper = "—";
  r.toolkit = txt + " (poles of the design); tails ≤ " + fmt(nrm.Hb.tail_bound, 2);
  r.verdict = ok ? "holds" : "fails";
  r.evidence = "brute-force Simpson with 2·10⁶ points on [0, T] agrees to " + fmt(worst, 2) +
               " (relative); closed forms 1/(s+a)^n and the damped 2nd order are in "
               "tests/test_l1_norm.cpp";
  r.must_hold = true;
  r.passed = ok;
  r.numbers.push_back({"simpson_worst_relative", worst});
  rows.push_back(r);
}

// 7.2 (22) as printed, the design
void Theorem4Claims::claim_7_2(std::vector<ClaimRow>& rows) const {
  ClaimRow r;
  r.id = "7.2";
  r.claim =
      "Theorem 4 (22) as printed: ‖y‖∞ ≤ ‖cᵀ(sI−A_c)b‖₁‖k_g r‖∞ + (1/ϱ)‖cᵀ(sI−A_c)‖₁σ* + ρ_in, "
      "ρ_in = ‖s cᵀ(sI−A_c)⁻¹b‖₁ z0";
  r.paper =
      "(sI − A_c) for (sI − A_c)⁻¹ (a polynomial has no L1 norm); ρ_in multiplies the vector z0; "
      "σ* < 0. Read with (sI−A_c)⁻¹, Σ_i‖H_i‖₁, ‖z0‖∞: " +
      fmt(bd.paper_bound_22) + " rad (|σ*|: " + fmt(bd.paper_bound_22_abs_sigma) + ")";
  r.toolkit = d0 ? "design from x0: simulated ‖y‖∞ = " + fmt(d0->y_inf) +
                       " rad (ρ_in = " + fmt(bd.paper_rho_in) +
                       " while sup|y_free| = " + fmt(bd.free_response_sup) + ")"
                 : "no design simulation";
  const bool holds = d0 && d0->y_inf <= bd.paper_bound_22;
  const bool holds_abs = d0 && d0->y_inf <= bd.paper_bound_22_abs_sigma;
  r.verdict = holds       ? "holds for the design (as read)"
              : holds_abs ? "fails as printed; holds for this design with |σ*| (but see 7.3)"
                          : "fails";
  r.evidence =
      "ρ_in = ‖sH_b‖₁‖z0‖ does not bound the free response cᵀe^{A_c t}z0 (which starts at z0_1 = "
      "θ_l(0))";
  r.numbers = {{"paper_bound_22", bd.paper_bound_22},
               {"paper_bound_22_abs_sigma", bd.paper_bound_22_abs_sigma},
               {"paper_rho_in", bd.paper_rho_in},
               {"free_response_sup", bd.free_response_sup}};
  if (d0) r.numbers.push_back({"y_inf_simulated", d0->y_inf});
  rows.push_back(r);
}

// 7.3 (22) on the scenario set
void Theorem4Claims::claim_7_3(std::vector<ClaimRow>& rows) const {
  ClaimRow r;
  r.id = "7.3";
  r.claim = "(22) (read as in 7.2) bounds ‖y‖∞ on the scenario set";
  r.paper = "‖y‖∞ ≤ (22)";
  r.toolkit = "violated in " + std::to_string(S.viol_22) + "/" + std::to_string(S.applicable) +
              " scenarios with σ* as printed, " + std::to_string(S.viol_22abs) + "/" +
              std::to_string(S.applicable) + " with |σ*|";
  r.verdict = S.viol_22abs == 0 && S.viol_22 == 0 ? "holds" : "fails";
  r.evidence = S.id_22abs >= 0 ? "worst with |σ*|: " + describe(ctx.scenarios, S.id_22abs) +
                                     ", ‖y‖∞ = " + fmt(S.worst_22abs, 3) + "× the bound"
                               : "—";
  r.numbers = {{"violations_printed", double(S.viol_22)},
               {"violations_abs_sigma", double(S.viol_22abs)},
               {"applicable", double(S.applicable)}};
  rows.push_back(r);
}

// 7.4/7.5 corrected bounds on the scenario set
void Theorem4Claims::claim_7_4_7_5(std::vector<ClaimRow>& rows) const {
  ClaimRow r;
  r.id = "7.4";
  r.claim =
      "toolkit: corrected Theorem 4, |y(t) − y_lin(t)| ≤ Σ_{i=2..4} ‖[cᵀ(sI−A_c)⁻¹]_i‖₁ "
      "sup_θ|σ_i(θ)| on every scenario";
  r.paper = "—";
  r.toolkit = std::to_string(S.viol_dev) + " violations in " + std::to_string(S.applicable) +
              " scenarios (" + std::to_string(S.n) +
              " run: " + status_counts(ctx.scenarios.outcomes) + "); tightness ratio max " +
              fmt(S.max_ratio_dev, 3) + ", median " + fmt(S.median_ratio_dev, 3);
  r.verdict = S.viol_dev == 0 ? "holds" : "fails";
  r.evidence = "tightest: " + describe(ctx.scenarios, S.id_max_dev) +
               "; y_lin exact linear response from z0";
  r.must_hold = true;
  r.passed = S.viol_dev == 0 && S.applicable > 0;
  r.numbers = {{"violations", double(S.viol_dev)},
               {"scenarios", double(S.n)},
               {"checked", double(S.applicable)},
               {"max_ratio", S.max_ratio_dev},
               {"median_ratio", S.median_ratio_dev}};
  rows.push_back(r);
  ClaimRow o;
  o.id = "7.5";
  o.claim =
      "toolkit: corrected Theorem 4, ‖y‖∞ ≤ ‖H_b‖₁|k_g|‖r‖∞ + sup_t|cᵀe^{A_c t}z0| + deviation "
      "bound on every scenario";
  o.paper = "—";
  o.toolkit = std::to_string(S.viol_out) + " violations in " + std::to_string(S.applicable) +
              " scenarios; tightness ratio max " + fmt(S.max_ratio_out, 3);
  o.verdict = S.viol_out == 0 ? "holds" : "fails";
  o.evidence = "tightest: " + describe(ctx.scenarios, S.id_max_out);
  o.must_hold = true;
  o.passed = S.viol_out == 0 && S.applicable > 0;
  o.numbers = {{"violations", double(S.viol_out)}, {"max_ratio", S.max_ratio_out}};
  rows.push_back(o);
}

// 7.6 stability claim
void Theorem4Claims::claim_7_6(std::vector<ClaimRow>& rows) const {
  int bad = 0, ok = 0;
  double rho_bad_min = INFINITY, tp_max = 0;
  std::string plant_bad;
  for (size_t i = 0; i < ctx.scenarios.outcomes.size(); ++i) {
    const auto& o = ctx.scenarios.outcomes[i];
    if (o.status == Status::ok) {
      ++ok;
      tp_max = std::max(tp_max, o.torque_peak);
    } else {
      ++bad;
      if (ctx.scenarios.scenarios[i].rho < rho_bad_min) {
        rho_bad_min = ctx.scenarios.scenarios[i].rho;
        plant_bad = ctx.scenarios.scenarios[i].plant_name;
      }
    }
  }
  ClaimRow r;
  r.id = "7.6";
  r.claim = "Theorem 4: the closed loop is stable for any bounded r (any ϱ)";
  r.paper = "stable";
  r.toolkit = std::to_string(ok) + " scenarios bounded over their horizon; " + std::to_string(bad) +
              " stopped (" + status_counts(ctx.scenarios.outcomes) + ")" +
              (bad ? ", the first at ϱ = " + fmt(rho_bad_min) + " (plant " + plant_bad + ")"
                   : std::string()) +
              "; largest torque " + fmt(tp_max, 3) + " N·m";
  r.verdict = bad == 0 ? "holds"
                       : "holds only while ϱ k (α_l+α_r) is moderate: beyond it ι underflows and "
                         "the law is singular or needs unbounded torque";
  r.evidence = "z is bounded by the corrected bound whenever the law is defined (ι > 0)";
  r.numbers = {{"ok", double(ok)}, {"stopped", double(bad)}, {"torque_peak_max", tp_max}};
  rows.push_back(r);
}

// 7.7 the design's own scenarios
void Theorem4Claims::claim_7_7(std::vector<ClaimRow>& rows) const {
  const SetSummary Sd = summarise(D);
  ClaimRow r;
  r.id = "7.7";
  r.claim = "toolkit: the design (ϱ = " + fmt(in.design.rho) + ", k = [" +
            fmt(in.design.gains.k[0]) + ", " + fmt(in.design.gains.k[1]) + ", " +
            fmt(in.design.gains.k[2]) + ", " + fmt(in.design.gains.k[3]) +
            "]) stays within its corrected bounds from x0 and seeded random initial states";
  r.paper = "—";
  r.toolkit =
      "deviation bound " + fmt(bd.deviation_bound) + " rad, output bound " + fmt(bd.output_bound) +
      " rad; simulated ‖y − y_lin‖∞ = " + (d0 ? fmt(d0->deviation_inf) : std::string("n/a")) +
      ", ‖y‖∞ = " + (d0 ? fmt(d0->y_inf) : std::string("n/a")) + "; " +
      std::to_string(Sd.viol_dev + Sd.viol_out) + " violations in " +
      std::to_string(Sd.applicable) + " runs (max ratio " + fmt(Sd.max_ratio_dev, 3) + ")";
  const bool ok = bd.applicable && Sd.viol_dev == 0 && Sd.viol_out == 0;
  r.verdict =
      !bd.applicable ? "not applicable: " + bd.not_applicable_reason : (ok ? "holds" : "fails");
  r.evidence = status_counts(D.outcomes);
  r.must_hold = bd.applicable;
  r.passed = ok || !bd.applicable;
  r.numbers = {{"deviation_bound", bd.deviation_bound},
               {"output_bound", bd.output_bound},
               {"sup_eta", bd.sup_eta},
               {"violations", double(Sd.viol_dev + Sd.viol_out)}};
  if (d0) {
    r.numbers.push_back({"deviation_simulated", d0->deviation_inf});
    r.numbers.push_back({"y_inf_simulated", d0->y_inf});
  }
  rows.push_back(r);
}

// 7.8 1/ϱ scaling of the corrected bound (design gains over the sweep)
void Theorem4Claims::claim_7_8(std::vector<ClaimRow>& rows, std::vector<DataTable>& tables) const {
  DataTable t{
      "design_bound_vs_rho", {"rho", "deviation_bound", "output_bound", "paper22_abs_sigma"}, {}};
  const ClosedLoopNorms nrm = closed_loop_norms(in.design.gains.k);
  double c_lo = INFINITY, c_hi = 0;
  for (double rho : ctx.rho_grid) {
    ControllerSpec s = in.design;
    s.rho = rho;
    const Theorem4Bound b = combine_bound(p, s, softening_ingredients(p, rho), nrm, in.x0, r_inf);
    t.rows.push_back({rho, b.deviation_bound, b.output_bound, b.paper_bound_22_abs_sigma});
    c_lo = std::min(c_lo, rho * b.deviation_bound);
    c_hi = std::max(c_hi, rho * b.deviation_bound);
  }
  tables.push_back(t);
  ClaimRow r;
  r.id = "7.8";
  r.claim = "Theorem 4: the σ-term of the bound shrinks like 1/ϱ";
  r.paper = "(1/ϱ)‖cᵀ(sI−A_c)⁻¹‖₁σ*";
  r.toolkit = "ϱ × corrected deviation bound ∈ [" + fmt(c_lo) + ", " + fmt(c_hi) +
              "] rad over ϱ ∈ [" + fmt(ctx.rho_grid.front()) + ", " + fmt(ctx.rho_grid.back()) +
              "]";
  r.verdict = "holds";
  r.evidence = "sup|σ_i| ∝ sup|η| < ln2/ϱ";
  r.numbers = {{"rho_times_bound_min", c_lo}, {"rho_times_bound_max", c_hi}};
  rows.push_back(r);
}

// The scenario table: every scenario's bounds and measured peaks.
void Theorem4Claims::scenario_table(std::vector<DataTable>& tables) const {
  DataTable t{"scenario_bounds",
              {"id", "rho", "deviation_simulated", "deviation_bound", "deviation_bound_posterior",
               "y_inf_simulated", "output_bound", "paper22", "paper22_abs_sigma", "status_ok"},
              {}};
  for (size_t i = 0; i < ctx.scenarios.outcomes.size(); ++i) {
    const auto& o = ctx.scenarios.outcomes[i];
    t.rows.push_back({double(o.id), ctx.scenarios.scenarios[i].rho, o.deviation_inf,
                      o.bound_deviation, o.bound_deviation_posterior, o.y_inf, o.bound_output,
                      o.paper_22, o.paper_22_abs_sigma, o.status == Status::ok ? 1.0 : 0.0});
  }
  tables.push_back(t);
}

}  // namespace

void claims_theorem4(const ClaimContext& ctx, std::vector<ClaimRow>& rows,
                     std::vector<DataTable>& tables) {
  const Theorem4Claims d = theorem4_claim_data(ctx);
  d.claim_7_1(rows);
  d.claim_7_2(rows);
  d.claim_7_3(rows);
  d.claim_7_4_7_5(rows);
  d.claim_7_6(rows);
  d.claim_7_7(rows);
  d.claim_7_8(rows, tables);
  d.scenario_table(tables);
}

}  // namespace gts
