#pragma once
// Hunting, in closed form: is the loop at rest stable against a contact of any stiffness?
//
// Why. At rest in the gap the load is decoupled and every rest point attracts the motor when
// σ = rest_decay_rate > 0 (analysis/rest_analysis.hpp). But a small motion about a rest point
// touches a flank now and then: over one oscillation the deadzone acts like a spring whose
// effective stiffness N (its describing function) runs from 0 (amplitude inside the gap) to
// k (amplitude ≫ gap). If the loop is unstable for some N in between, a small motion grows
// until its amplitude gives that N: a limit cycle through the flanks, the loop *hunts*,
// however long it was at rest. Measured: the tuned designs that hunt in long runs or from
// another initial state are exactly those unstable for N ≈ 0.003 … 0.05 N·m/rad
// (results/tuning/README.md, "Hunting").
//
// The loop linearised at a rest point θ0 with D = N (θ - θ0) in place of the deadzone
// (states θ_l, ω_l, θ_m, ω_m; plant (14); the law's torque linearised as
// δτ = τ_l δθ_l + τ_wl δω_l + τ_m δθ_m + τ_wm δω_m, rest_point's derivatives):
//   (J_l s² + c_l s + N0² N) Θ_l - N0 N Θ_m = 0
//   -(τ_l + τ_wl s + N0 N) Θ_l + (J_m (s² + d s + q) + N) Θ_m = 0,   d, q of rest_point.
// Its determinant divided by J_l J_m is a monic quartic AFFINE in N (the N² terms cancel):
//   p_N(s) = s (s + c_l/J_l)(s² + d s + q)
//          + N [(J_l + N0² J_m) s² + (c_l + N0² J_m d - N0 τ_wl) s + N0² J_m q - N0 τ_l]/(J_l J_m).
// contact_decay_rate ≥ σ_c  ⇔  every root of p_N has Re ≤ -σ_c for every N in [N_lo, N_hi]
// ⇔ p_N(s - σ_c) is Hurwitz on [N_lo, N_hi]. With A_j(N) its coefficients (A_4 = 1), by
// Liénard–Chipart: A_0, A_1, A_2, A_3 > 0 and Δ3 = A_3 A_2 A_1 - A_1² - A_3² A_0 > 0. The A_j
// are affine in N (A_3 constant), so they are checked at both ends; Δ3 is quadratic in N,
// so its minimum over the interval is exact (ends and vertex) — no grid in N, and the rows
// are continuous in the design. They are badly scaled for a solver, though: σ_c is set by a
// slow root (~1e-3 1/s) among roots of ~10 1/s, so Δ3 at the limit is a cancellation of terms
// ~1e4 × larger than its change with σ. The solvers therefore get the rate itself
// (contact_decay_rate_t): its value by bisection on these exact conditions, its derivative
// by the implicit function theorem at the critical root (envelope theorem in N).
// (N_lo > 0: at N = 0 one root is 0, the load's position along the equilibrium set; it
// leaves 0 with slope ∝ N, so a positive σ_c can only hold from some N_lo on.)
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <type_traits>

#include "analysis/rest_analysis.hpp"
#include "model/plant.hpp"
#include "model/scalar.hpp"

