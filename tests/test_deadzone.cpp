// Deadzone models (2), (3), (9), (16) and λ: derivatives, numerical safety, Theorem 1,
// Theorem 3 and the bound on ι.
#include <ceres/jet.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "model/deadzone.hpp"
#include "support/paper_cases.hpp"

using namespace gts;
using gts::test::logspace;

namespace {

using Jet1 = ceres::Jet<double, 1>;
constexpr double kEps = 2.220446049250313e-16;

// θ values that probe T_s at soft degree ρ: the break points themselves, points at
// m kink widths s = 1/(ρ k) on either side of each break point, the centre of the gap,
// and far points up to 1e6 rad.
std::vector<double> probe_thetas(const PlantParams& p, double rho) {
  std::vector<double> th{-p.alpha_l, p.alpha_r, 0.5 * (p.alpha_r - p.alpha_l), 0.0};
  const double sr = 1.0 / (rho * p.k_r), sl = 1.0 / (rho * p.k_l);
  for (double m : {0.01, 0.3, 1.0, 2.5, 7.0, 30.0}) {
    th.push_back(p.alpha_r + m * sr);
    th.push_back(p.alpha_r - m * sr);
    th.push_back(-p.alpha_l + m * sl);
    th.push_back(-p.alpha_l - m * sl);
  }
  for (double a : {1e-3, 0.1, 1.0, 10.0, 1e3, 1e6}) {
    th.push_back(a);
    th.push_back(-a);
  }
  return th;
}

// Central-difference step for a derivative of T_s (or ι) at θ: a small fraction of the
// kink width where the curvature lives, a relative step where the function is linear
// to machine precision (> 40 kink widths from both break points).
double fd_step(double theta, const PlantParams& p, double rho) {
  const double s = 1.0 / (rho * std::max(p.k_l, p.k_r));
  const double d = std::min(std::abs(theta - p.alpha_r), std::abs(theta + p.alpha_l));
  if (d > 40.0 / (rho * std::min(p.k_l, p.k_r))) return 1e-6 * std::max(1.0, std::abs(theta));
  return 1e-4 * s;
}

// Rounding scale of T_s and T'_s at θ: both are differences of terms of size |kθ|,
// k(α_l+α_r) and up to ln2/ρ (the log-sum-exp tails divided by ρ).
double rounding_scale(double theta, double k, double gap, double rho) {
  return kEps * (std::abs(k * theta) + k * gap + std::log(2.0) / rho);
}

template <class F>
double central_difference(F&& f, double x, double h) {
  const double xp = x + h, xm = x - h;  // use the representable step
  return (f(xp) - f(xm)) / (xp - xm);
}

}  // namespace

TEST_CASE("iota and lambda equal the derivatives of T_s (finite differences)",
          "[deadzone][derivatives]") {
  for (const PlantParams& p : {test::paper_plant(), test::generic_plant()}) {
    const double kM = std::max(p.k_l, p.k_r);
    for (double rho : logspace(1e-3, 1e8, 23)) {
      for (double th : probe_thetas(p, rho)) {
        const double h = fd_step(th, p, rho);
        const double fd_iota =
            central_difference([&](double x) { return dead_smooth(x, p, rho); }, th, h);
        const double fd_lambda =
            central_difference([&](double x) { return iota(x, p, rho); }, th, h);
        INFO("rho = " << rho << ", theta = " << th << ", h = " << h);
        // ι is O(k); λ is O(ρ k²) at most (ρk²/4 at a break point).
        CHECK(std::abs(iota(th, p, rho) - fd_iota) <= 1e-6 * kM);
        CHECK(std::abs(lambda(th, p, rho) - fd_lambda) <= 1e-6 * rho * kM * kM);
      }
    }
  }
}

