#pragma once
// What to identify and how: the free parameters with initial guesses and bounds, and the
// options of the multiple-shooting output-error fit (documented defaults).
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "identify/open_loop.hpp"
#include "identify/uncertainty_kind.hpp"
#include "model/plant_params.hpp"

namespace gts {

// One free plant parameter (the others keep their value in IdentifyOptions::plant).
struct FreeParameter {
  int index = -1;  // in plant_param_names()
  // Initial guess. nullopt: the equation-error fit (equation_error.hpp) when it yields a
  // value for this parameter, else the value in IdentifyOptions::plant.
  std::optional<double> initial;
  // Bounds. NaN → defaults: lower = 0 for c_m, c_l, alpha_l, alpha_r, T_cm, T_cl, 1e-6·initial
  // for J_m, J_l, N0, k_l, k_r, K_t (> 0), none for delta, tau_bias (any sign); upper: see
  // Fit::start_values. coulomb_speed cannot be free (a modelling choice, model/plant.hpp).
  double lower = std::numeric_limits<double>::quiet_NaN();
  double upper = std::numeric_limits<double>::quiet_NaN();
};

enum class LossType { none, huber, cauchy };
const char* to_string(LossType t);

// Model of the final solve. smooth: the continuation in ϱ ends on the smooth model T_s (3)
// once it matches the hard one (mismatch_tol) and the hard model (2) is only checked.
// hard_events: the continuation stops as soon as the mismatch is below events_switch, and
// the final solve fits the hard model (2) itself, integrated by the event-located,
// mode-locked RK4 of sim/rk4_events.hpp (differentiable at transversal contact switches).
enum class IdentifyModel { smooth, hard_events };
const char* to_string(IdentifyModel m);

struct IdentifyOptions {
  PlantParams plant;                // fixed parameters' values (and fallback guesses)
  std::vector<FreeParameter> free;  // at least one

  // --- model of the experiment ---
  // Torque between samples (open_loop.hpp): linear for a log of a continuous torque signal
  // (e.g. `gts simulate --log` of a continuous controller), zoh for a drive that holds its
  // command τ_k on [t_k, t_{k+1}).
  InputHold hold = InputHold::linear;
  // input_hold: auto (the default): choose zoh or linear from the data (hold_choice.hpp: a
  // steps test on the torque, else both fits compared by their likelihood, the zoh fit started
  // from the linear one's estimates); `hold` is then ignored. false: `hold` as given.
  bool hold_auto = true;
  // Sub-steps of RK4 per log interval; 0 → rk4_substeps() at the largest stiffness the
  // fit may reach (2 × the larger of the initial k_l, k_r) and the initial inertias.
  int substeps = 0;
  // Multiple shooting: segment length [s]; 0 → auto: the θ_m error that the logged
  // torque's noise accumulates over a segment, σ_τ √h L^{3/2} / (J_m √3), equals the motor
  // encoder noise (the best trade-off in the Monte Carlo study of
  // results/identification/), and a segment spans at most one period of the fastest mode
  // at twice the initial stiffness; 4..400 samples.
  double segment_time = 0.0;

  // Also fit the model without Coulomb friction (T_cm = T_cl = 0 fixed, dropped from `free`)
  // and keep the one with the smaller BIC (model_choice.hpp; twice the time). Needs T_cm or
  // T_cl free. identify.compare_coulomb (problem files) is auto: on when they are free.
  bool compare_coulomb = false;

  // --- noise model (all standard deviations; ≤ 0 or NaN → estimated from the data) ---
  double noise_theta_m = 0.0;  // motor encoder [rad]
  double noise_theta_l = 0.0;  // load encoder [rad]
  double noise_omega_m = 0.0;  // [rad/s], used when the log has omega_m
  double noise_omega_l = 0.0;  // [rad/s], used when the log has omega_l
  // Noise of the logged torque, std sqrt(torque_noise² + torque_noise_relative²·τ²). It
  // drives the model, so it acts as process noise and weights the continuity residuals.
  // Either < 0 → both estimated from the log (signal_estimates.hpp: torque_noise_model);
  // both 0 → the logged torque is exact.
  double torque_noise = -1.0;           // additive part [N·m]
  double torque_noise_relative = -1.0;  // multiplicative part [-]
  bool reweight = true;                 // re-estimate the encoder noise from the fit's residuals

