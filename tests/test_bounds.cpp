// sup|η|, the ι range, sup|σ_i| and the Theorem-4 bound ingredients (analysis/) against
// dense sampling of the model's own formulas (model/deadzone.hpp), closed forms at the break
// points and structural results (equal rigidities, the cosh re-parametrisation).
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "analysis/iota_range.hpp"
#include "analysis/modelling_error.hpp"
#include "analysis/softening_error_sup.hpp"
#include "analysis/theorem4_bounds.hpp"
#include "model/deadzone.hpp"
#include "model/errors.hpp"
#include "support/paper_cases.hpp"

using namespace gts;

namespace {

PlantParams with(PlantParams p, double kl, double kr, double al, double ar) {
  p.k_l = kl;
  p.k_r = kr;
  p.alpha_l = al;
  p.alpha_r = ar;
  return p;
}

std::vector<PlantParams> plants() {
  const PlantParams paper = test::paper_plant();
  return {paper,
          test::generic_plant(),
          with(paper, 0.3, 0.2, 0.002, 0.001),      // k_l > k_r
          with(paper, 0.25, 0.25, 0.0015, 0.0015),  // equal rigidities, symmetric gap
          with(paper, 0.2, 0.3, 0.0, 0.0),          // no gap at all
          with(paper, 20.0, 30.0, 0.02, 0.01)};     // stiff, wide
}

// max, min, max|·| of f on n uniform samples over [a, b] plus the given extra points.
struct Samples {
  double max = -INFINITY, min = INFINITY, max_abs = 0;
};
Samples sample(const std::function<double(double)>& f, double a, double b, long n,
               std::initializer_list<double> extra) {
  Samples s;
  auto take = [&](double th) {
    const double v = f(th);
    s.max = std::max(s.max, v);
    s.min = std::min(s.min, v);
    s.max_abs = std::max(s.max_abs, std::abs(v));
  };
  for (long i = 0; i <= n; ++i) take(a + (b - a) * double(i) / double(n));
  for (double x : extra) take(x);
  return s;
}

}  // namespace

TEST_CASE("sup|η| is at least every dense sample and is attained", "[bounds]") {
  for (const PlantParams& p : plants())
    for (double rho : {1.0, 20.0, 1e3, 1e5}) {
      const SofteningErrorSup s = softening_error_sup(p, rho);
      const double km = std::min(p.k_l, p.k_r);
      const double L = 30.0 / (rho * km), w = p.alpha_l + p.alpha_r;
      // The model's η = dead_hard - dead_smooth (deadzone.hpp), not the stable form.
      auto eta = [&](double th) { return softening_error(th, p, rho); };
      const Samples wide =
          sample(eta, -p.alpha_l - L, p.alpha_r + L, 400000, {-p.alpha_l, p.alpha_r});
      const Samples gap = sample(eta, -p.alpha_l - 2 * w, p.alpha_r + 2 * w, 20000, {});
      const double best = std::max(wide.max_abs, gap.max_abs);
      CAPTURE(p.k_l, p.k_r, p.alpha_l, p.alpha_r, rho, s.sup_abs, s.theta_sup_abs, best);
      CHECK(best <= s.sup_abs * (1 + 1e-9) + 1e-16);  // no sample above the sup
      CHECK(s.sup_abs <= best * (1 + 2e-5) + 1e-16);  // and the sup is (nearly) sampled
      CHECK(std::max(wide.max, gap.max) <= s.max_value * (1 + 1e-9) + 1e-16);
      CHECK(std::min(wide.min, gap.min) >= s.min_value * (1 + 1e-9) - 1e-16);
      // The rigorous bound |η| < ln2/ϱ (equality only to rounding when ϱ k (α_l+α_r) ≫ 1).
      CHECK(s.sup_abs <= std::log(2.0) / rho * (1 + 4e-16));
      CHECK(s.tail_bound < 1e-12 * std::max(s.sup_abs, 1e-300));
    }
}

TEST_CASE("η at the break points: k_l at α_r, k_r at -α_l (not as in (4)/(7))", "[bounds]") {
  for (const PlantParams& p : plants())
    for (double rho : {0.5, 20.0, 3e3}) {
      const double w = p.alpha_l + p.alpha_r;
      const SofteningErrorSup s = softening_error_sup(p, rho);
      const double ar = -std::log(2.0 / (1.0 + std::exp(-rho * p.k_l * w))) / rho;
      const double al = std::log(2.0 / (1.0 + std::exp(-rho * p.k_r * w))) / rho;
      CHECK(std::abs(s.eta_at_alpha_r - ar) <= 1e-15 + 1e-12 * std::abs(ar));
      CHECK(std::abs(s.eta_at_minus_alpha_l - al) <= 1e-15 + 1e-12 * std::abs(al));
      // (8) as printed is the empty interval [-η(α_r)-form, η(-α_l)-form] with lower > upper.
      const PaperBound8 b = paper_bound_8(p, rho);
      if (w > 0) CHECK(b.lower_printed > b.upper_printed);
      CHECK(std::abs(b.lower_repaired - s.eta_at_alpha_r) <= 1e-15 + 1e-12 * std::abs(ar));
    }
}

