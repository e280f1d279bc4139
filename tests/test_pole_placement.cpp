// Pole placement for the chain of integrators (18),(21): poles → k, k_g.
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

#include "control/pole_placement.hpp"
#include "model/errors.hpp"

using namespace gts;
using cd = std::complex<double>;

namespace {

// Max distance between the requested poles and the eigenvalues of A - b kᵀ, matching
// each requested pole to its nearest unused eigenvalue.
double placement_error(const std::vector<cd>& want, const Eigen::Vector4d& k) {
  Eigen::Matrix4d Ac = Eigen::Matrix4d::Zero();  // built here, independently of the library
  Ac(0, 1) = Ac(1, 2) = Ac(2, 3) = 1.0;
  Ac.row(3) -= k.transpose();
  Eigen::EigenSolver<Eigen::Matrix4d> es(Ac);
  std::vector<cd> ev(4);
  for (int i = 0; i < 4; ++i) ev[i] = es.eigenvalues()[i];
  std::vector<bool> used(4, false);
  double worst = 0;
  for (const cd& w : want) {
    int best = -1;
    for (int i = 0; i < 4; ++i)
      if (!used[i] && (best < 0 || std::abs(ev[i] - w) < std::abs(ev[best] - w))) best = i;
    used[best] = true;
    worst = std::max(worst, std::abs(ev[best] - w));
  }
  return worst;
}

// DC gain from r to y of ż = A_c z + b k_g r, y = z1: -cᵀ A_c⁻¹ b k_g.
double dc_gain(const StateFeedbackGains& g) {
  const Eigen::Matrix4d Ac = closed_loop_matrix(g.k);
  return -(Ac.inverse() * chain_b())[0] * g.k_g;
}

}  // namespace

TEST_CASE("Four poles at -3 give k = [81,108,54,12] and k_g = 81", "[pole_placement]") {
  // (s+3)^4 = s^4 + 12 s^3 + 54 s^2 + 108 s + 81 (binomial coefficients · 3^j).
  const StateFeedbackGains g = place_poles({-3.0, -3.0, -3.0, -3.0});
  CHECK(g.k[0] == 81.0);
  CHECK(g.k[1] == 108.0);
  CHECK(g.k[2] == 54.0);
  CHECK(g.k[3] == 12.0);
  CHECK(g.k_g == Approx(81.0).epsilon(1e-14));
  CHECK(dc_gain(g) == Approx(1.0).epsilon(1e-14));
  // A 4-fold eigenvalue is ill-conditioned (perturbations of ε move it by ~ε^{1/4}), so the
  // check on A_c is through its characteristic polynomial instead: A_c + 3I is nilpotent.
  const Eigen::Matrix4d N = closed_loop_matrix(g.k) + 3.0 * Eigen::Matrix4d::Identity();
  CHECK((N * N * N * N).cwiseAbs().maxCoeff() <= 1e-12);
  CHECK((N * N * N).cwiseAbs().maxCoeff() > 1.0);  // a single Jordan block of size 4
}

TEST_CASE("Complex pairs and distinct real poles are placed exactly", "[pole_placement]") {
  const std::vector<std::vector<cd>> cases = {
      {cd(-1, 2), cd(-1, -2), cd(-3, 0.5), cd(-3, -0.5)},
      {cd(-3, -0.5), cd(-1, 2), cd(-3, 0.5), cd(-1, -2)},  // any order
      {cd(-0.7, 5), cd(-2), cd(-0.7, -5), cd(-9)},         // one pair and two reals
      {cd(-1), cd(-2), cd(-3), cd(-4)},
      {cd(-0.5), cd(-2), cd(-10), cd(-40)},
  };
  for (const auto& poles : cases) {
    const StateFeedbackGains g = place_poles(poles);
    // k1 = Π(-p_i) (constant coefficient), k4 = -Σ p_i (trace of A_c is -k4).
    cd prod = 1.0, sum = 0.0;
    for (const cd& p : poles) {
      prod *= -p;
      sum += p;
    }
    INFO("poles " << poles[0] << " " << poles[1] << " " << poles[2] << " " << poles[3]
                  << " → k = " << g.k.transpose() << ", k_g = " << g.k_g);
    CHECK(placement_error(poles, g.k) <= 1e-9);
    CHECK(g.k[0] == Approx(prod.real()).epsilon(1e-13));
    CHECK(g.k[3] == Approx(-sum.real()).epsilon(1e-13));
    CHECK(g.k_g == Approx(g.k[0]).epsilon(1e-13));
    CHECK(dc_gain(g) == Approx(1.0).epsilon(1e-12));
    // closed_loop_poles reports the same spectrum.
    const auto reported = closed_loop_poles(g.k);
    double worst = 0;
    for (const cd& w : poles) {
      double best = INFINITY;
      for (const cd& e : reported) best = std::min(best, std::abs(e - w));
      worst = std::max(worst, best);
    }
    CHECK(worst <= 1e-9);
  }
  // Worked example: (s²+2s+5)(s²+6s+9.25) = s⁴ + 8s³ + 26.25s² + 48.5s + 46.25.
  const StateFeedbackGains g = place_poles({cd(-1, 2), cd(-1, -2), cd(-3, 0.5), cd(-3, -0.5)});
  CHECK(g.k[0] == Approx(46.25).epsilon(1e-14));
  CHECK(g.k[1] == Approx(48.5).epsilon(1e-14));
  CHECK(g.k[2] == Approx(26.25).epsilon(1e-14));
  CHECK(g.k[3] == Approx(8.0).epsilon(1e-14));
}

TEST_CASE("Invalid pole lists throw InputError naming the key", "[pole_placement][errors]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::vector<cd>> bad = {
      {},                                         // empty
      {cd(-3), cd(-3), cd(-3)},                   // too few
      {cd(-3), cd(-3), cd(-3), cd(-3), cd(-3)},   // too many
      {cd(-3), cd(-3), cd(-3), cd(0)},            // on the imaginary axis
      {cd(-3), cd(-3), cd(-3), cd(1)},            // unstable
      {cd(1, 2), cd(1, -2), cd(-3), cd(-3)},      // unstable pair
      {cd(-1, 2), cd(-1, 2), cd(-3), cd(-3)},     // complex without its conjugate
      {cd(-1, 2), cd(-1, -2.5), cd(-3), cd(-3)},  // near-miss conjugate
      {cd(-3), cd(-3), cd(-3), cd(nan)},          // not finite
      {cd(-3), cd(-3), cd(-3), cd(-INFINITY)},
  };
  for (const auto& poles : bad) {
    INFO("case with " << poles.size() << " poles");
    CHECK_THROWS_AS(place_poles(poles, "problem.yaml: controller.poles"), InputError);
    try {
      place_poles(poles, "problem.yaml: controller.poles");
    } catch (const InputError& e) {
      CHECK(std::string(e.what()).find("controller.poles") != std::string::npos);
    }
  }
  CHECK_THROWS_AS(feedforward_gain(Eigen::Vector4d(0, 1, 1, 1)), InputError);
}