TEST_CASE("iota and lambda equal the Jet derivatives of T_s and iota through the same templates",
          "[deadzone][derivatives][jet]") {
  for (const PlantParams& p : {test::paper_plant(), test::generic_plant()}) {
    const double kM = std::max(p.k_l, p.k_r);
    for (double rho : logspace(1e-3, 1e8, 23)) {
      for (double th : probe_thetas(p, rho)) {
        const Jet1 x(th, 0);
        const Jet1 Ts = dead_smooth(x, p, rho);
        const Jet1 io = iota(x, p, rho);
        INFO("rho = " << rho << ", theta = " << th);
        // Same formulas: the values agree to rounding. T_s is a difference of two terms
        // of size up to ln2/ρ divided by ρ, so rounding is relative to |T_s| + ln2/ρ
        // (Jet division rounds differently from double division).
        CHECK(std::abs(Ts.a - dead_smooth(th, p, rho)) <= 8 * kEps * (std::abs(Ts.a) + 1 / rho));
        CHECK(std::abs(Ts.v[0] - iota(th, p, rho)) <= 1e-13 * kM);
        CHECK(std::abs(io.v[0] - lambda(th, p, rho)) <= 1e-13 * rho * kM * kM);
      }
    }
  }
}

TEST_CASE("smooth_deadzone (the law's shared-exponential form) equals dead_smooth, iota, lambda",
          "[deadzone][derivatives][jet]") {
  for (const PlantParams& p : {test::paper_plant(), test::generic_plant()}) {
    const double kM = std::max(p.k_l, p.k_r);
    for (double rho : logspace(1e-3, 1e8, 23)) {
      for (double th : probe_thetas(p, rho)) {
        INFO("rho = " << rho << ", theta = " << th);
        const SmoothDeadzone<double> s = smooth_deadzone(th, p, rho);
        CHECK(std::abs(s.Ts - dead_smooth(th, p, rho)) <= 8 * kEps * (std::abs(s.Ts) + 1 / rho));
        CHECK(std::abs(s.iota - iota(th, p, rho)) <= 4 * kEps * kM);
        CHECK(std::abs(s.lambda - lambda(th, p, rho)) <= 1e-14 * rho * kM * kM);
        // Jet derivatives through the combined form: dT_s/dθ = ι and dι/dθ = λ.
        const SmoothDeadzone<Jet1> j = smooth_deadzone(Jet1(th, 0), p, rho);
        CHECK(std::abs(j.Ts.v[0] - iota(th, p, rho)) <= 1e-13 * kM);
        CHECK(std::abs(j.iota.v[0] - lambda(th, p, rho)) <= 1e-13 * rho * kM * kM);
      }
    }
  }
}

TEST_CASE("T_s, iota, lambda and eta stay finite for rho up to 1e8 and |theta| up to 1e6",
          "[deadzone][numerics]") {
  const PlantParams p = test::paper_plant();
  std::vector<double> thetas{0.0, p.alpha_r, -p.alpha_l};
  for (double a : logspace(1e-9, 1e6, 46)) {
    thetas.push_back(a);
    thetas.push_back(-a);
  }
  long n = 0;
  for (double rho : logspace(1e-3, 1e8, 34)) {
    for (double th : thetas) {
      const double Ts = dead_smooth(th, p, rho), io = iota(th, p, rho), la = lambda(th, p, rho),
                   eta = softening_error(th, p, rho);
      const Jet1 J = dead_smooth(Jet1(th, 0), p, rho), I = iota(Jet1(th, 0), p, rho);
      INFO("rho = " << rho << ", theta = " << th);
      REQUIRE(std::isfinite(Ts));
      REQUIRE(std::isfinite(io));
      REQUIRE(std::isfinite(la));
      REQUIRE(std::isfinite(eta));
      REQUIRE(std::isfinite(J.v[0]));
      REQUIRE(std::isfinite(I.v[0]));
      // Invariants: T_s is increasing (0 ≤ ι), ι < k_l + k_r, |η| < ln2/ρ (next test).
      CHECK(io >= 0.0);
      CHECK(io <= p.k_l + p.k_r);
      ++n;
    }
  }
  CHECK(n == 34 * 95);
}

