#include "identify/uncertainty.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace gts {

const char* to_string(CovarianceKind k) {
  switch (k) {
    case CovarianceKind::robust:
      return "robust";
    case CovarianceKind::model:
      return "model";
    case CovarianceKind::bootstrap:
      return "bootstrap";
    case CovarianceKind::max:
      return "max";
  }
  return "?";
}

namespace {

Eigen::SparseMatrix<double> to_eigen(const ceres::CRSMatrix& J) {
  std::vector<Eigen::Triplet<double>> tr;
  tr.reserve(J.values.size());
  for (int r = 0; r < J.num_rows; ++r)
    for (int k = J.rows[r]; k < J.rows[r + 1]; ++k) tr.emplace_back(r, J.cols[k], J.values[k]);
  Eigen::SparseMatrix<double> M(J.num_rows, J.num_cols);
  M.setFromTriplets(tr.begin(), tr.end());
  return M;
}

// Inverse of S restricted to `keep`, scattered into a P × P matrix with NaN elsewhere.
Eigen::MatrixXd restricted_inverse(const Eigen::MatrixXd& S, const std::vector<int>& keep) {
  const int P = int(S.rows());
  Eigen::MatrixXd out = Eigen::MatrixXd::Constant(P, P, std::numeric_limits<double>::quiet_NaN());
  if (keep.empty()) return out;
  const int n = int(keep.size());
  Eigen::MatrixXd Sk(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) Sk(a, b) = S(keep[a], keep[b]);
  const Eigen::MatrixXd Ck = Sk.ldlt().solve(Eigen::MatrixXd::Identity(n, n));
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) out(keep[a], keep[b]) = Ck(a, b);
  return out;
}

}  // namespace

