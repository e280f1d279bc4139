// Claims 1-3 of `gts verify`: the softening error (Theorem 1, (4), (7), (8), Theorem 2),
// the range of ι (below (16)) and Theorem 3 with its comparison (11)-(13).
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "analysis/claims.hpp"
#include "analysis/iota_range.hpp"
#include "analysis/modelling_error.hpp"
#include "analysis/softening_error_sup.hpp"
#include "model/deadzone.hpp"

namespace gts {

namespace {

// Dense uniform samples of f over [a, b] (n points) and over the gap ± 10ℓ (n/10 points):
// the largest |f| and the smallest/largest f.
struct DenseStats {
  double max_abs = 0.0, min = 0.0, max = 0.0, theta_max_abs = 0.0;
};
DenseStats dense_sample(const std::function<double(double)>& f, double a, double b, long n,
                        double ga, double gb) {
  DenseStats s;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -s.min;
  auto take = [&](double th) {
    const double v = f(th);
    if (std::abs(v) > s.max_abs) {
      s.max_abs = std::abs(v);
      s.theta_max_abs = th;
    }
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
  };
  for (long i = 0; i <= n; ++i) take(a + (b - a) * double(i) / double(n));
  for (long i = 0; i <= n / 10; ++i) take(ga + (gb - ga) * double(i) / double(n / 10));
  return s;
}

}  // namespace

namespace {

// Claims 1-3, each a member, on what they all read: the plant, the design's ϱ, the gap and the
// sweeps of sup|η| (softening_error_sup) and of the ι range over the ϱ grid.
struct DeadzoneClaims {
  const ClaimContext& ctx;
  const PlantParams& p;
  double rho_d;  // the design's ϱ
  double w;      // α_l + α_r
  double w_eff;  // length used for views and for ϱ(α_l+α_r) = 1 when there is no gap at all
  double km, kM, ln2;
  bool equal_k;
  std::vector<SofteningErrorSup> S;  // over ctx.rho_grid
  std::vector<IotaRange> I;          // over ctx.rho_grid
  SofteningErrorSup Sd;              // at the design's ϱ
  IotaRange Id;
  PaperBound8 B8d;
  double rho3;  // ϱ with ϱ(α_l+α_r) = 1: the models of Theorem 3 differ visibly

