#pragma once
// L1 norms (Definition 2) and suprema of impulse responses h(t) = cᵀ e^{A t} v of stable
// LTI systems, for Theorem 4 (22): ‖cᵀ(sI - A_c)⁻¹ b‖₁ (v = b), the entries
// ‖[cᵀ(sI - A_c)⁻¹]_i‖₁ (v = e_i) and ‖s cᵀ(sI - A_c)⁻¹ b‖₁ (c → A_cᵀc, since cᵀb = 0).
//
// Method (no quadrature error): between consecutive zeros z_j < z_{j+1} of h, h has one
// sign and ∫ h dt = cᵀA⁻¹(w(z_{j+1}) - w(z_j)) exactly, w(t) = e^{At} v. So
//   ‖h‖₁ = Σ_j |cᵀA⁻¹(w(z_{j+1}) - w(z_j))| + ∫_T^∞ |h|.
// The zeros are located on a grid of step Δ = grid_fraction/ρ(A) (ρ = spectral radius;
// w advanced by Φ = e^{AΔ}), each sign change refined by safeguarded Newton on h, with
// h' = cᵀA w; an extremum of h inside a cell (sign change of h') whose value has the other
// sign reveals a pair of zeros inside the cell, which are then both located. Zero errors δ
// enter only as O(δ² |h'|) since h vanishes there.
// Tail: with P ≻ 0 solving AᵀP + PA = -I, V = wᵀPw obeys V̇ = -|w|² ≤ -V/λ_max(P), so for
// t ≥ T: |h(t)| ≤ √(cᵀP⁻¹c) √V(T) e^{-(t-T)/(2λ_max(P))} and
//   ∫_T^∞ |h| ≤ 2 λ_max(P) √(cᵀP⁻¹c) √V(T)   (tail_bound, rigorous).
// T grows until tail_bound ≤ rel_tol · (integral so far).
#include <Eigen/Core>
#include <string>

#include "model/errors.hpp"

namespace gts {

struct L1Options {
  double rel_tol = 1e-12;       // stop when the tail bound is below rel_tol·‖h‖₁     [-]
  double grid_fraction = 0.02;  // grid step Δ = grid_fraction/ρ(A)                  [-]
  long max_cells = 20'000'000;  // grid-cell budget (→ Status::not_converged)         [-]
};

struct L1Result {
  Status status = Status::ok;
  std::string message;
  double value = 0.0;       // ∫_0^T |h| (exact up to zero location and rounding)
  double tail_bound = 0.0;  // ∫_T^∞ |h| ≤ tail_bound
  double horizon = 0.0;     // T                                                  [s]
  long sign_changes = 0;    // zeros of h located in (0, T)
  double upper() const { return value + tail_bound; }  // rigorous upper bound
};

// ∫_0^∞ |cᵀ e^{At} v| dt; A must be Hurwitz (otherwise status infeasible, value inf).
L1Result l1_norm_impulse(const Eigen::MatrixXd& A, const Eigen::VectorXd& v,
                         const Eigen::VectorXd& c, const L1Options& o = {});

struct SupResult {
  Status status = Status::ok;
  std::string message;
  double value = 0.0;       // max_{0 ≤ t ≤ T} |h(t)|
  double t_at = 0.0;        // where                                               [s]
  double tail_bound = 0.0;  // sup_{t ≥ T} |h(t)| ≤ tail_bound
  double upper() const { return std::max(value, tail_bound); }
};

// sup_{t ≥ 0} |cᵀ e^{At} v| (e.g. the free response cᵀ e^{A_c t} z0 of (24)).
SupResult sup_abs_response(const Eigen::MatrixXd& A, const Eigen::VectorXd& v,
                           const Eigen::VectorXd& c, const L1Options& o = {});

// Matrix exponential e^{M} (scaling and squaring with a [13/13] Padé approximant).
Eigen::MatrixXd expm(const Eigen::MatrixXd& M);

}  // namespace gts