UncertaintyResult parameter_uncertainty(MultipleShooting& ms,
                                        const std::vector<std::string>& free_names,
                                        const UncertaintyOptions& o) {
  UncertaintyResult u;
  const int P = ms.num_free();
  const int nx = 4 * ms.num_segments();
  std::vector<double> res;
  ceres::CRSMatrix Jc;
  double cost = 0;
  const bool evaluated = ms.evaluate(&cost, &res, &Jc);
  u.m = long(res.size());
  u.p = long(nx + P);
  if (!evaluated || Jc.num_cols != nx + P ||
      !std::all_of(Jc.values.begin(), Jc.values.end(), [](double v) { return std::isfinite(v); })) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    u.evaluated = false;
    u.identifiable = false;
    u.note = "the residuals or their Jacobian are not finite at the estimate";
    u.information = u.covariance_model = u.covariance_robust = Eigen::MatrixXd::Constant(P, P, nan);
    u.sigma2 = nan;
    return u;
  }
  u.sigma2 = 2.0 * cost / double(std::max<long>(1, u.m - u.p));

  // Schur complement of H = JᵀJ onto the free parameters.
  const Eigen::SparseMatrix<double> J = to_eigen(Jc);
  const Eigen::SparseMatrix<double> Jx = J.leftCols(nx);
  const Eigen::MatrixXd Jt = Eigen::MatrixXd(J.rightCols(P));
  const Eigen::SparseMatrix<double> Hxx = Eigen::SparseMatrix<double>(Jx.transpose() * Jx);
  const Eigen::MatrixXd Hxt = Jx.transpose() * Jt;
  Eigen::MatrixXd S = Jt.transpose() * Jt;
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(nx, P);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(Hxx);
  if (ldlt.info() == Eigen::Success) X = ldlt.solve(Hxt);
  S -= Hxt.transpose() * X;
  S = 0.5 * (S + S.transpose());
  u.information = S;

  // Rank of the relatively scaled information.
  const std::vector<double>& th = ms.theta();
  Eigen::VectorXd d(P);
  for (int i = 0; i < P; ++i)
    d[i] =
        std::max({std::abs(th[i]), 1e-12, i < int(o.scale_floor.size()) ? o.scale_floor[i] : 0.0});
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(d.asDiagonal() * S * d.asDiagonal());
  u.relative_eigenvalues = es.eigenvalues();
  const double lmax = std::max(es.eigenvalues().maxCoeff(), 0.0);
  std::vector<bool> bad(P, false);
  std::ostringstream note;
  note.precision(3);
  for (int j = 0; j < P; ++j) {
    const double l = es.eigenvalues()[j];
    const double rel_std = l > 0 ? std::sqrt(u.sigma2 / l) : HUGE_VAL;
    if (l > o.rcond * lmax && rel_std <= o.max_relative_std) continue;
    const Eigen::VectorXd v = es.eigenvectors().col(j);
    note << "direction";
    for (int i = 0; i < P; ++i)
      if (v[i] * v[i] >= 0.1) {
        bad[i] = true;
        note << " " << (v[i] > 0 ? "+" : "-") << std::abs(v[i]) << "·" << free_names[i];
      }
    note << " (relative eigenvalue " << l / std::max(lmax, 1e-300) << ", relative std " << rel_std
         << "); ";
  }
  std::vector<int> keep;
  for (int i = 0; i < P; ++i) (bad[i] ? u.not_identifiable : keep).push_back(i);
  u.identifiable = u.not_identifiable.empty();
  u.note = note.str();

  // S⁻¹ on the identifiable parameters: own Schur complement, and ceres::Covariance.
  Eigen::MatrixXd Sinv = restricted_inverse(S, keep);
  // The bootstrap's S⁻¹: this one, whose bits do not depend on where ceres::Covariance's work
  // arrays land in memory (bit-identical bootstrap samples, bootstrap.hpp).
  u.information_inverse = Sinv;
  if (u.identifiable) {
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::SPARSE_QR;
    co.num_threads = o.threads;
    co.apply_loss_function = true;
    ceres::Covariance cov(co);
    const std::vector<std::pair<const double*, const double*>> blocks = {
        {ms.theta().data(), ms.theta().data()}};
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> C(P, P);
    if (cov.Compute(blocks, &ms.problem()) &&
        cov.GetCovarianceBlock(ms.theta().data(), ms.theta().data(), C.data())) {
      u.ceres_ok = true;
      double worst = 0;
      for (int i = 0; i < P; ++i)
        for (int j = 0; j < P; ++j)
          worst =
              std::max(worst, std::abs(C(i, j) - Sinv(i, j)) / std::sqrt(Sinv(i, i) * Sinv(j, j)));
      u.crosscheck = worst;
      Sinv = C;
    }
  }
  u.covariance_model = u.sigma2 * Sinv;
  u.keep = keep;

  // Cluster-robust sandwich.
  u.projected_jacobian = Jt - Jx * X;  // projected Jacobian J̃ (m × P)
  const Eigen::MatrixXd& Jp = u.projected_jacobian;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(P, P);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(P);
  int row = 0, in_cluster = 0, G = 0;
  const ExperimentLog* cur = nullptr;
  for (const SegmentSpec& sp : ms.segments()) {
    if (cur != sp.log || in_cluster == o.cluster_segments) {
      if (cur) M += g * g.transpose(), ++G;
      g.setZero();
      cur = sp.log;
      in_cluster = 0;
    }
    for (int i = 0; i < sp.num_residuals(); ++i, ++row) g += Jp.row(row).transpose() * res[row];
    ++in_cluster;
  }
  M += g * g.transpose(), ++G;
  u.clusters = G;
  u.robust_available = G >= 4 * P;
  u.covariance_robust = Eigen::MatrixXd::Constant(P, P, std::numeric_limits<double>::quiet_NaN());
  if (u.robust_available) {
    const double c = double(G) / double(G - 1);
    for (int a : keep)
      for (int b : keep) {
        double v = 0;
        for (int i : keep)
          for (int j : keep) v += Sinv(a, i) * M(i, j) * Sinv(j, b);
        u.covariance_robust(a, b) = c * v;
      }
  }
  return u;
}

}  // namespace gts