  // The claims, one each (defined below).
  void deadzone_tables(std::vector<DataTable>& tables) const;
  void claim_1_1(std::vector<ClaimRow>& rows) const;
  void claim_1_2(std::vector<ClaimRow>& rows) const;
  void claim_1_3(std::vector<ClaimRow>& rows) const;
  void claim_1_4(std::vector<ClaimRow>& rows) const;
  void claim_1_5(std::vector<ClaimRow>& rows) const;
  void claim_1_6(std::vector<ClaimRow>& rows) const;
  void claim_1_7(std::vector<ClaimRow>& rows) const;
  void claim_2_1(std::vector<ClaimRow>& rows) const;
  void claim_2_2(std::vector<ClaimRow>& rows) const;
  void claim_2_3(std::vector<ClaimRow>& rows) const;
  void claim_3_1(std::vector<ClaimRow>& rows) const;
  void claim_3_2(std::vector<ClaimRow>& rows) const;
  void claim_3_3(std::vector<ClaimRow>& rows) const;
};

DeadzoneClaims deadzone_claim_data(const ClaimContext& ctx) {
  const PlantParams& p = ctx.in.plant;
  const double rho_d = ctx.in.design.rho;
  const double w = p.alpha_l + p.alpha_r;
  const double w_eff = w > 0 ? w : 1.0 / (rho_d * std::max(p.k_l, p.k_r));
  DeadzoneClaims d{ctx,
                   p,
                   rho_d,
                   w,
                   w_eff,
                   std::min(p.k_l, p.k_r),
                   std::max(p.k_l, p.k_r),
                   std::log(2.0),
                   p.k_l == p.k_r,
                   {},
                   {},
                   softening_error_sup(p, rho_d),
                   iota_range(p, rho_d),
                   paper_bound_8(p, rho_d),
                   1.0 / w_eff};
  for (double rho : ctx.rho_grid) {
    d.S.push_back(softening_error_sup(p, rho));
    d.I.push_back(iota_range(p, rho));
  }
  return d;
}

// The sweep tables (sup|η| and the ι range against ϱ) and η(θ) at the design ϱ: a wide view
// and a zoom on the gap.
void DeadzoneClaims::deadzone_tables(std::vector<DataTable>& tables) const {
  DataTable t_sup{"eta_sup_vs_rho",
                  {"rho", "sup_abs_eta", "theta_at", "eta_at_alpha_r", "eta_at_minus_alpha_l",
                   "paper8_lower_printed", "paper8_upper_printed", "ln2_over_rho"},
                  {}};
  DataTable t_iota{
      "iota_range_vs_rho", {"rho", "iota_inf", "iota_sup", "k_m", "k_M", "k_l_plus_k_r"}, {}};
  for (size_t i = 0; i < ctx.rho_grid.size(); ++i) {
    const PaperBound8 b8 = paper_bound_8(p, ctx.rho_grid[i]);
    t_sup.rows.push_back({ctx.rho_grid[i], S[i].sup_abs, S[i].theta_sup_abs, S[i].eta_at_alpha_r,
                          S[i].eta_at_minus_alpha_l, b8.lower_printed, b8.upper_printed,
                          S[i].ln2_over_rho});
    t_iota.rows.push_back({ctx.rho_grid[i], I[i].inf, I[i].sup, km, kM, p.k_l + p.k_r});
  }
  tables.push_back(t_sup);
  tables.push_back(t_iota);

  // η(θ) at the design ϱ: a wide view and a zoom on the gap.
  {
    const double R = std::max({std::abs(Sd.theta_sup_abs), std::abs(Sd.theta_piece_max[2]),
                               std::abs(Sd.theta_piece_min[0]), 8.0 / (rho_d * km), 4 * w_eff});
    const double span = std::isfinite(R) ? 2.0 * R : 8.0 / (rho_d * km);
    for (int zoom = 0; zoom < 2; ++zoom) {
      DataTable t{zoom ? "eta_vs_theta_zoom" : "eta_vs_theta",
                  {"theta", "eta", "paper8_lower_printed", "paper8_upper_printed",
                   "paper8_lower_repaired", "paper8_upper_repaired", "sup_abs_eta", "ln2_over_rho"},
                  {}};
      const double a = zoom ? -p.alpha_l - 2 * w_eff : -span,
                   b = zoom ? p.alpha_r + 2 * w_eff : span;
      const int n = 1000;
      for (int i = 0; i <= n; ++i) {
        const double th = a + (b - a) * i / n;
        t.rows.push_back({th, softening_error_stable(th, p, rho_d), B8d.lower_printed,
                          B8d.upper_printed, B8d.lower_repaired, B8d.upper_repaired, Sd.sup_abs,
                          Sd.ln2_over_rho});
      }
      tables.push_back(t);
    }
  }
}

// 1.1 Theorem 1
void DeadzoneClaims::claim_1_1(std::vector<ClaimRow>& rows) const {
  double lo = INFINITY, hi = 0;
  for (const auto& s : S) {
    lo = std::min(lo, s.rho * s.sup_abs);
    hi = std::max(hi, s.rho * s.sup_abs);
  }
  ClaimRow r;
  r.id = "1.1";
  r.claim = "Theorem 1: the softening error η = Dead − T_s vanishes as ϱ → ∞";
  r.paper = "lim_{ϱ→∞} |η(θ)| = 0";
  r.toolkit = "sup_θ|η| = " + fmt(Sd.sup_abs) + " N·m at ϱ = " + fmt(rho_d) + "; ϱ·sup|η| ∈ [" +
              fmt(lo, 6) + ", " + fmt(hi, 6) + "] < ln 2 = 0.693147 over ϱ ∈ [" +
              fmt(ctx.rho_grid.front()) + ", " + fmt(ctx.rho_grid.back()) + "]";
  r.verdict = "holds";
  r.evidence = "every term of η on every piece is sp(x)/ϱ with x ≤ 0, so |η| < ln2/ϱ for all θ";
  r.numbers = {{"sup_abs_eta", Sd.sup_abs}, {"rho_times_sup_min", lo}, {"rho_times_sup_max", hi}};
  rows.push_back(r);
}

// 1.2 (4): T_s at the break points
void DeadzoneClaims::claim_1_2(std::vector<ClaimRow>& rows) const {
  const double Ts_ar = dead_smooth(p.alpha_r, p, rho_d), Ts_mal = dead_smooth(-p.alpha_l, p, rho_d);
  auto f = [&](double k) { return std::log(2.0 / (1.0 + std::exp(-rho_d * k * w))) / rho_d; };
  const double e_ar_kl = std::abs(Ts_ar - f(p.k_l)), e_ar_kr = std::abs(Ts_ar - f(p.k_r));
  const double e_mal_kr = std::abs(Ts_mal + f(p.k_r)), e_mal_kl = std::abs(Ts_mal + f(p.k_l));
  ClaimRow r;
  r.id = "1.2";
  r.claim =
      "(4): T_s[α_r] = (1/ϱ)ln(2/(1+e^{−ϱk(α_l+α_r)})) and T_s[−α_l] = −(same), printed once "
      "with k = k_l and once with k = k_r each";
  r.paper =
      "T_s[α_r] with k_l (1st line) and with k_r (2nd line); T_s[−α_l] with k_l (2nd line) and "
      "k_r (3rd line)";
  r.toolkit = "T_s(α_r) = " + fmt(Ts_ar, 8) + " (k_l formula off by " + fmt(e_ar_kl, 2) +
              ", k_r formula off by " + fmt(e_ar_kr, 2) + "); T_s(−α_l) = " + fmt(Ts_mal, 8) +
              " (k_r formula off by " + fmt(e_mal_kr, 2) + ", k_l formula off by " +
              fmt(e_mal_kl, 2) + ")";
  r.verdict = equal_k ? "holds (k_l = k_r here)"
                      : "holds only with k_l in T_s(α_r) and k_r in T_s(−α_l); the other two "
                        "printed forms fail";
  r.evidence = "ϱ = " + fmt(rho_d) + ", k_l = " + fmt(p.k_l) + ", k_r = " + fmt(p.k_r);
  r.numbers = {{"Ts_at_alpha_r", Ts_ar}, {"Ts_at_minus_alpha_l", Ts_mal}};
  rows.push_back(r);
}

// 1.3 (7): sign structure
void DeadzoneClaims::claim_1_3(std::vector<ClaimRow>& rows) const {
  ClaimRow r;
  r.id = "1.3";
  r.claim =
      "(7): 0 < η ≤ η(α_r) on θ ≥ α_r, η(−α_l) < η < η(α_r) in the gap, η(−α_l) ≤ η < 0 on θ ≤ "
      "−α_l";
  r.paper = "η(α_r) = (1/ϱ)ln((1+e^{−ϱk_r w})/2) = " +
            fmt(std::log((1 + std::exp(-rho_d * p.k_r * w)) / 2) / rho_d) +
            " (negative, so the first line is self-contradictory)";
  r.toolkit = "η(α_r) = " + fmt(Sd.eta_at_alpha_r) +
              " < 0, η(−α_l) = " + fmt(Sd.eta_at_minus_alpha_l) + " > 0; on θ ≥ α_r η ∈ [" +
              fmt(Sd.piece_min[2]) + ", " + fmt(Sd.piece_max[2]) + "], on θ ≤ −α_l η ∈ [" +
              fmt(Sd.piece_min[0]) + ", " + fmt(Sd.piece_max[0]) + "]";
  r.verdict = "fails";
  std::ostringstream ev;
  ev << "(7) puts η > 0 on θ ≥ α_r and η < 0 on θ ≤ −α_l, but η(α_r) < 0 < η(−α_l) at every ϱ";
  if (Sd.piece_max[2] > 0)
    ev << "; η changes sign on θ ≥ α_r: η(" << fmt(Sd.theta_piece_max[2])
       << ") = " << fmt(Sd.piece_max[2]) << " > 0";
  if (Sd.piece_min[0] < 0)
    ev << "; η changes sign on θ ≤ −α_l: η(" << fmt(Sd.theta_piece_min[0])
       << ") = " << fmt(Sd.piece_min[0]) << " < 0";
  ev << " (ϱ = " << fmt(rho_d) << ")";
  r.evidence = ev.str();
  r.numbers = {{"eta_at_alpha_r", Sd.eta_at_alpha_r},
               {"eta_at_minus_alpha_l", Sd.eta_at_minus_alpha_l},
               {"right_piece_max", Sd.piece_max[2]},
               {"left_piece_min", Sd.piece_min[0]}};
  rows.push_back(r);
}

// 1.4 (8) as printed
void DeadzoneClaims::claim_1_4(std::vector<ClaimRow>& rows) const {
  int empty = 0;
  for (double rho : ctx.rho_grid) {
    const PaperBound8 b = paper_bound_8(p, rho);
    if (b.lower_printed > b.upper_printed) ++empty;
  }
  ClaimRow r;
  r.id = "1.4";
  r.claim = "(8) as printed: −(1/ϱ)ln((1+e^{−ϱk_l w})/2) ≤ η(θ) ≤ (1/ϱ)ln((1+e^{−ϱk_r w})/2)";
  r.paper =
      "[" + fmt(B8d.lower_printed) + ", " + fmt(B8d.upper_printed) + "] N·m at ϱ = " + fmt(rho_d);
  r.toolkit = "lower bound > 0 > upper bound: the interval is empty at " + std::to_string(empty) +
              "/" + std::to_string(ctx.rho_grid.size()) + " ϱ of the sweep; η itself spans [" +
              fmt(Sd.min_value) + ", " + fmt(Sd.max_value) + "]";
  r.verdict = "fails";
  r.evidence = "θ = α_r: η = " + fmt(Sd.eta_at_alpha_r) + " is below the lower bound " +
               fmt(B8d.lower_printed);
  r.numbers = {{"lower_printed", B8d.lower_printed}, {"upper_printed", B8d.upper_printed}};
  rows.push_back(r);
}

// 1.5 (8) repaired
void DeadzoneClaims::claim_1_5(std::vector<ClaimRow>& rows) const {
  int fail = 0;
  double worst_ratio = 0, worst_rho = 0, worst_theta = 0;
  for (size_t i = 0; i < S.size(); ++i) {
    const PaperBound8 b = paper_bound_8(p, ctx.rho_grid[i]);
    const double tol = 1e-12 * S[i].sup_abs;
    const bool inside =
        S[i].min_value >= b.lower_repaired - tol && S[i].max_value <= b.upper_repaired + tol;
    if (!inside) ++fail;
    const double ratio =
        S[i].sup_abs / std::max(std::abs(b.lower_repaired), std::abs(b.upper_repaired));
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      worst_rho = ctx.rho_grid[i];
      worst_theta = S[i].theta_sup_abs;
    }
  }
  // The same check on the equal-rigidity variant k_l = k_r = (k_l + k_r)/2.
  PlantParams q = p;
  q.k_l = q.k_r = 0.5 * (p.k_l + p.k_r);
  int fail_eq = 0;
  for (double rho : ctx.rho_grid) {
    const SofteningErrorSup s = softening_error_sup(q, rho);
    const PaperBound8 b = paper_bound_8(q, rho);
    const double tol = 1e-12 * s.sup_abs;
    if (!(s.min_value >= b.lower_repaired - tol && s.max_value <= b.upper_repaired + tol))
      ++fail_eq;
  }
  ClaimRow r;
  r.id = "1.5";
  r.claim =
      "(8) with its signs repaired: η(α_r) ≤ η(θ) ≤ η(−α_l), i.e. sup|η| = (1/ϱ)ln(2/(1+e^{−ϱ k "
      "w}))";
  r.paper =
      "sup|η| = " + fmt(std::max(std::abs(B8d.lower_repaired), std::abs(B8d.upper_repaired))) +
      " N·m at ϱ = " + fmt(rho_d);
  r.toolkit = "sup|η| = " + fmt(Sd.sup_abs) + " N·m at θ = " + fmt(Sd.theta_sup_abs) +
              "; outside the interval at " + std::to_string(fail) + "/" + std::to_string(S.size()) +
              " ϱ; up to " + fmt(worst_ratio, 3) + "× the repaired bound (ϱ = " + fmt(worst_rho) +
              ", θ = " + fmt(worst_theta) + ")";
  r.verdict = fail == 0 ? "holds" : "holds only when k_l = k_r";
  r.evidence =
      "equal-rigidity variant k_l = k_r = " + fmt(q.k_l) + ": outside at " +
      std::to_string(fail_eq) + "/" + std::to_string(S.size()) +
      " ϱ; for k_l ≠ k_r the softer flank's term decays slower and η peaks far from the gap";
  r.numbers = {{"sup_abs_eta", Sd.sup_abs},
               {"theta_sup", Sd.theta_sup_abs},
               {"worst_ratio", worst_ratio},
               {"rho_fail_count", double(fail)},
               {"equal_k_fail_count", double(fail_eq)}};
  rows.push_back(r);
}

// 1.6 Theorem 2: cosh models
void DeadzoneClaims::claim_1_6(std::vector<ClaimRow>& rows) const {
  double worst_ratio = 0, worst_k = 0, worst_rho = 0;
  int viol = 0, n = 0;
  for (double k : {0.5 * (p.k_l + p.k_r), 1.0, 2.0, 5.0}) {
    PlantParams q = p;
    q.k_l = q.k_r = k;
    for (int sym = 0; sym < 2; ++sym) {
      const double al = sym ? 0.5 * w : p.alpha_l, ar = sym ? 0.5 * w : p.alpha_r;
      q.alpha_l = al;
      q.alpha_r = ar;
      for (double rho : ctx.rho_grid) {
        const ThetaGrid g = theta_grid(q, 2.0 * rho / k);
        const ThetaExtremum e = max_abs_on_grid(
            [&](double th) { return dead_hard(th, q) - dead_cosh(th, k, al, ar, rho); }, g);
        const double ratio = std::abs(e.value) / (k * ln2 / rho);
        ++n;
        if (ratio >= 1.0) ++viol;
        if (ratio > worst_ratio) {
          worst_ratio = ratio;
          worst_k = k;
          worst_rho = rho;
        }
      }
    }
  }
  ClaimRow r;
  r.id = "1.6";
  r.claim = "Theorem 2: for the cosh models (9)/(10) (k_l = k_r = k), |Dead − T'_s| < k ln2/ϱ";
  r.paper = "k ln2/ϱ";
  r.toolkit = "max over " + std::to_string(n) +
              " (k, α, ϱ) cases of sup|η'|/(k ln2/ϱ) = " + fmt(worst_ratio, 6) +
              " (k = " + fmt(worst_k) + ", ϱ = " + fmt(worst_rho) + "); sharp bound k ln2/(2ϱ)";
  r.verdict = viol == 0 ? "holds" : "fails";
  r.evidence =
      "(9) with ϱ is (3) with 2ϱ/k (claim 3.1), so sup|η'| = (k/2ϱ)ln(2/(1+e^{−2ϱ(α_l+α_r)})) < "
      "k ln2/(2ϱ): a factor-2 slack";
  r.numbers = {{"worst_ratio", worst_ratio}, {"violations", double(viol)}};
  rows.push_back(r);
}

// 1.7 toolkit: sup|η| computation and ln2/ϱ
void DeadzoneClaims::claim_1_7(std::vector<ClaimRow>& rows) const {
  bool ok = true;
  double worst_excess = -INFINITY;  // max (dense sample / computed sup) - 1
  double worst_ln2 = 0;
  for (size_t i = 0; i < S.size(); ++i) {
    const double rho = ctx.rho_grid[i];
    const double L = std::min(S[i].search_distance, 40.0 / (rho * km));
    const double ell = 1.0 / (rho * kM);
    const DenseStats d =
        dense_sample([&](double th) { return softening_error_stable(th, p, rho); }, -p.alpha_l - L,
                     p.alpha_r + L, 200000, -p.alpha_l - 10 * ell, p.alpha_r + 10 * ell);
    const double excess = d.max_abs / S[i].sup_abs - 1.0;
    worst_excess = std::max(worst_excess, excess);
    worst_ln2 = std::max(worst_ln2, S[i].sup_abs / S[i].ln2_over_rho);
    if (excess > 1e-12 || S[i].sup_abs >= S[i].ln2_over_rho) ok = false;
  }
  ClaimRow r;
  r.id = "1.7";
  r.claim =
      "toolkit: sup_θ|η| by root-finding η' on each piece is ≥ every dense sample and < ln2/ϱ";
  r.paper = "—";
  r.toolkit = "max(dense sample)/sup − 1 = " + fmt(worst_excess, 3) +
              " (≤ 0: no sample exceeds the sup); max sup|η|/(ln2/ϱ) = " + fmt(worst_ln2, 6);
  r.verdict = ok ? "holds" : "fails";
  r.evidence = "2.2·10⁵ samples per ϱ at " + std::to_string(S.size()) + " ϱ";
  r.must_hold = true;
  r.passed = ok;
  r.numbers = {{"worst_dense_excess", worst_excess}, {"max_sup_over_ln2_rho", worst_ln2}};
  rows.push_back(r);
}

// 2.1 ι range
void DeadzoneClaims::claim_2_1(std::vector<ClaimRow>& rows) const {
  int lo_fail = 0, hi_fail = 0;
  double min_inf = INFINITY, max_sup = 0, rho_min_inf = 0;
  for (size_t i = 0; i < I.size(); ++i) {
    if (I[i].inf < km) ++lo_fail;
    if (I[i].sup > kM) ++hi_fail;
    if (I[i].inf < min_inf) {
      min_inf = I[i].inf;
      rho_min_inf = ctx.rho_grid[i];
    }
    max_sup = std::max(max_sup, I[i].sup);
  }
  ClaimRow r;
  r.id = "2.1";
  r.claim = "below (16): k_m = min(k_l,k_r) ≤ ι(θ) ≤ k_M = max(k_l,k_r), ι bounded away from zero";
  r.paper = "[" + fmt(km) + ", " + fmt(kM) + "] N·m/rad";
  r.toolkit = "ι ∈ [" + fmt(Id.inf, 6) + ", " + fmt(Id.sup, 6) + "] at ϱ = " + fmt(rho_d) +
              "; inf ι < k_m at " + std::to_string(lo_fail) + "/" + std::to_string(I.size()) +
              " ϱ, sup ι > k_M at " + std::to_string(hi_fail) + "/" + std::to_string(I.size()) +
              "; inf ι = " + fmt(min_inf, 3) + " at ϱ = " + fmt(rho_min_inf) +
              " (→ 0 like e^{−ϱk·dist})";
  r.verdict = (lo_fail || hi_fail) ? "fails" : "holds";
  r.evidence = "ϱ = " + fmt(rho_d) + ": ι(" + fmt(Id.theta_inf) + ") = " + fmt(Id.inf, 6) + ", ι(" +
               fmt(Id.theta_sup) + ") = " + fmt(Id.sup, 6) + "; true range (0, k_l + k_r)";
  r.numbers = {{"iota_inf", Id.inf},
               {"iota_sup", Id.sup},
               {"theta_inf", Id.theta_inf},
               {"theta_sup", Id.theta_sup},
               {"min_iota_inf_over_sweep", min_inf}};
  rows.push_back(r);
}

// 2.2 toolkit ι range vs dense sampling
void DeadzoneClaims::claim_2_2(std::vector<ClaimRow>& rows) const {
  bool ok = true;
  double worst = 0;
  for (size_t i = 0; i < I.size(); ++i) {
    const double rho = ctx.rho_grid[i];
    const double L = 40.0 / (rho * km), ell = 1.0 / (rho * kM);
    const DenseStats d =
        dense_sample([&](double th) { return iota(th, p, rho); }, -p.alpha_l - L, p.alpha_r + L,
                     200000, -p.alpha_l - 10 * ell, p.alpha_r + 10 * ell);
    const double tol = 1e-13 * kM;
    worst = std::max({worst, I[i].inf - d.min, d.max - I[i].sup});
    if (d.min < I[i].inf - tol || d.max > I[i].sup + tol) ok = false;
    if (!(I[i].inf >= 0.0) || !(I[i].sup < p.k_l + p.k_r)) ok = false;
  }
  ClaimRow r;
  r.id = "2.2";
  r.claim =
      "toolkit: inf/sup of ι by root-finding λ = ι' contain every dense sample and lie in [0, "
      "k_l + k_r)";
  r.paper = "—";
  r.toolkit =
      "largest sample outside the computed range: " + fmt(worst, 3) + " N·m/rad (≤ 0 expected)";
  r.verdict = ok ? "holds" : "fails";
  r.evidence = "2.2·10⁵ samples per ϱ at " + std::to_string(I.size()) + " ϱ";
  r.must_hold = true;
  r.passed = ok;
  r.numbers = {{"worst_outside", worst}};
  rows.push_back(r);
}

// 2.3 Jacobian determinant of (15)
void DeadzoneClaims::claim_2_3(std::vector<ClaimRow>& rows) const {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst = 0;
  for (int i = 0; i < 500; ++i) {
    const double thl = 2 * U(rng), th = 3 * w_eff * U(rng) + 0.5 * (p.alpha_r - p.alpha_l);
    PlantState<double> x(thl, U(rng), p.N0 * thl + th, U(rng));
    const double io = iota(th, p, rho_d);
    const double det = fl_jacobian(x, p, rho_d).determinant();
    const double expect = std::pow(p.N0 * io / p.J_l, 2);
    worst = std::max(worst, std::abs(det - expect) / expect);
  }
  const double det_min = std::pow(p.N0 * I.back().inf / p.J_l, 2);
  ClaimRow r;
  r.id = "2.3";
  r.claim = "below (16): |∂z/∂x| = (N0 ι/J_l)² > 0, so (15) is a global diffeomorphism";
  r.paper = "(N0 ι/J_l)²";
  r.toolkit = "det(∂z/∂x) matches (N0ι/J_l)² to " + fmt(worst, 2) +
              " (relative, 500 random states, ϱ = " + fmt(rho_d) +
              "); its minimum over θ is (N0 inf ι/J_l)² = " + fmt(det_min, 3) +
              " at ϱ = " + fmt(ctx.rho_grid.back());
  r.verdict = "holds";
  r.evidence =
      "ι > 0 everywhere, but inf ι → 0 as ϱ grows: the inverse map becomes ill-conditioned "
      "(claim 2.1)";
  r.numbers = {{"det_rel_error", worst}, {"det_min_at_max_rho", det_min}};
  rows.push_back(r);
}

// 3 Theorem 3 and (11)-(13)
void DeadzoneClaims::claim_3_1(std::vector<ClaimRow>& rows) const {
  double diff_k2 = 0, diff_min_other = INFINITY, reparam = 0;
  for (double k : {0.5, 1.0, 2.0, 3.0}) {
    PlantParams q = p;
    q.k_l = q.k_r = k;
    const ThetaGrid g = theta_grid(q, rho3);
    const ThetaExtremum same = max_abs_on_grid(
        [&](double th) {
          return dead_smooth(th, q, rho3) - dead_cosh(th, k, p.alpha_l, p.alpha_r, rho3);
        },
        g);
    const ThetaExtremum rep = max_abs_on_grid(
        [&](double th) {
          return dead_smooth(th, q, 2.0 * rho3 / k) - dead_cosh(th, k, p.alpha_l, p.alpha_r, rho3);
        },
        g);
    if (k == 2.0)
      diff_k2 = std::abs(same.value);
    else
      diff_min_other = std::min(diff_min_other, std::abs(same.value));
    reparam = std::max(reparam, std::abs(rep.value));
  }
  ClaimRow r;
  r.id = "3.1";
  r.claim = "Theorem 3: for k_l = k_r = k, (3) and (9) are equivalent iff k = 2";
  r.paper = "equivalent iff k = 2; (9) is not a special case of (3)";
  r.toolkit = "same ϱ = " + fmt(rho3) + ": max|T_s − T'_s| = " + fmt(diff_k2, 2) + " at k = 2, ≥ " +
              fmt(diff_min_other, 3) + " for k ∈ {0.5, 1, 3}; but T'_s(ϱ) = T_s(2ϱ/k) to " +
              fmt(reparam, 2) + " N·m for every k";
  r.verdict =
      "holds only when both models use the same ϱ: (9) with soft degree ϱ is exactly (3) with "
      "2ϱ/k";
  r.evidence =
      "(k/2ϱ)ln[cosh(ϱ(θ−α_r))/cosh(ϱ(θ+α_l))] + k(θ+(α_l−α_r)/2) = (k/2ϱ)[sp(2ϱ(θ−α_r)) − "
      "sp(−2ϱ(θ+α_l))]";
  r.numbers = {{"diff_k2", diff_k2},
               {"diff_other_min", diff_min_other},
               {"reparametrisation_diff", reparam}};
  rows.push_back(r);
}

void DeadzoneClaims::claim_3_2(std::vector<ClaimRow>& rows) const {
  // (13): dD/dx = k [S(ϱ k x) − S(2ϱ x)]: sign at x = ±1/ϱ for k = 1 and k = 3.
  auto dD = [&](double x, double k) {
    return k * (detail::logistic(rho3 * k * x) - detail::logistic(2 * rho3 * x));
  };
  const double xm = -1.0 / rho3, xp = 1.0 / rho3;
  ClaimRow r;
  r.id = "3.2";
  r.claim = "(13): dD/dx > 0 for k > 2 and < 0 for 0 < k < 2 (for all x)";
  r.paper = "sign of dD/dx set by k alone";
  r.toolkit = "k = 1: dD/dx(" + fmt(xm) + ") = " + fmt(dD(xm, 1.0)) + ", dD/dx(" + fmt(xp) +
              ") = " + fmt(dD(xp, 1.0)) + "; k = 3: " + fmt(dD(xm, 3.0)) + ", " + fmt(dD(xp, 3.0));
  r.verdict = "fails";
  r.evidence =
      "dD/dx = k(e^{ϱkx} − e^{2ϱx})/((1+e^{ϱkx})(1+e^{2ϱx})) changes sign at x = 0; on the gap "
      "φ1, φ2 < 0 where the signs are the opposite of (13)";
  r.numbers = {{"dD_k1_neg", dD(xm, 1.0)}, {"dD_k1_pos", dD(xp, 1.0)}};
  rows.push_back(r);
}

void DeadzoneClaims::claim_3_3(std::vector<ClaimRow>& rows) const {
  // Which model is closer to Dead = 0 on [(α_r − α_l)/2, α_r] at equal ϱ.
  std::string txt;
  bool reversed = true;
  std::vector<std::pair<std::string, double>> nums;
  for (double k : {1.0, 3.0}) {
    PlantParams q = p;
    q.k_l = q.k_r = k;
    double dmin = INFINITY, dmax = -INFINITY, m3 = 0, m9 = 0;
    const double a = 0.5 * (p.alpha_r - p.alpha_l), b = p.alpha_r;
    for (int i = 1; i <= 1000; ++i) {
      const double th = a + (b - a) * i / 1000.0;
      const double t3 = dead_smooth(th, q, rho3), t9 = dead_cosh(th, k, p.alpha_l, p.alpha_r, rho3);
      dmin = std::min(dmin, t3 - t9);
      dmax = std::max(dmax, t3 - t9);
      m3 = std::max(m3, std::abs(t3));
      m9 = std::max(m9, std::abs(t9));
    }
    // Paper: k < 2 → T_s − T'_s < 0 ((3) better); k > 2 → > 0 ((9) better).
    const bool paper_sign_ok = k < 2 ? dmax < 0 : dmin > 0;
    if (paper_sign_ok) reversed = false;
    txt += (txt.empty() ? "" : "; ") + std::string("k = ") + fmt(k) + ": T_s − T'_s ∈ [" +
           fmt(dmin, 3) + ", " + fmt(dmax, 3) + "], max|T_s| = " + fmt(m3, 3) +
           ", max|T'_s| = " + fmt(m9, 3);
    nums.push_back({"k" + fmt(k) + "_diff_min", dmin});
    nums.push_back({"k" + fmt(k) + "_diff_max", dmax});
  }
  ClaimRow r;
  r.id = "3.3";
  r.claim =
      "after (13): between the break points (9) approximates Dead better for k > 2, (3) better "
      "for 0 < k < 2 (same ϱ)";
  r.paper = "T_s − T'_s < 0 for k < 2, > 0 for k > 2 on ((α_r−α_l)/2, α_r]";
  r.toolkit = txt + " (ϱ = " + fmt(rho3) + ")";
  r.verdict = reversed ? "fails (reversed: (9) is better for k < 2, (3) for k > 2)" : "holds";
  r.evidence =
      "with the same ϱ, (9) is (3) with soft degree 2ϱ/k, i.e. sharper exactly when k < 2: the "
      "comparison is between different effective softness";
  r.numbers = nums;
  rows.push_back(r);
}

}  // namespace

void claims_deadzone(const ClaimContext& ctx, std::vector<ClaimRow>& rows,
                     std::vector<DataTable>& tables) {
  const DeadzoneClaims d = deadzone_claim_data(ctx);
  d.deadzone_tables(tables);
  d.claim_1_1(rows);
  d.claim_1_2(rows);
  d.claim_1_3(rows);
  d.claim_1_4(rows);
  d.claim_1_5(rows);
  d.claim_1_6(rows);
  d.claim_1_7(rows);
  d.claim_2_1(rows);
  d.claim_2_2(rows);
  d.claim_2_3(rows);
  d.claim_3_1(rows);
  d.claim_3_2(rows);
  d.claim_3_3(rows);
}

}  // namespace gts
