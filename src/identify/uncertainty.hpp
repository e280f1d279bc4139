#pragma once
// Uncertainty of the free parameters at the optimum of a multiple-shooting fit.
//
// Weighted residuals r (each divided by its noise std), Jacobian J = [J_x J_θ] (segment
// states x, free parameters θ). With the states eliminated (profiled out), the information
// on θ is the Schur complement S = H_θθ − H_θx H_xx⁻¹ H_xθ of H = JᵀJ, which equals
// ((JᵀJ)⁻¹_θθ)⁻¹, the block that ceres::Covariance returns.
//
//  * model covariance  C_model = σ̂² S⁻¹,  σ̂² = SSR/(m − p)  (m residuals, p = 4·segments +
//    free parameters): right when the noise model behind the weights is right;
//  * robust covariance C_robust = S⁻¹ (Σ_c g_c g_cᵀ) S⁻¹ · G/(G−1), the cluster-robust
//    sandwich, g_c = J̃_cᵀ r_c the score of cluster c (consecutive segments), J̃ = J_θ −
//    J_x H_xx⁻¹ H_xθ: right whatever the residuals' variances and correlations within a
//    cluster are. The multiple-shooting model is not exact when the logged torque is noisy
//    (within a segment its noise is not modelled; across segments it is, as process noise),
//    and the Monte Carlo study in results/identification/ shows C_model off by a factor up
//    to 3 in either direction depending on the segment length while C_robust stays within
//    ±20 %. C_robust is the default (IdentifyOptions::covariance).
//
// S⁻¹ is computed by ceres::Covariance (SPARSE_QR) and, independently, by the Schur
// complement with a sparse Cholesky of H_xx; the two are compared (crosscheck). The
// eigen-decomposition of the relatively scaled S_rel = diag d S diag d, d_i = max(|θ_i|,
// scale_floor_i), reveals the rank:
// a direction with eigenvalue below rcond·max, or with relative standard error σ̂/√λ above
// max_relative_std, is not identifiable, and the parameters with weight ≥ 0.1 in it are
// named. The covariance of the others is then given conditional on the named ones (held at
// their estimates).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "identify/multiple_shooting.hpp"
#include "identify/uncertainty_kind.hpp"

namespace gts {

struct UncertaintyOptions {
  double rcond = 1e-10;
  double max_relative_std = 0.5;
  int cluster_segments = 4;  // consecutive segments per cluster of the sandwich
  int threads = 1;
  // Per free parameter (empty: none): the least |θ_i| of the relative scaling, for signed
  // parameters whose value may be 0 (delta, tau_bias), where "relative to |θ|" means nothing.
  std::vector<double> scale_floor;
};

struct UncertaintyResult {
  // False when the residuals or their Jacobian could not be evaluated (non-finite) at the
  // estimate: nothing else is then computed (covariances NaN).
  bool evaluated = true;
  bool identifiable = true;
  std::vector<int> not_identifiable;  // positions in the free vector
  std::string note;                   // the null directions, as text
  Eigen::MatrixXd information;        // S (free × free), unscaled
  Eigen::MatrixXd covariance_model;   // σ̂² S⁻¹ (NaN rows/cols for unidentifiable ones)
  Eigen::MatrixXd covariance_robust;  // sandwich (NaN likewise; NaN when too few clusters)
  double sigma2 = 0;                  // SSR/(m − p)
  long m = 0, p = 0;
  int clusters = 0;
  bool robust_available = false;  // at least 4·(free parameters) clusters
  double crosscheck = -1;  // max |S⁻¹_ceres − S⁻¹_schur| / sqrt(diag·diag); −1: n/a
  bool ceres_ok = false;   // ceres::Covariance succeeded
  Eigen::VectorXd relative_eigenvalues;  // of S_rel (ascending)
  // For the bootstrap (bootstrap.hpp): the projected Jacobian J̃ (m × P, rows in the order of
  // the residuals), S⁻¹ by the own Schur complement (NaN outside `keep`) and the identifiable
  // positions `keep`.
  Eigen::MatrixXd projected_jacobian, information_inverse;
  std::vector<int> keep;
};

UncertaintyResult parameter_uncertainty(MultipleShooting& ms,
                                        const std::vector<std::string>& free_names,
                                        const UncertaintyOptions& options);

}  // namespace gts
