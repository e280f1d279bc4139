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

void local_derivatives(const std::vector<double>& t, const std::vector<double>& y, int w,
                       std::vector<double>* dy, std::vector<double>* d2y) {
  const int n = int(t.size());
  if (dy) dy->assign(n, 0.0);
  if (d2y) d2y->assign(n, 0.0);
  for (int k = 0; k < n; ++k) {
    int a = std::max(0, k - w), b = std::min(n - 1, k + w);
    if (b - a < 2) continue;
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
