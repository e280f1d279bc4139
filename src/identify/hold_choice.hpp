#pragma once
// input_hold: auto — the torque between samples chosen from the data (issue 16).
//
// A drive logs the torque it commands, held over each control period; a continuous signal
// sampled is better interpolated linearly. The two differ by half a sample of delay, which
// biases the gap edges (the held 1 kHz PD logs: α_r +0.4…0.8 % with linear, 0.04…0.34 %
// with zoh). Two tests, in order:
//  1. steps: the share of consecutive torque samples that are equal (|Δτ| ≤ 1e-12·max|τ|).
//     A logger faster than the drive's control period sees its command as runs of equal
//     values: a share ≥ 0.5 → zoh, with no fit to compare.
//  2. fit comparison (the logger samples at the control period, or the torque is noisy):
//     the fit is run with linear and with zoh; each is scored by −2 ln L of its
//     measurement residuals, Σ_logs n (ln rms_θm² + ln rms_θl²) (hard-model segment
//     prediction; the encoders' noise variances profiled out; θ_m only in the motor-only
//     mode). The two models have the same parameters, so the smaller score wins (a
//     likelihood-ratio/AIC comparison); Δ = score_linear − score_zoh > 0 favours zoh.
// The result keeps the choice, the statistics and the other fit's estimates.
#include <limits>
#include <string>
#include <vector>

#include "identify/experiment.hpp"
#include "identify/input_interpolation.hpp"

namespace gts {

struct HoldChoice {
  bool automatic = false;  // input_hold: auto (else the given hold, method "given")
  InputHold chosen = InputHold::linear;
  std::string method = "given";  // "given", "steps" or "fit_comparison"
  double repeated_fraction = std::numeric_limits<double>::quiet_NaN();  // test 1
  double score_linear = std::numeric_limits<double>::quiet_NaN();       // −2 ln L, test 2
  double score_zoh = std::numeric_limits<double>::quiet_NaN();
  double delta = std::numeric_limits<double>::quiet_NaN();  // score_linear − score_zoh
  // The estimates of the fit not chosen (fit comparison), in the order of the free ones.
  std::vector<std::string> alternative_names;
  std::vector<double> alternative_values;
  std::string note;  // one line: the choice and why
};

// Share of consecutive equal torque samples over all logs (test 1).
double repeated_torque_fraction(const std::vector<ExperimentLog>& logs);

// The share above which the torque is taken as held (test 1).
constexpr double kHeldRepeatedFraction = 0.5;
// |Δ| below which the fit comparison's choice is reported as weak evidence (a likelihood
// ratio below e^5).
constexpr double kWeakHoldEvidence = 10.0;

}  // namespace gts