TEST_CASE("iota is NOT bounded below by min(k_l,k_r) inside the gap (the note under (16) is false)",
          "[deadzone][paper]") {
  // The paper states k_m ≤ ι ≤ k_M. Inside the gap, for ρ k (α_l+α_r) ≫ 1, both logistic
  // terms of (16) vanish: ι(centre) ≈ k_r e^{-ρk_r(α_l+α_r)/2} + k_l e^{-ρk_l(α_l+α_r)/2}.
  // This is why the FL law reports Status::controller_singular for large ρ.
  const PlantParams p = test::paper_plant();
  const double centre = 0.5 * (p.alpha_r - p.alpha_l), g = p.alpha_l + p.alpha_r;
  for (double rho : {1e4, 1e5, 1e6}) {
    const double expected = p.k_r / (1.0 + std::exp(rho * p.k_r * g / 2)) +
                            p.k_l / (1.0 + std::exp(rho * p.k_l * g / 2));
    const double io = iota(centre, p, rho);
    INFO("rho = " << rho << ": iota(centre) = " << io);
    CHECK(io == Approx(expected).epsilon(1e-12));
    CHECK(io < std::min(p.k_l, p.k_r));
  }
  CHECK(iota(centre, p, 1e6) < 1e-100);
}

TEST_CASE("Theorem 1: max |eta| < ln2/rho and = ln2/rho·(1 + o(1)) as rho -> inf",
          "[deadzone][theorem1]") {
  // η = Dead - T_s = (1/ρ)[log1p(e^{-|B|}) - log1p(e^{-|A|})], A = ρk_r(θ-α_r),
  // B = -ρk_l(θ+α_l): each term lies in (0, ln2], so |η| < ln2/ρ everywhere. At the break
  // points η(α_r) = (1/ρ) ln[(1+e^{-ρ k_l g})/2] and η(-α_l) = (1/ρ) ln[2/(1+e^{-ρ k_r g})],
  // g = α_l+α_r. (The paper's (7)-(8) swap k_l and k_r here and print the bounds of (8)
  // with the wrong signs: lower bound > 0 > upper bound.)
  const double ln2 = std::log(2.0);
  for (const PlantParams& p : {test::paper_plant(), test::generic_plant()}) {
    const double g = p.alpha_l + p.alpha_r;
    double prev_scaled = 0.0;
    for (double rho : logspace(1.0, 1e8, 17)) {
      // Fine grid over the gap and 40 kink widths beyond each break point, break points
      // included.
      const double sl = 1.0 / (rho * p.k_l), sr = 1.0 / (rho * p.k_r);
      const double lo = -p.alpha_l - 40 * sl, hi = p.alpha_r + 40 * sr;
      double max_eta = std::max(std::abs(softening_error(p.alpha_r, p, rho)),
                                std::abs(softening_error(-p.alpha_l, p, rho)));
      const int n = 20001;
      for (int i = 0; i < n; ++i) {
        const double th = lo + (hi - lo) * double(i) / (n - 1);
        max_eta = std::max(max_eta, std::abs(softening_error(th, p, rho)));
      }
      const double eta_r = std::log((1.0 + std::exp(-rho * p.k_l * g)) / 2.0) / rho;
      const double eta_l = std::log(2.0 / (1.0 + std::exp(-rho * p.k_r * g))) / rho;
      INFO("rho = " << rho << ": rho·max|eta| = " << rho * max_eta);
      CHECK(softening_error(p.alpha_r, p, rho) == Approx(eta_r).epsilon(1e-12));
      CHECK(softening_error(-p.alpha_l, p, rho) == Approx(eta_l).epsilon(1e-12));
      CHECK(rho * max_eta <= ln2 * (1 + 1e-12));
      CHECK(rho * max_eta >= prev_scaled * (1 - 1e-12));  // ρ·max|η| non-decreasing in ρ
      prev_scaled = rho * max_eta;
      if (rho * std::min(p.k_l, p.k_r) * g > 40) {
        // e^{-40} regime: max|η| = ln2/ρ, i.e. max|η| decreases exactly like 1/ρ.
        CHECK(rho * max_eta == Approx(ln2).epsilon(1e-12));
      }
    }
    CHECK(prev_scaled == Approx(ln2).epsilon(1e-12));
  }
  // With k_l ≠ k_r the k_l/k_r assignment at the break points is measurable:
  const PlantParams p = test::paper_plant();
  const double rho = 500, g = p.alpha_l + p.alpha_r;
  const double eta_r_swapped = std::log((1.0 + std::exp(-rho * p.k_r * g)) / 2.0) / rho;
  CHECK(std::abs(softening_error(p.alpha_r, p, rho) - eta_r_swapped) > 1e-5);
}

