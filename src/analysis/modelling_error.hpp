#pragma once
// The modelling error σ(t) of (18) and Lemma 1.
//
// On the HARD plant (D = Dead = T_s + η) under the DERIVED law (control/fl_law.hpp), the
// coordinates (15) obey ż = A z + b u + σ with σ depending on θ alone:
//   σ1 = 0,
//   σ2 = N0 η/J_l,
//   σ3 = -c_l N0 η/J_l²,
//   σ4 = (N0 η/J_l) g(ι),   g(ι) = c_l²/J_l² - ι (1/J_m + N0²/J_l).
// (ż2 = (N0 D - c_l ω_l)/J_l = z3 + N0η/J_l; ż3 = z4 - c_l N0 η/J_l²; in ż4 the law cancels
// everything but N0 ι (θ̈_hard - θ̈_smooth)/J_l - c_l σ3/J_l with θ̈_hard - θ̈_smooth =
// -η/J_m - N0²η/J_l.) The paper's σ4 reads (c_l²/J_l² - N0 ι/J_l) N0η/J_l - N0 ι η/(J_l J_m):
// N0 ι/J_l where N0² ι/J_l is right.
//
// Lemma 1 (19): the paper's σ* = (N0/J_l) √(1 + c_l²/J_l² + (k_M/J_m + N0 k_M/J_l - c_l²/J_l)²)
// · ln((1+e^{-ϱ k_m (α_l+α_r)})/2) is negative (ln of a number < 1), uses ι ≤ k_M (false,
// iota_range.hpp), N0 k_M/J_l for N0² ι/J_l, c_l²/J_l for c_l²/J_l², and the wrong sup|η|.
// Corrected: with ι ∈ [ι_inf, ι_sup] ⊂ (0, k_l+k_r) and G = max(|g(ι_inf)|, |g(ι_sup)|)
// (g is affine in ι),
//   ‖σ(t)‖ ≤ (N0 sup|η|/J_l) √(1 + c_l²/J_l² + G²),
// and the exact state-independent supremum is sup_θ ‖σ(θ)‖ (σ depends on θ only).
#include <Eigen/Core>
#include <array>

#include "analysis/iota_range.hpp"
#include "analysis/softening_error_sup.hpp"
#include "model/plant.hpp"
#include "sim/simulate.hpp"

namespace gts {

// σ(θ) of the hard plant under the derived law (toolkit) and as printed in (18).
Eigen::Vector4d sigma_derived(double theta, const PlantParams& p, double rho);
Eigen::Vector4d sigma_paper(double theta, const PlantParams& p, double rho);

// g(ι) = c_l²/J_l² - ι (1/J_m + N0²/J_l), the factor of N0η/J_l in σ4.
double sigma4_factor(double iota_value, const PlantParams& p);

// ∂z/∂x of the coordinate change (15) (det = (N0 ι/J_l)², as stated below (16)).
Eigen::Matrix4d fl_jacobian(const PlantState<double>& x, const PlantParams& p, double rho);

// ż - (A z + b u) at state x for applied torque τ and virtual input u: ż = (∂z/∂x) ẋ with ẋ
// from (14) on the plant `model` (hard or smooth): the chain rule, exact, no differencing.
Eigen::Vector4d linearisation_residual(const PlantState<double>& x, double tau, double u,
                                       const PlantParams& p, double rho, const PlantModel& model);

// sup over θ ∈ ℝ of |σ_i(θ)| (entry-wise) and of ‖σ(θ)‖ (derived σ).
struct SigmaSup {
  std::array<double, 4> entry{};     // sup|σ_i|, σ_1 = 0                  [SI of ż_i]
  std::array<double, 4> theta_at{};  // where                               [rad]
  double norm = 0.0;                 // sup_θ ‖σ(θ)‖₂
  double theta_norm = 0.0;
};
SigmaSup sigma_sup(const PlantParams& p, double rho, const SofteningErrorSup& eta,
                   const ThetaGridOptions& grid = {});

// Lemma 1 as printed and corrected.
struct Lemma1Bound {
  double sigma_star_paper = 0.0;  // σ* as printed (negative)
  double bound_paper = 0.0;       // σ*/ϱ as printed
  double g_max = 0.0;             // G = max |g(ι)| over the true ι range
  double bound_corrected = 0.0;   // (N0 sup|η|/J_l) √(1 + c_l²/J_l² + G²)
  double sup_norm_exact = 0.0;    // sup_θ ‖σ(θ)‖ (≤ bound_corrected)
};
Lemma1Bound lemma1_bound(const PlantParams& p, double rho, const SofteningErrorSup& eta,
                         const IotaRange& iota, const SigmaSup& sig);

// σ measured along a recorded trajectory of the hard plant: at each output sample,
// ż - (A z + b u) by the chain rule (u = -kᵀz + k_g r with the sample's r, τ the recorded
// applied torque), compared with the derived and the paper's σ(θ). Samples where the law
// is singular (ι ≤ iota_min·k_m, τ not the law's) are skipped.
struct SigmaAlongTrajectory {
  std::array<double, 4> sup_abs{};  // max over samples of |σ_i(t)| (measured)
  double sup_norm = 0.0;            // max over samples of ‖σ(t)‖
  double mismatch_derived = 0.0;    // max over samples of ‖σ_meas - σ_derived(θ)‖∞
  double mismatch_paper = 0.0;      // max over samples of ‖σ_meas - σ_paper(θ)‖∞
  double sigma_scale = 0.0;         // max over samples of ‖σ_derived(θ)‖∞
  double zdot_scale = 0.0;          // max over samples of ‖ż‖∞ (roundoff scale of σ_meas)
  double theta_min = 0.0, theta_max = 0.0;  // range of θ visited           [rad]
  long samples = 0;
};
SigmaAlongTrajectory sigma_along_trajectory(const SimulationProblem& pb, const Trajectory& tr);

}  // namespace gts