namespace gts {

// p_N(s) = s⁴ + Σ_j (u_j + N v_j) s^j, j = 0..3.
template <class T>
struct ContactPolynomial {
  std::array<T, 4> u, v;
};

template <class T>
ContactPolynomial<T> contact_polynomial(const RestPoint<T>& rp, const PlantParams& plant) {
  const double a = plant.c_l / plant.J_l, N0 = plant.N0, JJ = plant.J_l * plant.J_m;
  ContactPolynomial<T> P;
  // s (s + a)(s² + d s + q) = s⁴ + (a + d) s³ + (q + a d) s² + a q s
  P.u = {T(0.0), a * rp.q, rp.q + a * rp.d, a + rp.d};
  P.v = {(N0 * N0 * plant.J_m * rp.q - N0 * rp.tau_l) / JJ,
         (plant.c_l + N0 * N0 * plant.J_m * rp.d - N0 * rp.tau_wl) / JJ,
         T((plant.J_l + N0 * N0 * plant.J_m) / JJ), T(0.0)};
  return P;
}

// Coefficients of c(s - σ) for the monic quartic c (c_4 = 1): [s^j] = Σ_{k≥j} C(k,j) c_k
// (-σ)^(k-j).
template <class T>
std::array<T, 4> shifted(const std::array<T, 4>& c, double sigma, bool monic) {
  static const double C[5][5] = {
      {1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0}, {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};
  const double m[5] = {1.0, -sigma, sigma * sigma, -sigma * sigma * sigma,
                       sigma * sigma * sigma * sigma};
  std::array<T, 4> out;
  for (int j = 0; j < 4; ++j) {
    T sum = monic ? T(C[4][j] * m[4 - j]) : T(0.0);
    for (int k = j; k < 4; ++k) sum += (C[k][j] * m[k - j]) * c[size_t(k)];
    out[size_t(j)] = sum;
  }
  return out;
}

// The Liénard–Chipart conditions of p_N(s - σ) on N ∈ [N_lo, N_hi], each ≥ 0 when met,
// made dimensionless by the root scale S = √(1 + A_3²) (A_j has degree 4 - j, Δ3 degree 6):
//   [0] A_3   [1] A_2(N_lo) [2] A_2(N_hi) [3] A_1(N_lo) [4] A_1(N_hi) [5] A_0(N_lo) [6] A_0(N_hi)
//   [7] min Δ3 over [N_lo, N_hi].
constexpr int kContactRows = 8;
template <class T>
std::array<T, kContactRows> contact_rows(const ContactPolynomial<T>& P, double sigma, double N_lo,
                                         double N_hi) {
  using std::sqrt;
  const std::array<T, 4> u = shifted(P.u, sigma, true), v = shifted(P.v, sigma, false);
  const T A3 = u[3];  // v[3] = 0: the N-part has degree 2
  const T S = sqrt(T(1.0) + A3 * A3);
  const T S2 = S * S, S3 = S2 * S, S4 = S2 * S2, S6 = S3 * S3;
  auto A = [&](int j, double N) { return u[size_t(j)] + N * v[size_t(j)]; };
  // Δ3(N) = c0 + c1 N + c2 N²
  const T c0 = A3 * u[2] * u[1] - u[1] * u[1] - A3 * A3 * u[0];
  const T c1 = A3 * (u[2] * v[1] + v[2] * u[1]) - 2.0 * u[1] * v[1] - A3 * A3 * v[0];
  const T c2 = A3 * v[2] * v[1] - v[1] * v[1];
  auto D3 = [&](const T& N) { return c0 + c1 * N + c2 * N * N; };
  T dmin = D3(T(N_lo));
  const T dhi = D3(T(N_hi));
  if (value_of(dhi) < value_of(dmin)) dmin = dhi;
  if (value_of(c2) > 0.0) {
    const T Nv = -c1 / (2.0 * c2);
    if (value_of(Nv) > N_lo && value_of(Nv) < N_hi) {
      const T dv = c0 - c1 * c1 / (4.0 * c2);
      if (value_of(dv) < value_of(dmin)) dmin = dv;
    }
  }
  return {A3 / S,          A(2, N_lo) / S2, A(2, N_hi) / S2, A(1, N_lo) / S3,
          A(1, N_hi) / S3, A(0, N_lo) / S4, A(0, N_hi) / S4, dmin / S6};
}

// Slowest decay rate min Re(-λ) of the roots of p_N (companion matrix; for the reports).
inline double contact_decay_rate_at(const ContactPolynomial<double>& P, double N) {
  Eigen::Matrix4d C = Eigen::Matrix4d::Zero();
  for (int i = 1; i < 4; ++i) C(i, i - 1) = 1.0;
  for (int j = 0; j < 4; ++j) C(j, 3) = -(P.u[size_t(j)] + N * P.v[size_t(j)]);
  const Eigen::Vector4cd ev = Eigen::EigenSolver<Eigen::Matrix4d>(C, false).eigenvalues();
  double rate = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) rate = std::min(rate, -ev[i].real());
  return rate;
}

// min over N ∈ [N_lo, N_hi] of the slowest decay rate: the largest σ for which p_N(s - σ) is
// Hurwitz on the whole interval, by bisection on the exact conditions of contact_rows (the
// condition is monotone in σ), so the reported value and the solvers' rows agree.
inline double contact_decay_rate(const ContactPolynomial<double>& P, double N_lo, double N_hi) {
  auto ok = [&](double s) {
    const auto r = contact_rows(P, s, N_lo, N_hi);
    return std::all_of(r.begin(), r.end(), [](double x) { return x > 0.0; });
  };
  // Cauchy bound on |λ| over the interval (coefficients affine in N: largest at an end).
  double bound = 0.0;
  for (int j = 0; j < 4; ++j)
    bound = std::max({bound, std::abs(P.u[size_t(j)] + N_lo * P.v[size_t(j)]),
                      std::abs(P.u[size_t(j)] + N_hi * P.v[size_t(j)])});
  double lo = -(1.0 + bound), hi = 1.0 + bound;  // ok(lo) holds, ok(hi) fails
  if (!std::isfinite(bound) || !ok(lo)) return -std::numeric_limits<double>::infinity();
  for (int it = 0; it < 200 && hi - lo > 4e-16 * (1.0 + std::abs(lo)); ++it) {
    const double mid = 0.5 * (lo + hi);
    (ok(mid) ? lo : hi) = mid;
  }
  return lo;
}

// Scale of the constraint rows (σ_c - rate)/scale of contact_decay_rate ≥ σ_c [1/s].
inline double contact_rate_scale(double limit) { return std::max(limit, 1e-3); }

// The contact decay rate with first derivatives for T = ceres::Jet: the value is the exact
// contact_decay_rate of the value parts; the derivative is that of -Re λ* at the critical
// contact stiffness N* (the minimum over N, found on a grid and refined by golden section,
// where ∂/∂N vanishes or N* is an end) and root λ* (the slowest): for a simple root
//   δλ = -Σ_j δc_j(N*) λ*^j / p'(λ*).
template <class T>
T contact_decay_rate_t(const ContactPolynomial<T>& P, double N_lo, double N_hi) {
  ContactPolynomial<double> Pd;
  for (int j = 0; j < 4; ++j) {
    Pd.u[size_t(j)] = value_of(P.u[size_t(j)]);
    Pd.v[size_t(j)] = value_of(P.v[size_t(j)]);
  }
  const double rate = contact_decay_rate(Pd, N_lo, N_hi);
  if constexpr (std::is_same_v<T, double>) {
    return rate;
  } else {
    if (!std::isfinite(rate)) return T(rate);
    // N*: an end of the interval when its rate is the minimum (the usual case: the root
    // leaving 0 at N = 0 is slowest at N_lo); else a geometric grid, then golden section on
    // the bracket of the grid's minimum.
    auto N_at = [&](double t) { return N_lo * std::pow(N_hi / N_lo, t); };
    const double tol = 1e-10 * (1.0 + std::abs(rate));
    double Ns = 0.0;
    if (std::abs(contact_decay_rate_at(Pd, N_lo) - rate) <= tol) {
      Ns = N_lo;
    } else if (std::abs(contact_decay_rate_at(Pd, N_hi) - rate) <= tol) {
      Ns = N_hi;
    } else {
      const int n = 48;
      int ib = 0;
      double best = std::numeric_limits<double>::infinity();
      for (int i = 0; i < n; ++i) {
        const double r = contact_decay_rate_at(Pd, N_at(double(i) / (n - 1)));
        if (r < best) best = r, ib = i;
      }
      double a = double(std::max(ib - 1, 0)) / (n - 1),
             b = double(std::min(ib + 1, n - 1)) / (n - 1);
      const double g = 0.5 * (std::sqrt(5.0) - 1.0);
      for (int it = 0; it < 60 && b - a > 1e-12; ++it) {
        const double t1 = b - g * (b - a), t2 = a + g * (b - a);
        if (contact_decay_rate_at(Pd, N_at(t1)) < contact_decay_rate_at(Pd, N_at(t2)))
          b = t2;
        else
          a = t1;
      }
      Ns = N_at(0.5 * (a + b));
    }
    // λ*: the root of p_{N*} with the largest real part.
    Eigen::Matrix4d C = Eigen::Matrix4d::Zero();
    for (int i = 1; i < 4; ++i) C(i, i - 1) = 1.0;
    for (int j = 0; j < 4; ++j) C(j, 3) = -(Pd.u[size_t(j)] + Ns * Pd.v[size_t(j)]);
    const Eigen::Vector4cd ev = Eigen::EigenSolver<Eigen::Matrix4d>(C, false).eigenvalues();
    std::complex<double> lam = ev[0];
    for (int i = 1; i < 4; ++i)
      if (ev[i].real() > lam.real()) lam = ev[i];
    std::complex<double> dp = 4.0 * lam * lam * lam;  // p'(λ*)
    for (int j = 1; j < 4; ++j)
      dp += double(j) * (Pd.u[size_t(j)] + Ns * Pd.v[size_t(j)]) * std::pow(lam, j - 1);
    if (!(std::abs(dp) > 0.0)) return T(rate);
    // Σ_j δc_j λ^j with δc_j the infinitesimal parts of the coefficients at N*.
    T re(0.0), im(0.0);
    for (int j = 0; j < 4; ++j) {
      const T c = P.u[size_t(j)] + Ns * P.v[size_t(j)];
      const T dc = c - T(value_of(c));
      const std::complex<double> lj = std::pow(lam, j);
      re += dc * lj.real();
      im += dc * lj.imag();
    }
    // Re δλ = -Re[(re + i im)/p'] = -(re·Re p' + im·Im p')/|p'|²
    const double d2 = std::norm(dp);
    const T dlam_re = -(re * dp.real() + im * dp.imag()) / d2;
    return T(rate) - dlam_re;
  }
}

}  // namespace gts
