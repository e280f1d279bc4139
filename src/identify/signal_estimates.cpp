#include "identify/signal_estimates.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace gts {

double difference_noise_std(const std::vector<double>& y) {
  if (y.size() < 8) return 0.0;
  std::vector<double> d2;
  d2.reserve(y.size());
  for (size_t k = 1; k + 2 < y.size(); ++k) {
    const double d = y[k + 2] - 3.0 * y[k + 1] + 3.0 * y[k] - y[k - 1];
    d2.push_back(d * d);
  }
  std::sort(d2.begin(), d2.end());
  const size_t keep = std::max<size_t>(1, size_t(0.98 * double(d2.size())));
  double s = 0.0;
  for (size_t i = 0; i < keep; ++i) s += d2[i];
  // The trimmed mean of a χ²₁ variable over its lower 98 % is 0.8735 of the full mean
  // (P(χ²₃ < q)/0.98 with q the 98 % quantile of χ²₁).
  return std::sqrt(s / double(keep) / 0.8735 / 20.0);
}

TorqueNoise torque_noise_model(const std::vector<double>& tau) {
  TorqueNoise tn;
  if (tau.size() < 8) return tn;
  struct Row {
    double d2, u;
  };
  std::vector<Row> rows;
  rows.reserve(tau.size());
  for (size_t k = 1; k + 2 < tau.size(); ++k) {
    const double d = tau[k + 2] - 3.0 * tau[k + 1] + 3.0 * tau[k] - tau[k - 1];
    const double u = tau[k + 2] * tau[k + 2] + 9.0 * tau[k + 1] * tau[k + 1] +
                     9.0 * tau[k] * tau[k] + tau[k - 1] * tau[k - 1];
    rows.push_back({d * d, u});
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.d2 < b.d2; });
  rows.resize(std::max<size_t>(2, size_t(0.98 * double(rows.size()))));
  // Normal equations of d² ≈ A·20 + B·u (A = abs², B = rel²), trimmed-mean corrected.
  double s11 = 0, s12 = 0, s22 = 0, r1 = 0, r2 = 0;
  for (const Row& r : rows) {
    s11 += 400.0;
    s12 += 20.0 * r.u;
    s22 += r.u * r.u;
    r1 += 20.0 * r.d2 / 0.8735;
    r2 += r.u * r.d2 / 0.8735;
  }
  const double det = s11 * s22 - s12 * s12;
  double A = det > 0 ? (r1 * s22 - r2 * s12) / det : -1.0;
  double B = det > 0 ? (s11 * r2 - s12 * r1) / det : -1.0;
  if (A < 0 || B < 0) {  // one part only: the one that fits better
    const double A_only = std::max(0.0, r1 / s11), B_only = s22 > 0 ? std::max(0.0, r2 / s22) : 0.0;
    double e_a = 0, e_b = 0;
    for (const Row& r : rows) {
      e_a += std::pow(r.d2 / 0.8735 - 20.0 * A_only, 2);
      e_b += std::pow(r.d2 / 0.8735 - B_only * r.u, 2);
    }
    A = e_a <= e_b ? A_only : 0.0;
    B = e_a <= e_b ? 0.0 : B_only;
  }
  tn.abs = std::sqrt(A);
  tn.rel = std::sqrt(B);
  return tn;
}

namespace {

// Whether t is evenly spaced (every step within 1e-9 of the mean step): then a full window's
// least-squares quadratic has fixed (Savitzky–Golay) weights.
bool evenly_spaced(const std::vector<double>& t, double& h) {
  const size_t n = t.size();
  if (n < 3) return false;
  h = (t[n - 1] - t[0]) / double(n - 1);
  for (size_t j = 1; j < n; ++j)
    if (std::abs((t[j] - t[j - 1]) - h) > 1e-9 * h) return false;
  return h > 0;
}

}  // namespace

void local_derivatives(const std::vector<double>& t, const std::vector<double>& y, int w,
                       std::vector<double>* dy, std::vector<double>* d2y) {
  const int n = int(t.size());
  if (dy) dy->assign(n, 0.0);
  if (d2y) d2y->assign(n, 0.0);
  double h = 0.0;
  const bool even = w >= 1 && evenly_spaced(t, h);
  // The symmetric window's moments S_m = Σ_{j=-w..w} j^m (odd ones vanish): the fit
  // y ≈ c0 + c1 u + c2 u², u = j h, decouples into c1 = Σ j y / (h S2) and, from the even
  // equations [S0 S2; S2 S4] (c0, c2 h²) = (Σ y, Σ j² y), c2 = (S0 Σj²y − S2 Σy)/(h²(S0 S4 − S2²)).
  double S0 = 0, S2 = 0, S4 = 0;
  for (int j = -w; j <= w; ++j) S0 += 1, S2 += double(j) * j, S4 += double(j) * j * j * j;
  const double det = S0 * S4 - S2 * S2;
  for (int k = 0; k < n; ++k) {
    int a = std::max(0, k - w), b = std::min(n - 1, k + w);
    if (b - a < 2) continue;
    if (even && a == k - w && b == k + w) {
      double m0 = 0, m1 = 0, m2 = 0;
      for (int j = -w; j <= w; ++j) {
        const double v = y[size_t(k + j)];
        m0 += v;
        m1 += double(j) * v;
        m2 += double(j) * j * v;
      }
      if (dy) (*dy)[k] = m1 / (h * S2);
      if (d2y) (*d2y)[k] = 2.0 * (S0 * m2 - S2 * m0) / (h * h * det);
      continue;
    }
    // Fit y ≈ c0 + c1 (t − t_k) + c2 (t − t_k)² by normal equations (scaled time).
    const double sc = std::max(t[b] - t[a], 1e-300);
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    for (int j = a; j <= b; ++j) {
      const double u = (t[j] - t[k]) / sc;
      const Eigen::Vector3d phi(1.0, u, u * u);
      A += phi * phi.transpose();
      r += phi * y[j];
    }
    const Eigen::Vector3d c = A.ldlt().solve(r);
    if (dy) (*dy)[k] = c[1] / sc;
    if (d2y) (*d2y)[k] = 2.0 * c[2] / (sc * sc);
  }
}

}  // namespace gts
