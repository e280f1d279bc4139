// L1 norms of impulse responses (analysis/l1_norm.hpp) against closed forms and an
// independent high-resolution quadrature.
#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <cmath>

#include "analysis/l1_norm.hpp"
#include "control/pole_placement.hpp"

using namespace gts;

namespace {

// Jordan chain ẋ_i = -a x_i + x_{i+1}, ẋ_n = -a x_n + u, y = x_1: H(s) = 1/(s+a)^n.
struct Chain {
  Eigen::MatrixXd A;
  Eigen::VectorXd b, c;
};
Chain jordan_chain(int n, double a) {
  Chain s;
  s.A = -a * Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i + 1 < n; ++i) s.A(i, i + 1) = 1.0;
  s.b = Eigen::VectorXd::Zero(n);
  s.b[n - 1] = 1.0;
  s.c = Eigen::VectorXd::Zero(n);
  s.c[0] = 1.0;
  return s;
}

// ω²/(s² + 2ζω s + ω²) in controllable form.
Chain second_order(double zeta, double w) {
  Chain s;
  s.A = Eigen::MatrixXd(2, 2);
  s.A << 0, 1, -w * w, -2 * zeta * w;
  s.b = Eigen::VectorXd(2);
  s.b << 0, 1;
  s.c = Eigen::VectorXd(2);
  s.c << w * w, 0;
  return s;
}

}  // namespace

TEST_CASE("L1 norm of 1/(s+a)^n is 1/a^n", "[l1]") {
  for (int n = 1; n <= 6; ++n)
    for (double a : {0.5, 3.0, 20.0}) {
      const Chain s = jordan_chain(n, a);
      const L1Result r = l1_norm_impulse(s.A, s.b, s.c);
      CAPTURE(n, a, r.value, r.tail_bound, r.horizon);
      REQUIRE(r.status == Status::ok);
      const double exact = std::pow(a, -n);
      CHECK(std::abs(r.value - exact) <= 1e-10 * exact);
      CHECK(r.upper() >= exact * (1 - 1e-13));  // the tail bound makes it an upper bound
      CHECK(r.sign_changes == 0);               // t^{n-1} e^{-at} never changes sign
    }
}

TEST_CASE("L1 norm of the paper's closed loop (-3)^4 in companion form", "[l1]") {
  const Eigen::Vector4d k = place_poles({-3.0, -3.0, -3.0, -3.0}).k;
  const Eigen::MatrixXd Ac = closed_loop_matrix(k);
  const L1Result hb = l1_norm_impulse(Ac, Eigen::VectorXd(chain_b()), Eigen::VectorXd(chain_c()));
  CHECK(std::abs(hb.value - 1.0 / 81.0) <= 1e-12);
  // s·H_b: h' of h = t³e^{-3t}/6, unimodal from 0 to 0: total variation 2·max = 2·e^{-3}/6.
  const L1Result sh =
      l1_norm_impulse(Ac, Eigen::VectorXd(chain_b()), Eigen::VectorXd(Ac.transpose() * chain_c()));
  CHECK(std::abs(sh.value - 2.0 * std::exp(-3.0) / 6.0) <= 1e-12);
  CHECK(sh.sign_changes == 1);
  // Free-response sup of h itself: max at t = 1.
  const SupResult m = sup_abs_response(Ac, Eigen::VectorXd(chain_b()), Eigen::VectorXd(chain_c()));
  CHECK(std::abs(m.value - std::exp(-3.0) / 6.0) <= 1e-14);
  CHECK(std::abs(m.t_at - 1.0) <= 1e-7);
}

