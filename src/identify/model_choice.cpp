#include "identify/model_choice.hpp"

#include <cmath>
#include <sstream>

#include "identify/identify.hpp"

namespace gts {

BacklashDetection detect_backlash(const IdentifyResult& r) {
  BacklashDetection d;
  std::vector<int> idx;  // positions of alpha_l, alpha_r among the estimates
  bool undecided = false;
  for (size_t i = 0; i < r.estimates.size(); ++i) {
    const auto& e = r.estimates[i];
    if (e.name != "alpha_l" && e.name != "alpha_r") continue;
    idx.push_back(int(i));
    undecided |= !e.identifiable;
  }
  d.width = r.plant.alpha_l + r.plant.alpha_r;
  std::ostringstream os;
  os.precision(4);
  if (idx.empty()) {
    os << "not tested: alpha_l, alpha_r are fixed (gap width " << d.width << " rad given)";
    d.note = os.str();
    return d;
  }
  d.tested = true;
  double var = 0;
  const bool have_cov = r.covariance.rows() == long(r.estimates.size());
  for (int i : idx)
    for (int j : idx) var += have_cov ? r.covariance(i, j) : std::nan("");
  d.std = std::sqrt(var);
  d.ci_low = d.width - 1.96 * d.std;
  d.ci_high = d.width + 1.96 * d.std;
  if (undecided || !std::isfinite(d.std)) {
    os << "not decided: the gap width " << d.width << " rad has no valid standard error"
       << (undecided ? " (a break point is not identifiable)" : "");
  } else {
    d.detected = d.ci_low > 0;
    os << (d.detected ? "yes" : "no") << ": gap width alpha_l + alpha_r = " << d.width << " ± "
       << d.std << " rad, 95 % interval [" << d.ci_low << ", " << d.ci_high << "] "
       << (d.detected ? "excludes 0" : "reaches 0");
  }
  d.note = os.str();
  return d;
}

ModelScore model_score(const IdentifyResult& r, const std::string& model) {
  ModelScore s;
  s.model = model;
  s.status = to_string(r.status);
  double score = 0;
  long n = 0;
  int fitted = 0;
  for (const auto& f : r.fits) {
    if (f.held_out) continue;
    ++fitted;
    const double m = double(f.simulated.size());
    score += m * std::log(f.rms_theta_m * f.rms_theta_m);
    n += long(m);
    if (!f.motor_only) score += m * std::log(f.rms_theta_l * f.rms_theta_l), n += long(m);
  }
  s.residuals = n;
  s.parameters = r.num_parameters;
  for (const auto& e : r.estimates) s.names.push_back(e.name), s.values.push_back(e.value);
  if (fitted == 0 || n == 0) return s;
  s.neg2_log_likelihood = score;
  s.aic = score + 2.0 * double(s.parameters);
  s.bic = score + double(s.parameters) * std::log(double(n));
  return s;
}

CoulombComparison choose_coulomb(const IdentifyResult& with, const IdentifyResult& without) {
  CoulombComparison c;
  c.performed = true;
  c.coulomb = model_score(with, "coulomb");
  c.no_coulomb = model_score(without, "no_coulomb");
  c.delta_bic = c.no_coulomb.bic - c.coulomb.bic;
  c.delta_aic = c.no_coulomb.aic - c.coulomb.aic;
  const bool ok_with = with.status == Status::ok && std::isfinite(c.coulomb.bic);
  const bool ok_without = without.status == Status::ok && std::isfinite(c.no_coulomb.bic);
  std::ostringstream os;
  os.precision(6);
  bool coulomb;
  if (ok_with != ok_without) {
    coulomb = ok_with;
    os << (coulomb ? "coulomb" : "no_coulomb") << ": the other fit ended "
       << (coulomb ? c.no_coulomb.status : c.coulomb.status);
  } else {
    // Both ok (or both not): the smaller BIC; a NaN one loses.
    coulomb = std::isfinite(c.coulomb.bic) && !(c.no_coulomb.bic <= c.coulomb.bic);
    os << (coulomb ? "coulomb" : "no_coulomb") << " by BIC: " << c.coulomb.bic
       << " (Coulomb, k = " << c.coulomb.parameters << ") vs " << c.no_coulomb.bic
       << " (without, k = " << c.no_coulomb.parameters << "), n = " << c.coulomb.residuals
       << "; AIC " << c.coulomb.aic << " vs " << c.no_coulomb.aic
       << (((c.delta_aic > 0) == coulomb) ? " (agrees)" : " (disagrees)");
  }
  c.chosen = coulomb ? "coulomb" : "no_coulomb";
  c.note = os.str();
  return c;
}

}  // namespace gts