TEST_CASE("the stable η agrees with the model's η where the latter has no cancellation",
          "[bounds]") {
  const PlantParams p = test::generic_plant();
  for (double rho : {2.0, 200.0})
    for (int i = -200; i <= 200; ++i) {
      const double th = i * 0.05 / (rho * p.k_l);
      const double a = softening_error_stable(th, p, rho), b = softening_error(th, p, rho);
      CHECK(std::abs(a - b) <= 1e-12 * (std::abs(b) + std::abs(dead_hard(th, p))) + 1e-18);
    }
}

TEST_CASE("equal rigidities: sup|η| is at a break point, so the repaired (8) holds", "[bounds]") {
  const PlantParams q = with(test::paper_plant(), 0.25, 0.25, 0.002, 0.001);
  for (double rho : test::logspace(1, 1e4, 9)) {
    const SofteningErrorSup s = softening_error_sup(q, rho);
    const double ends = std::max(std::abs(s.eta_at_alpha_r), std::abs(s.eta_at_minus_alpha_l));
    CHECK(std::abs(s.sup_abs - ends) <= 1e-14 * ends);
    CHECK(s.piece_max[2] == 0.0);  // η ≤ 0 on θ ≥ α_r
    CHECK(s.piece_min[0] == 0.0);  // η ≥ 0 on θ ≤ -α_l
  }
  // Unequal rigidities: η changes sign on the outer pieces (the paper's (7) says it cannot).
  const SofteningErrorSup s = softening_error_sup(test::paper_plant(), 20.0);
  CHECK(s.piece_max[2] > 0.0);
  CHECK(s.eta_at_alpha_r < 0.0);
  CHECK(s.sup_abs > 10 * std::abs(s.eta_at_minus_alpha_l));
}

TEST_CASE("sup|η| tends to ln2/ϱ when ϱ k (α_l+α_r) is large", "[bounds]") {
  const PlantParams p = test::paper_plant();
  const double rho = 1e5;  // ϱ k_l (α_l+α_r) = 60
  const SofteningErrorSup s = softening_error_sup(p, rho);
  CHECK(s.sup_abs * rho / std::log(2.0) > 1 - 1e-12);
  CHECK(s.sup_abs * rho / std::log(2.0) <= 1.0 + 4e-16);
}

TEST_CASE("ι range contains every dense sample and violates k_m ≤ ι ≤ k_M", "[bounds]") {
  for (const PlantParams& p : plants())
    for (double rho : {1.0, 20.0, 1e3, 1e4}) {
      const IotaRange r = iota_range(p, rho);
      const double km = std::min(p.k_l, p.k_r), kM = std::max(p.k_l, p.k_r);
      const double L = 40.0 / (rho * km), w = p.alpha_l + p.alpha_r;
      auto io = [&](double th) { return iota(th, p, rho); };
      const Samples a = sample(io, -p.alpha_l - L, p.alpha_r + L, 400000, {});
      const Samples g = sample(io, -p.alpha_l - 2 * w, p.alpha_r + 2 * w, 20000, {});
      CAPTURE(p.k_l, p.k_r, p.alpha_l, p.alpha_r, rho, r.inf, r.sup);
      CHECK(std::min(a.min, g.min) >= r.inf - 1e-14 * kM);
      CHECK(std::max(a.max, g.max) <= r.sup + 1e-14 * kM);
      CHECK(r.inf >= 0.0);
      CHECK(r.sup < p.k_l + p.k_r);
      if (w > 0 || p.k_l != p.k_r) CHECK(r.inf < km);  // below k_m
      CHECK(r.sup >= kM);
      if (p.k_l < p.k_r) {
        // Mathematically ι > k_r far right (the excess may be below double resolution of ι
        // itself): ln(k_l S(b)) − ln(k_r S(−a)) = ln(k_l/k_r) − sp(−b) + sp(a) > 0 there.
        // Beyond θ* = [k_l α_l + k_r α_r + ln(k_r/k_l)/ϱ]/(k_r − k_l) the softer flank wins.
        const double ts = (p.k_l * p.alpha_l + p.k_r * p.alpha_r + std::log(p.k_r / p.k_l) / rho) /
                          (p.k_r - p.k_l);
        const double th = 2 * ts + 1.0 / (rho * km);
        auto sp = [](double x) {
          return x > 0 ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x));
        };
        const double a_ = rho * p.k_r * (th - p.alpha_r), b_ = -rho * p.k_l * (th + p.alpha_l);
        CHECK(std::log(p.k_l / p.k_r) - sp(-b_) + sp(a_) > 0.0);
      }
      if (p.k_l == p.k_r) CHECK(r.sup <= kM);  // equal k: ι < k everywhere
    }
  // ι → 0 inside the gap as ϱ grows: ι(centre) ≈ k_r e^{-ϱ k_r α_r'} + k_l e^{-ϱ k_l α_l'}.
  const PlantParams p = test::paper_plant();
  CHECK(iota_range(p, 1e4).inf < 0.1 * iota_range(p, 1e2).inf);
}