TEST_CASE("Hard deadzone (2): pieces and break points", "[deadzone]") {
  const PlantParams p = test::generic_plant();
  CHECK(dead_hard(p.alpha_r, p) == 0.0);
  CHECK(dead_hard(-p.alpha_l, p) == 0.0);
  CHECK(dead_hard(0.0, p) == 0.0);
  CHECK(dead_hard(0.5, p) == Approx(p.k_r * (0.5 - p.alpha_r)).epsilon(1e-15));
  CHECK(dead_hard(-0.5, p) == Approx(p.k_l * (-0.5 + p.alpha_l)).epsilon(1e-15));
  CHECK(contact_of(p.alpha_r, p.alpha_l, p.alpha_r) == Contact::right);
  CHECK(contact_of(-p.alpha_l, p.alpha_l, p.alpha_r) == Contact::left);
  CHECK(contact_of(0.0, p.alpha_l, p.alpha_r) == Contact::gap);
}

TEST_CASE("Theorem 3: (3) and (9) coincide to rounding for k = 2 and differ for k != 2",
          "[deadzone][theorem3]") {
  const double al = 0.002, ar = 0.001;
  auto make = [&](double k) {
    PlantParams p;
    p.k_l = p.k_r = k;
    p.alpha_l = al;
    p.alpha_r = ar;
    return p;
  };
  SECTION("k = 2: identical to rounding") {
    const PlantParams p = make(2.0);
    double worst = 0;
    for (double rho : logspace(1e-3, 1e8, 23))
      for (double th : probe_thetas(p, rho)) {
        const double a = dead_smooth(th, p, rho), b = dead_cosh(th, 2.0, al, ar, rho);
        worst = std::max(worst, std::abs(a - b) / rounding_scale(th, 2.0, al + ar, rho));
      }
    INFO("max |T_s - T'_s| in units of eps·(|kθ| + k(α_l+α_r) + ln2/ρ) = " << worst);
    CHECK(worst <= 16);
  }
  SECTION("k != 2: measurably different; the sign is the opposite of the paper's claim") {
    // The paper argues from (13) that D(x) = (1/ρ) ln[(1+e^{ρkx})/(1+e^{2ρx})^{k/2}] is
    // increasing for k > 2, hence T_s - T'_s = D(φ1) - D(φ2) > 0 for θ > (α_r-α_l)/2.
    // But D'(x) = k(e^{ρkx} - e^{2ρx})/(...) has the sign of (k-2)·x, not of (k-2): D
    // falls on x < 0 and rises on x > 0 (D(±∞) = 0, D(0) = (1-k/2) ln2/ρ). Numerically
    // T_s - T'_s < 0 for k > 2 and > 0 for k < 2 on θ > (α_r-α_l)/2, so (3) is the closer
    // model to (2) for k > 2 and (9) for k < 2 — the reverse of the paper's conclusion, and
    // what the reparametrisation below predicts ((3) at ϱ is (9) at ϱk/2).
    const double rho = 400;  // ρ k (α_l+α_r) = O(1): the models differ most here
    for (double k : {0.5, 1.0, 3.0, 7.0}) {
      const PlantParams p = make(k);
      double gap_max = 0;
      const double c = 0.5 * (ar - al);
      for (int i = 1; i <= 200; ++i) {
        // θ in ((α_r-α_l)/2, α_r + 5/ρ].
        const double th = c + (ar + 5.0 / rho - c) * double(i) / 200;
        const double d = dead_smooth(th, p, rho) - dead_cosh(th, k, al, ar, rho);
        gap_max = std::max(gap_max, std::abs(d));
        INFO("k = " << k << ", theta = " << th << ", T_s - T'_s = " << d);
        if (k > 2)
          CHECK(d < 0);
        else
          CHECK(d > 0);
        // Both lie on or above Dead there (equal to rounding far beyond α_r).
        const double eh = dead_hard(th, p);
        CHECK(dead_smooth(th, p, rho) >= eh);
        CHECK(dead_cosh(th, k, al, ar, rho) >= eh);
      }
      INFO("k = " << k << ": max |T_s - T'_s| = " << gap_max);
      CHECK(gap_max > 1e-2 * std::abs(k - 2) * (al + ar));
    }
  }
}

