// Ipopt's exact-Hessian mode (solver.hessian = exact_fd, tune/lagrangian_hessian.hpp): the
// central difference of the exact Lagrangian gradient must agree with an independent second
// method, the central second differences of the Lagrangian VALUE (no Jet derivative used), to
// a tolerance derived from the two methods' own error estimates (Richardson: a central
// difference's error is O(h²), so |H(h) - H(2h)|/3 estimates the error of H(h)).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "model/parallel.hpp"
#include "support/tune_paper_like.hpp"
#include "tune/lagrangian_hessian.hpp"
#include "tune/smooth_nlp.hpp"

using namespace gts;
using gts::test::paper_like;

namespace {

// ∇²L by second differences of L's value with step k on every coordinate (full matrix).
std::vector<double> value_hessian(const SmoothNlp& nlp, const std::vector<double>& x, double sigma,
                                  const std::vector<double>& lambda, double k) {
  const int n = nlp.n();
  auto L = [&](int i, int si, int j, int sj) {
    std::vector<double> y = x;
    if (i >= 0) y[size_t(i)] += si * k;
    if (j >= 0) y[size_t(j)] += sj * k;
    double v = 0;
    REQUIRE(lagrangian_value(nlp, y.data(), sigma, lambda.data(), v));
    return v;
  };
  std::vector<double> H(size_t(n * n));
  const double l0 = L(-1, 0, -1, 0);
  for (int i = 0; i < n; ++i) {
    H[size_t(i * n + i)] = (L(i, 1, -1, 0) - 2 * l0 + L(i, -1, -1, 0)) / (k * k);
    for (int j = 0; j < i; ++j) {
      const double v =
          (L(i, 1, j, 1) - L(i, 1, j, -1) - L(i, -1, j, 1) + L(i, -1, j, -1)) / (4 * k * k);
      H[size_t(i * n + j)] = H[size_t(j * n + i)] = v;
    }
  }
  return H;
}

std::vector<double> fd_hessian(const SmoothNlp& nlp, const std::vector<double>& x, double sigma,
                               const std::vector<double>& lambda, double rel_step) {
  const int n = nlp.n();
  std::vector<double> packed(size_t(n * (n + 1) / 2)), H(size_t(n * n));
  REQUIRE(lagrangian_hessian_fd(nlp, x.data(), sigma, lambda.data(), packed.data(), rel_step));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j)
      H[size_t(i * n + j)] = H[size_t(j * n + i)] = packed[size_t(i * (i + 1) / 2 + j)];
  return H;
}

// The smooth program's point for one fixed design of the unit box (paper_like: n = 6).
std::vector<double> test_point(const SmoothNlp& nlp) {
  std::vector<double> x;
  REQUIRE(nlp.start_point({0.26, 0.29, 0.27, 0.28, 0.46}, x));
  return x;
}

}  // namespace

TEST_CASE("FD Hessian of the Lagrangian agrees with second differences of its value",
          "[tune][hessian]") {
  const TuneProblem p = paper_like();
  const SmoothNlp nlp(p, objective_references(p));
  const std::vector<double> x = test_point(nlp);
  const int n = nlp.n(), m = nlp.m();
  REQUIRE(n == 6);
  // Seeded multipliers in [0, 1) on every row, σ = 0.7.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<double> lambda(static_cast<size_t>(m));
  for (auto& l : lambda) l = uni(rng);
  const double sigma = 0.7;
  // x is in the unit box (design) and ~1 (epigraph): absolute steps.
  const double h = 1e-4, kv = 2e-3;
  const auto Ha = fd_hessian(nlp, x, sigma, lambda, h),
             Ha2 = fd_hessian(nlp, x, sigma, lambda, 2 * h);
  const auto Hb = value_hessian(nlp, x, sigma, lambda, kv),
             Hb2 = value_hessian(nlp, x, sigma, lambda, 2 * kv);
  double scale = 0.0;
  for (double v : Ha) scale = std::max(scale, std::abs(v));
  REQUIRE(scale > 1.0);  // a Lagrangian with real curvature
  // Rounding floor of the value method: the rows carrying the inner θ quotient (rest rows)
  // are noisy at ~1e-9 of their value ([gradient]); with δ_L = 1e-9 Σ λ_i |g_i| the second
  // difference's noise is at most 4 δ_L / k² (weights 1, 2, 1 over k² on the diagonal).
  double f0 = 0;
  std::vector<double> g0(static_cast<size_t>(m));
  REQUIRE(nlp.eval(x.data(), f0, g0.data()));
  double abs_l = sigma * std::abs(f0);
  for (int r = 0; r < m; ++r) abs_l += lambda[size_t(r)] * std::abs(g0[size_t(r)]);
  const double value_floor = 4 * 1e-9 * abs_l / (kv * kv);
  INFO("scale " << scale << ", sum |lambda g| " << abs_l << ", value floor " << value_floor);
  int compared = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) {
      const size_t ij = size_t(i * n + j);
      const double ea = std::abs(Ha[ij] - Ha2[ij]) / 3, eb = std::abs(Hb[ij] - Hb2[ij]) / 3;
      // Both error estimates (with a factor 3 of margin) plus the value method's floor ...
      const double tol = 3 * (ea + eb) + value_floor;
      INFO("H(" << i << "," << j << "): fd-of-gradient " << Ha[ij] << " (err ~" << ea
                << "), value second difference " << Hb[ij] << " (err ~" << eb << ")");
      CHECK(std::abs(Ha[ij] - Hb[ij]) <= tol);
      // ... and the test must be able to fail: each tolerance is far below the entries' scale.
      CHECK(tol <= 1e-3 * scale);
      ++compared;
    }
  CHECK(compared == n * (n + 1) / 2);
  // Symmetry is built in; the epigraph variable enters the objective and the rows linearly.
  CHECK(std::abs(Ha[size_t(n * n - 1)]) <= 1e-6 * scale);
}

TEST_CASE("FD Hessian: the 2n gradient runs on 1 and 2 threads, bit-identical",
          "[tune][hessian][parallel]") {
  const TuneProblem p = paper_like();
  const SmoothNlp nlp(p, objective_references(p));
  const std::vector<double> x = test_point(nlp);
  const std::vector<double> lambda(static_cast<size_t>(nlp.m()), 0.5);
  const int before = default_workers();
  set_default_workers(1);
  const auto serial = fd_hessian(nlp, x, 0.7, lambda, 1e-4);
  set_default_workers(2);
  const auto par = fd_hessian(nlp, x, 0.7, lambda, 1e-4);
  set_default_workers(before);
  REQUIRE(serial.size() == par.size());
  for (size_t i = 0; i < serial.size(); ++i) CHECK(serial[i] == par[i]);
  // and a failing evaluation still fails the whole Hessian: a non-evaluable x
  std::vector<double> bad = x;
  bad[0] = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> packed(size_t(nlp.n() * (nlp.n() + 1) / 2));
  CHECK_FALSE(lagrangian_hessian_fd(nlp, bad.data(), 0.7, lambda.data(), packed.data(), 1e-4));
}
