#pragma once
// Parametric bootstrap of the estimates, linearised (identify.covariance: bootstrap; issue 16
// item 6). Neither σ̂²S⁻¹ nor the cluster sandwich (uncertainty.hpp) models an encoder's
// weakly dithered quantisation: its error is a deterministic function of the angle modulo the
// count q, so it repeats wherever the trajectory revisits an angle (every period of a sine),
// far beyond a cluster, and moves coherently with the grid's unknown phase. The bootstrap
// simulates it instead.
//
// Sample b (its own generator, seeded from (seed, b): bit-identical whatever the thread count):
//  * the truth of the bootstrap world is the fitted model: in each segment s, from its
//    estimated state x̂_s, the model (the fit's final one) driven by the logged torque minus a
//    fresh draw of the torque noise, u − n, n ~ N(0, abs² + rel²u²) (the fit's noise model);
//  * its data: each encoder y* = q·round((y_true + σ_d ε + φ)/q) − φ, the grid's phase
//    φ ~ U[0, q) per encoder and sample, ε ~ N(0, 1), q the count (encoder_quantum below, or
//    given), σ_d the dither: σ_d² = max(0, σ² − q²/12) from the encoder noise σ the fit used
//    (its residual RMS holds both); logged speeds get N(0, σ_ω²);
//  * the refit is one Gauss–Newton step from the estimate: with r* the residuals of the
//    bootstrap data at (x̂, θ̂) (measurements w(ŷ − y*), continuity W(x_end(u − n) − x_end(u)))
//    and J̃ the projected Jacobian of uncertainty.hpp, Δθ_b = −S⁻¹ J̃ᵀ r*, which is exact for
//    a model linear in the parameters near θ̂ (the case of the asymptotic covariances too).
// The covariance is that of the Δθ_b (the reported std; 95 % interval θ̂ ± 1.96 std), and the
// basic bootstrap interval [θ̂ − Δθ_(97.5 %), θ̂ − Δθ_(2.5 %)] is given beside it. With
// Gaussian noise (q = 0) it reproduces the asymptotic covariance S⁻¹J̃ᵀΣJ̃S⁻¹ of the true noise.
// A sample whose model turns non-finite is a failure and left out.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "identify/multiple_shooting.hpp"
#include "identify/signal_estimates.hpp"

namespace gts {

// The noise of one log as the bootstrap draws it.
struct BootstrapLogNoise {
  const ExperimentLog* log = nullptr;
  double quantum_theta_m = 0, quantum_theta_l = 0;  // count q [rad] (0: not quantised)
  double dither_theta_m = 0, dither_theta_l = 0;    // σ_d [rad]
  double noise_omega_m = 0, noise_omega_l = 0;      // [rad/s]
  TorqueNoise torque;                               // of the logged torque
};

struct BootstrapResult {
  int samples = 0;             // asked for
  int failures = 0;            // left out (non-finite model)
  Eigen::MatrixXd covariance;  // of the Δθ_b (P × P; NaN rows/cols outside `keep`)
  // Basic bootstrap 95 % interval: value + lower_offset … value + upper_offset.
  Eigen::VectorXd lower_offset, upper_offset;
};

// The count of a quantised encoder column: every difference of consecutive samples is a
// multiple of q. q₀ = the smallest non-zero |difference|; when ≥ 95 % of the non-zero
// differences are within 1 % of a multiple of q₀ (and there are ≥ 10), q = Σ|d| / Σ round(|d|/q₀)
// over those (least squares), else 0 (not quantised, or too coarse a view to tell).
double encoder_quantum(const std::vector<double>& y);

// Δθ_b for b = 0..samples−1 at the current estimate of `ms` (segment states and θ), with its
// projected Jacobian Jp (rows in ms's residual order) and Sinv = S⁻¹ (P × P, only `keep`
// used), on up to `workers` threads (parallel_for; 0 = default).
BootstrapResult linearised_bootstrap(MultipleShooting& ms, const Eigen::MatrixXd& Jp,
                                     const Eigen::MatrixXd& Sinv, const std::vector<int>& keep,
                                     const std::vector<BootstrapLogNoise>& noise, int samples,
                                     std::uint64_t seed, int workers = 0);

}  // namespace gts