TEST_CASE("(9) with soft degree rho·k/2 equals (3) with rho, for every k", "[deadzone][theorem3]") {
  // ln cosh y = -y + ln(1+e^{2y}) - ln2 = y + ln(1+e^{-2y}) - ln2, so with ϱ' = ϱk/2,
  //   k/(2ϱ') [ln cosh(ϱ'(θ-α_r)) - ln cosh(ϱ'(θ+α_l))]
  //     = (1/ϱ)[ln(1+e^{ϱk(θ-α_r)}) - ln(1+e^{-ϱk(θ+α_l)})] - k(θ + (α_l-α_r)/2),
  // i.e. T'_s(ϱk/2) = T_s(ϱ). Theorem 3's "only for k = 2" is a statement about how the
  // soft degree is parametrised, not about the family of curves: (9) is the k_l = k_r
  // special case of (3) after the substitution ϱ → ϱk/2.
  const double al = 0.002, ar = 0.001;
  double worst = 0;
  for (double k : {0.05, 0.2, 0.5, 1.0, 2.0, 3.0, 7.0, 40.0}) {
    PlantParams p;
    p.k_l = p.k_r = k;
    p.alpha_l = al;
    p.alpha_r = ar;
    for (double rho : logspace(1e-2, 1e7, 19))
      for (double th : probe_thetas(p, rho)) {
        const double a = dead_smooth(th, p, rho), b = dead_cosh(th, k, al, ar, rho * k / 2);
        worst = std::max(worst, std::abs(a - b) / rounding_scale(th, k, al + ar, rho));
      }
  }
  INFO("max |T_s(rho) - T'_s(rho k/2)| in units of eps·(|kθ| + k(α_l+α_r) + ln2/ρ) = " << worst);
  CHECK(worst <= 16);
}

TEST_CASE("Symmetric cosh model (10) is (9) with alpha_l = alpha_r and tends to Dead (Theorem 2)",
          "[deadzone][theorem2]") {
  const double k = 0.7, a = 0.01;
  PlantParams p;
  p.k_l = p.k_r = k;
  p.alpha_l = p.alpha_r = a;
  for (double rho : {10.0, 1e3, 1e5}) {
    double worst = 0;
    for (int i = 0; i <= 4000; ++i) {
      const double th = -0.1 + 0.2 * i / 4000.0;
      CHECK(dead_cosh_symmetric(th, k, a, rho) == dead_cosh(th, k, a, a, rho));
      worst = std::max(worst, std::abs(dead_hard(th, p) - dead_cosh_symmetric(th, k, a, rho)));
    }
    INFO("rho = " << rho << ": max|Dead - T'_s| = " << worst
                  << ", k ln2/rho = " << k * std::log(2.0) / rho);
    CHECK(worst < k * std::log(2.0) / rho);
  }
}