  // --- robust loss on the measurement residuals (in units of their noise std) ---
  LossType loss = LossType::none;
  double loss_scale = 3.0;  // Huber / Cauchy scale [noise std]

  // --- continuation in the soft degree ϱ of T_s (3) ---
  // ϱ_0 = rho_initial, or (0) 1/(max(k_l,k_r)·(α_l+α_r)) at the initial guesses: the
  // smooth corner is as wide as the gap. Each stage multiplies ϱ by rho_factor until the
  // smooth-vs-hard mismatch ‖r_smooth − r_hard‖/σ̂ (residual vectors at the stage's
  // optimum) is below mismatch_tol: the smooth model can then move no estimate by more
  // than mismatch_tol of its standard error.
  double rho_initial = 0.0;  // [1/(N·m)]
  double rho_factor = 10.0;  // [-]
  int max_rho_stages = 8;
  double mismatch_tol = 0.1;  // [standard errors]
  IdentifyModel model = IdentifyModel::smooth;
  double events_switch =
      10.0;  // hard_events: leave the continuation below this mismatch [std errors]

  // --- solver ---
  int max_iterations = 100;  // Levenberg–Marquardt iterations per stage
  double function_tolerance = 1e-10;
  // The continuation's stages before the final solve stop at this relative cost decrease
  // (never below function_tolerance): they only bring the estimates near the next stage's
  // start, and the final solve, at function_tolerance, sets the digits. It applies only when a
  // final solve follows (model hard_events, reweight or a robust loss; else the last stage is
  // the final one). The states-only start stops at max(function_tolerance, 1e-4).
  double stage_function_tolerance = 1e-7;
  double parameter_tolerance = 1e-10;
  // hard_events' final stage also stops (successfully) once every free parameter has moved by
  // less than settle_tolerance·|value| over the last settle_window successful iterations:
  // there Levenberg–Marquardt can creep for hundreds of iterations in the segment states
  // while the parameters no longer move (results/identification/README.md, the stiff gear:
  // ≤ 0.012 standard errors over 200 iterations). 0 turns the rule off.
  double settle_tolerance = 1e-6;  // [-]
  int settle_window = 10;          // [iterations]
  int threads = 1;

  // --- uncertainty (uncertainty.hpp) ---
  // Which covariance gives `std` and the 95 % intervals: the cluster-robust sandwich
  // (default; falls back to the model one when there are fewer than 4·free clusters) or
  // the model covariance σ̂² (JᵀJ)⁻¹, or max: per parameter the larger of the two standard
  // errors with the robust correlation (uncertainty_kind.hpp). Both are always reported.
  // bootstrap: the linearised parametric bootstrap (bootstrap.hpp), which simulates the
  // encoders' quantisation; its basic-bootstrap intervals are then the 95 % intervals.
  CovarianceKind covariance = CovarianceKind::robust;
  struct Bootstrap {
    int samples = 200;       // ≥ 10 (identify.bootstrap.samples)
    std::uint64_t seed = 1;  // of sample b's generator, with b (identify.bootstrap.seed)
    // Encoder count [rad]: < 0 → estimated from each log (encoder_quantum); 0 → none.
    double quantum_theta_m = -1.0;
    double quantum_theta_l = -1.0;
  } bootstrap;
  int cluster_segments = 4;  // consecutive segments per cluster of the sandwich
  // A direction of the parameters is not identifiable when its eigenvalue in the reduced,
  // relatively scaled information matrix is below rcond × the largest one (numerical rank
  // deficiency), or when the relative standard error along it exceeds max_relative_std.
  double identifiability_rcond = 1e-10;
  double max_relative_std = 0.5;

  // Progress lines ("stage 2 rho=... iter 3 cost=...") for the CLI's stderr; may be empty.
  std::function<void(const std::string&)> progress;
  // Set (by a signal handler) to stop at the next Levenberg–Marquardt iteration: the result
  // then has status interrupted and the estimates reached so far. May be null.
  const std::atomic<bool>* interrupt = nullptr;
};

}  // namespace gts
