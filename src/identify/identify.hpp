#pragma once
// Identification of the plant parameters of (1)–(2) from logs: output error with multiple
// shooting, the smooth deadzone T_s (3) hardened by continuation in ϱ, a final check on the
// hard model (2), standard errors from the covariance at the optimum. See
// results/identification/README.md for the method, its choices and a worked example.
#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "identify/experiment.hpp"
#include "identify/hold_choice.hpp"
#include "identify/identify_options.hpp"
#include "identify/model_choice.hpp"
#include "identify/sampling.hpp"
#include "model/errors.hpp"
#include "model/plant.hpp"

namespace gts {

struct ParameterEstimate {
  std::string name;
  double value = 0;       // estimate                      [SI]
  double initial = 0;     // starting value of the fit
  double std = 0;         // standard error (NaN when not identifiable), of covariance_method
  double std_model = 0;   // from σ̂² (JᵀJ)⁻¹
  double std_robust = 0;  // from the cluster-robust sandwich (NaN when unavailable)
  double std_bootstrap = std::numeric_limits<double>::quiet_NaN();  // from the bootstrap (NaN
                                                                    // unless covariance: bootstrap)
  double ci_low = 0, ci_high = 0;  // 95 % interval value ± 1.96 std (bootstrap: its std)
  // covariance: bootstrap: the basic bootstrap 95 % interval, [θ̂ − Δθ_(97.5 %), θ̂ − Δθ_(2.5 %)]
  // (NaN otherwise): it follows a skewed distribution, but its tails rest on the 5 outermost
  // of 200 samples, and it covered less than ± 1.96 std in the Monte Carlo studies
  // (results/identification/bootstrap/README.md), so it is reported beside the interval.
  double ci_basic_low = std::numeric_limits<double>::quiet_NaN();
  double ci_basic_high = std::numeric_limits<double>::quiet_NaN();
  double lower = 0, upper = 0;  // bounds used (±inf: none)
  bool identifiable = true;
  bool at_bound = false;       // ended on a bound: its interval is not meaningful
  std::string initial_source;  // "given", "equation_error" or "plant"
};

// One stage of the continuation in ϱ.
struct RhoStage {
  double rho = 0;  // soft degree [1/(N·m)]
  int iterations = 0;
  double cost = 0;           // ½ Σ r² at the stage's end
  double mismatch = 0;       // ‖r_smooth − r_hard‖/σ̂ at the stage's end [standard errors]
  bool hard_events = false;  // the stage fitted the hard model (2) (model: hard_events; rho unused)
  std::string termination;   // Ceres' message
};

// Per-log quality of fit.
struct LogFit {
  std::string name;
  bool held_out = false;    // a validation log (not used in the fit)
  bool motor_only = false;  // no load encoder: θ_l, θ fit % and θ_l residuals are NaN
  SamplingStats sampling;   // its timestamps: median interval, jitter, gaps
  // fit % = 100 (1 − ‖y − ŷ‖/‖y − mean y‖) of the free-run simulation (hard model (2),
  // driven by the logged torque from the estimated initial state) on θ_l, θ_m, θ.
  double fit_theta_l = 0, fit_theta_m = 0, fit_theta = 0;
  // RMS of the multiple-shooting measurement residuals (fitted logs) [rad].
  double rms_theta_m = 0, rms_theta_l = 0;
  double noise_theta_m = 0, noise_theta_l = 0;  // noise std used in the final weights [rad]
  double noise_omega_m = 0, noise_omega_l = 0;  // the same for the speeds [rad/s] (0: not fitted)
  double torque_noise = 0;                      // additive part [N·m]
  double torque_noise_relative = 0;             // multiplicative part [-]
  int samples_per_segment = 0, segments = 0, substeps = 0;
  PlantState<double> x0 = PlantState<double>::Zero();  // initial state used for the free run
  // Free-run simulation at every sample, in the log's coordinates: [θ_l + δ, ω_l, θ_m, ω_m]
  // (δ = plant.delta, 0 by default); the same for segment_prediction.
  std::vector<PlantState<double>> simulated;
  // Multiple-shooting prediction at every sample (fitted logs only; empty otherwise).
  std::vector<PlantState<double>> segment_prediction;
};

struct IdentifyResult {
  Status status = Status::ok;
  std::string message;
  PlantParams plant;                         // the identified plant (fixed ones as given)
  std::vector<ParameterEstimate> estimates;  // free parameters, in the order of options.free
  Eigen::MatrixXd covariance;                // of the free parameters (identifiable ones) [SI²]
  Eigen::MatrixXd correlation;
  std::string covariance_method;  // "robust", "model" or "bootstrap": which `covariance` is
  Eigen::MatrixXd covariance_model, covariance_robust;
  int clusters = 0;  // clusters of the sandwich
  // covariance: bootstrap (bootstrap.hpp): samples asked, failures left out, seed, and per
  // fitted log the encoder counts and dither used [rad].
  int bootstrap_samples = 0, bootstrap_failures = 0;
  double bootstrap_wall_time = 0;  // [s], included in wall_time
  unsigned long bootstrap_seed = 0;
  std::vector<double> bootstrap_quantum_theta_m, bootstrap_quantum_theta_l;
  std::vector<double> bootstrap_dither_theta_m, bootstrap_dither_theta_l;
  std::vector<std::string> not_identifiable;  // names, when status == not_identifiable
  std::string identifiability_note;
  // A log has the motor encoder only: the identifiable subset is the free parameters not in
  // not_identifiable (the rank test of uncertainty.hpp; their estimates' `identifiable` flag).
  bool motor_only = false;
  HoldChoice hold_choice;   // the input hold used, and with input_hold: auto the evidence
  double sigma2 = 0;        // residual variance factor SSR/(m − p) of the weighted residuals
  long num_residuals = 0;   // m
  long num_parameters = 0;  // p (segment states + free parameters)
  // max |ceres::Covariance − own Schur complement| in units of std (−1: not computed)
  double covariance_crosscheck = -1;
  std::vector<RhoStage> stages;
  int iterations = 0;     // Levenberg–Marquardt iterations, all stages
  double wall_time = 0;   // [s]
  double rms_smooth = 0;  // RMS of the weighted residuals, final model (smooth, or hard_events)
  double rms_hard = 0;    // the same residuals recomputed with the hard model (2)
  std::string equation_error_note;
  std::vector<LogFit> fits;  // fitted logs, then validation logs
  // Issue 16 item 4 (model_choice.hpp): is there a gap (the 95 % interval of α_l + α_r
  // excludes 0), and, with options.compare_coulomb, the fits with and without Coulomb friction
  // compared by BIC (this result is the chosen one's).
  BacklashDetection backlash;
  CoulombComparison coulomb_comparison;
};

// Identifies the free parameters of `options` from `logs` (experiments sharing the plant)
// and evaluates the fit on `validation` logs too. Bad input (invalid logs or options) →
// InputError; algorithm trouble → result.status.
IdentifyResult identify(const std::vector<ExperimentLog>& logs, const IdentifyOptions& options,
                        const std::vector<ExperimentLog>& validation = {});

// fit % = 100 (1 − ‖y − ŷ‖/‖y − mean y‖).
double fit_percent(const std::vector<double>& y, const std::vector<double>& yhat);

// Free-run simulation of the open-loop plant through a log from x0 (every sample);
// `events`: the hard model (2) by event-located RK4 (model is then ignored).
std::vector<PlantState<double>> simulate_log(const PlantParams& p, const ExperimentLog& log,
                                             const PlantState<double>& x0, InputHold hold,
                                             int n_sub, const PlantModel& model,
                                             bool events = false);

}  // namespace gts
