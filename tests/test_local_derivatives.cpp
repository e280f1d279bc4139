// local_derivatives (identify/signal_estimates.hpp): the least-squares quadratic over each
// window — on an evenly spaced log by fixed Savitzky–Golay weights (the fast path), elsewhere
// by its normal equations. Checked against a quadratic's exact derivatives and against an
// independent QR least-squares fit of every window, on an even and on a jittered time grid.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "identify/signal_estimates.hpp"

using namespace gts;

namespace {

// The test's own fit: QR least squares of y on (1, t − t_k, (t − t_k)²) over the window.
void qr_derivatives(const std::vector<double>& t, const std::vector<double>& y, int w,
                    std::vector<double>& dy, std::vector<double>& d2y) {
  const int n = int(t.size());
  dy.assign(size_t(n), 0.0);
  d2y.assign(size_t(n), 0.0);
  for (int k = 0; k < n; ++k) {
    const int a = std::max(0, k - w), b = std::min(n - 1, k + w);
    if (b - a < 2) continue;
    Eigen::MatrixXd A(b - a + 1, 3);
    Eigen::VectorXd r(b - a + 1);
    for (int j = a; j <= b; ++j) {
      const double u = t[size_t(j)] - t[size_t(k)];
      A.row(j - a) << 1.0, u, u * u;
      r[j - a] = y[size_t(j)];
    }
    const Eigen::Vector3d c = A.colPivHouseholderQr().solve(r);
    dy[size_t(k)] = c[1];
    d2y[size_t(k)] = 2.0 * c[2];
  }
}

}  // namespace

TEST_CASE("local_derivatives: exact on a quadratic, even and jittered grids", "[identify]") {
  for (double jitter : {0.0, 0.2}) {
    INFO("jitter " << jitter);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    std::vector<double> t, y;
    for (int k = 0; k < 400; ++k) {
      t.push_back(2.0 + 1e-3 * (k + u(rng)));
      y.push_back(0.3 - 1.7 * t.back() + 4.5 * t.back() * t.back());
    }
    std::vector<double> dy, d2y;
    local_derivatives(t, y, 6, &dy, &d2y);
    for (size_t k = 0; k < t.size(); ++k) {
      CHECK(dy[k] == Approx(-1.7 + 9.0 * t[k]).epsilon(1e-7));
      CHECK(d2y[k] == Approx(9.0).epsilon(1e-5));
    }
  }
}

TEST_CASE("local_derivatives: every window's least squares, as QR solves it", "[identify]") {
  for (double jitter : {0.0, 0.2}) {
    INFO("jitter " << jitter);
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 1e-5);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    std::vector<double> t, y;
    for (int k = 0; k < 2000; ++k) {
      t.push_back(1e-3 * (k + u(rng)));
      y.push_back(std::sin(3.0 * t.back()) + noise(rng));
    }
    for (int w : {3, 10, 40}) {
      INFO("w " << w);
      std::vector<double> dy, d2y, dq, d2q;
      local_derivatives(t, y, w, &dy, &d2y);
      qr_derivatives(t, y, w, dq, d2q);
      double e1 = 0, e2 = 0, s1 = 0, s2 = 0;
      for (size_t k = 0; k < t.size(); ++k) {
        e1 = std::max(e1, std::abs(dy[k] - dq[k]));
        e2 = std::max(e2, std::abs(d2y[k] - d2q[k]));
        s1 = std::max(s1, std::abs(dq[k]));
        s2 = std::max(s2, std::abs(d2q[k]));
      }
      CHECK(e1 <= 1e-9 * s1);
      CHECK(e2 <= 1e-8 * s2);
    }
  }
}