TEST_CASE("L1 norm of a lightly damped 2nd-order system: closed form and quadrature", "[l1]") {
  for (double zeta : {0.3, 0.05, 0.01}) {
    const double w = 2.0;
    const Chain s = second_order(zeta, w);
    const L1Result r = l1_norm_impulse(s.A, s.b, s.c);
    REQUIRE(r.status == Status::ok);
    // h = (ω²/β) e^{-αt} sin βt, α = ζω, β = ω√(1-ζ²): each half period contributes a
    // geometric factor e^{-απ/β}, so ∫|h| = coth(απ/(2β)) (α² + β² = ω²).
    const double al = zeta * w, be = w * std::sqrt(1 - zeta * zeta);
    const double exact = 1.0 / std::tanh(al * M_PI / (2 * be));
    CAPTURE(zeta, r.value, exact, r.sign_changes, r.horizon);
    CHECK(std::abs(r.value - exact) <= 1e-9 * exact);
    // Independent: composite Simpson on the analytic |h| with 2·10⁶ points per 60/α seconds
    // (error O(h²) at the kinks), plus the analytic tail.
    const double T = 60.0 / al;
    const long n = 4'000'000;
    const double dh = T / double(n);
    double q = 0;
    for (long i = 0; i <= n; ++i) {
      const double t = i * dh;
      const double f = std::abs(w * w / be * std::exp(-al * t) * std::sin(be * t));
      q += f * (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
    }
    q *= dh / 3.0;
    CHECK(std::abs(r.value - q) <= 1e-7 * exact);
    // The number of zeros in (0, T): about T β/π.
    CHECK(std::abs(double(r.sign_changes) - r.horizon * be / M_PI) <= 1.0);
  }
}

TEST_CASE("L1 norm: two zeros inside one grid cell are both found", "[l1]") {
  // Jordan block at -1 from v = e_3: w(t) = e^{-t}[t²/2, t, 1], so with c = [2, -(t1+t2), t1 t2]
  // h(t) = e^{-t}(t - t1)(t - t2). With t2 - t1 = 0.005 < Δ = 0.02 both zeros lie in one cell;
  // the lobe between them is ≈ e^{-1} δ³/6 ≈ 8e-9, so missing it errs by ≈ 1e-8 relative.
  const double t1 = 1.0073, t2 = 1.0123;  // inside the grid cell [1.00, 1.02]
  Eigen::MatrixXd A = -Eigen::MatrixXd::Identity(3, 3);
  A(0, 1) = A(1, 2) = 1.0;
  const Eigen::VectorXd v = Eigen::VectorXd::Unit(3, 2);
  Eigen::VectorXd c(3);
  c << 2.0, -(t1 + t2), t1 * t2;
  const L1Result r = l1_norm_impulse(A, v, c);
  // ∫ e^{-t} P dt = -e^{-t}(P + P' + P''), P = (t - t1)(t - t2).
  auto G = [&](double t) {
    const double P = (t - t1) * (t - t2), dP = 2 * t - t1 - t2;
    return -std::exp(-t) * (P + dP + 2.0);
  };
  const double exact = std::abs(G(t1) - G(0)) + std::abs(G(t2) - G(t1)) + std::abs(G(t2));
  CAPTURE(r.value, exact, r.sign_changes);
  CHECK(r.sign_changes == 2);
  CHECK(std::abs(r.value - exact) <= 1e-12 * exact);
}

TEST_CASE("L1 norm: non-Hurwitz A is reported, not integrated", "[l1]") {
  Eigen::MatrixXd A(2, 2);
  A << 0.0, 1.0, -1.0, 0.0;  // undamped oscillator
  const L1Result r = l1_norm_impulse(A, Eigen::VectorXd::Unit(2, 1), Eigen::VectorXd::Unit(2, 0));
  CHECK(r.status == Status::infeasible);
  CHECK(std::isinf(r.value));
}

TEST_CASE("expm agrees with the closed form of a rotation-decay matrix", "[l1]") {
  Eigen::MatrixXd M(2, 2);
  const double a = -0.3, b = 2.0, t = 1.7;
  M << a, b, -b, a;
  const Eigen::MatrixXd E = expm(M * t);
  const double e = std::exp(a * t);
  CHECK(std::abs(E(0, 0) - e * std::cos(b * t)) < 1e-14);
  CHECK(std::abs(E(0, 1) - e * std::sin(b * t)) < 1e-14);
  CHECK(std::abs(E(1, 0) + e * std::sin(b * t)) < 1e-14);
}