TEST_CASE("sup|σ_i| over θ against dense sampling of the derived σ", "[bounds]") {
  for (const PlantParams& p : {test::paper_plant(), test::generic_plant()})
    for (double rho : {2.0, 200.0, 5e3}) {
      const SofteningErrorSup e = softening_error_sup(p, rho);
      const SigmaSup s = sigma_sup(p, rho, e);
      const double km = std::min(p.k_l, p.k_r), L = 30.0 / (rho * km);
      const double w = p.alpha_l + p.alpha_r;
      for (int i = 1; i < 4; ++i) {
        auto f = [&](double th) { return sigma_derived(th, p, rho)[i]; };
        const Samples a = sample(f, -p.alpha_l - L, p.alpha_r + L, 200000, {-p.alpha_l, p.alpha_r});
        const Samples g = sample(f, -p.alpha_l - 2 * w, p.alpha_r + 2 * w, 20000, {});
        const double best = std::max(a.max_abs, g.max_abs);
        CAPTURE(rho, i, s.entry[i], best);
        CHECK(best <= s.entry[i] * (1 + 1e-9));
        CHECK(s.entry[i] <= best * (1 + 1e-4));
      }
      const IotaRange io = iota_range(p, rho);
      const Lemma1Bound l1 = lemma1_bound(p, rho, e, io, s);
      CHECK(l1.sup_norm_exact <= l1.bound_corrected * (1 + 1e-12));
      CHECK(l1.sigma_star_paper < 0.0);  // as printed: negative
    }
}

TEST_CASE("the cosh model (9) with ϱ is the model (3) with 2ϱ/k", "[bounds]") {
  for (double k : {0.3, 1.0, 2.0, 5.0})
    for (double rho : {1.0, 50.0, 2000.0}) {
      PlantParams q = with(test::paper_plant(), k, k, 0.002, 0.001);
      for (int i = -100; i <= 100; ++i) {
        const double th = i * 4e-3;
        const double a = dead_cosh(th, k, q.alpha_l, q.alpha_r, rho);
        const double b = dead_smooth(th, q, 2.0 * rho / k);
        CHECK(std::abs(a - b) <= 1e-13 * (1 + std::abs(b)));
      }
    }
}

TEST_CASE("evaluate_bound: ingredients, 1/ϱ scaling, applicability and bad input", "[bounds]") {
  const PlantParams p = test::paper_plant();
  ControllerSpec c;  // fl, poles (-3)^4
  const PlantState<double> x0(2.0, 0.5, 10.0, 1.0);
  c.rho = 20.0;
  const Theorem4Bound b = evaluate_bound(p, c, x0, 2.0);
  REQUIRE(b.status == Status::ok);
  CHECK(b.applicable);
  // (s+3)^-4: ‖H_b‖₁ = 1/81, k_g = 81: the forced term is ‖r‖∞ exactly.
  CHECK(std::abs(b.l1_Hb - 1.0 / 81.0) < 1e-12);
  CHECK(std::abs(b.forced_bound - 2.0) < 1e-10);
  // Each ‖H_i‖₁ ≥ |H_i(0)| = [k2, k3, k4, 1]/k1.
  const double dc[4] = {108.0 / 81, 54.0 / 81, 12.0 / 81, 1.0 / 81};
  for (int i = 0; i < 4; ++i) CHECK(b.l1_H[i] >= dc[i] * (1 - 1e-12));
  // The free response starts at z0_1 = θ_l(0) = 2.
  CHECK(b.free_response_sup >= 2.0);
  double dev = 0;
  for (int i = 1; i < 4; ++i) dev += b.l1_H[i] * b.sigma_sup[i];
  CHECK(std::abs(b.deviation_bound - dev) < 1e-15 * dev + 1e-300);
  CHECK(std::abs(b.output_bound - (b.forced_bound + b.free_response_sup + b.deviation_bound)) <
        1e-12);
  // O(1/ϱ): ϱ · deviation bound stays within a factor 10 over four decades.
  double lo = INFINITY, hi = 0;
  for (double rho : test::logspace(1, 1e4, 9)) {
    c.rho = rho;
    const double v = rho * evaluate_bound(p, c, x0, 2.0).deviation_bound;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  CHECK(hi / lo < 10.0);
  // Not covered by the theorem.
  ControllerSpec lim = c;
  lim.torque_limit = 5.0;
  CHECK_FALSE(evaluate_bound(p, lim, x0, 2.0).applicable);
  ControllerSpec pd = c;
  pd.type = ControllerType::pd;
  CHECK_FALSE(evaluate_bound(p, pd, x0, 2.0).applicable);
  ControllerSpec zoh = c;
  zoh.sample_time = 1e-3;
  CHECK_FALSE(evaluate_bound(p, zoh, x0, 2.0).applicable);
  // Bad input.
  ControllerSpec bad = c;
  bad.rho = 0.0;
  CHECK_THROWS_AS(evaluate_bound(p, bad, x0, 2.0), InputError);
  CHECK_THROWS_AS(evaluate_bound(p, c, x0, -1.0), InputError);
  PlantParams q = p;
  q.J_l = -1;
  CHECK_THROWS_AS(evaluate_bound(q, c, x0, 2.0), InputError);
}
