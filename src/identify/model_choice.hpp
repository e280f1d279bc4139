#pragma once
// Detection and model choice of an identification (issue 16, item 4).
//
// Backlash detection: the gap width w = α_l + α_r (the deadzone (2) is 0 for
// −α_l ≤ θ ≤ α_r) with var w = Σ_ij C_ij over the free break points (C: the reported
// covariance; a fixed one adds nothing). Detected when the 95 % interval w ± 1.96 σ_w excludes
// 0, i.e. its lower end is > 0. A rigid drive's fit ends with α at (or near) its lower bound 0:
// its interval then reaches 0 or below → "no backlash detected", an outcome, not an error.
//
// Coulomb model choice: the fit is run with the Coulomb frictions T_cm, T_cl (model/plant.hpp)
// and again without them (both fixed at 0, removed from the free parameters). Each is scored by
// −2 ln L of its measurement residuals with the encoders' noise variances profiled out,
// Σ_logs n (ln rms_θm² + ln rms_θl²) (as hold_choice.hpp), k = its parameters (segment states
// and free parameters), n = its measurement residuals:
//   AIC = −2 ln L + 2k,   BIC = −2 ln L + k ln n.
// The smaller BIC wins (BIC: consistent, so a log without Coulomb friction picks the simpler
// model as n grows; AIC's penalty 2 per parameter lets a spurious one in 16 % of the time).
// A fit that did not end ok loses to one that did.
#include <limits>
#include <string>
#include <vector>

namespace gts {

struct IdentifyResult;

struct BacklashDetection {
  bool tested = false;    // alpha_l or alpha_r is free (else the gap is given, not measured)
  bool detected = false;  // the 95 % interval of the width excludes 0
  double width = std::numeric_limits<double>::quiet_NaN();                     // α_l + α_r [rad]
  double std = std::numeric_limits<double>::quiet_NaN();                       // [rad]
  double ci_low = std::numeric_limits<double>::quiet_NaN(), ci_high = ci_low;  // [rad]
  std::string note;  // one line: yes/no and why
};

// From r.plant, r.estimates and r.covariance (an unidentifiable break point: not decided,
// detected false, said in the note).
BacklashDetection detect_backlash(const IdentifyResult& r);

struct ModelScore {
  std::string model;  // "coulomb" or "no_coulomb"
  std::string status;
  double neg2_log_likelihood = std::numeric_limits<double>::quiet_NaN();
  long parameters = 0;  // k: segment states + free parameters
  long residuals = 0;   // n: measurement residuals of the fitted logs
  double aic = std::numeric_limits<double>::quiet_NaN();
  double bic = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> names;  // free parameters and their estimates
  std::vector<double> values;
};

struct CoulombComparison {
  bool performed = false;
  ModelScore coulomb, no_coulomb;
  std::string chosen;                                           // "coulomb" or "no_coulomb"
  double delta_bic = std::numeric_limits<double>::quiet_NaN();  // BIC(no) − BIC(coulomb)
  double delta_aic = std::numeric_limits<double>::quiet_NaN();
  std::string note;
};

// −2 ln L, k, n, AIC, BIC of a fit (NaN scores when it produced no log fits).
ModelScore model_score(const IdentifyResult& r, const std::string& model);

// The choice between the two fits' scores (performed = true).
CoulombComparison choose_coulomb(const IdentifyResult& with, const IdentifyResult& without);

}  // namespace gts
