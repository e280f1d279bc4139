#pragma once
// The closed loop at rest for a constant reference, as `gts simulate` reports it: the
// slowest decay rate of the motor at the rest points of the gap (rest_decay_rate,
// analysis/rest_analysis.hpp) and against a contact of any stiffness N in
// [contact_lo, contact_hi]·max(k_l, k_r) (contact_decay_rate, analysis/contact_stability.hpp:
// negative means the loop can hunt). The minimum over `theta_grid` points of the plant's gap,
// the law computed with the problem's law plant. For the FL laws only.
#include <optional>
#include <vector>

#include "sim/simulate.hpp"

namespace gts {

struct RestStability {
  double rest_decay_rate = 0.0;                // [1/s]
  double contact_decay_rate = 0.0;             // [1/s]
  double contact_lo = 0.01, contact_hi = 1.0;  // N range, fractions of max(k_l, k_r)
  bool singular = false;                       // the law cannot be evaluated at some rest point
};

// nullopt unless the controller is fl or fl_printed and the reference a step (its final
// value is the constant reference).
std::optional<RestStability> rest_stability(const SimulationProblem& pb, int theta_grid = 41,
                                            double contact_lo = 0.01, double contact_hi = 1.0);

// The slowest decay rate against a contact of stiffness N = f·max(k_l, k_r) for each f of
// `fractions`, the minimum over `theta_grid` rest points of the gap (contact_decay_rate_at):
// where in N the loop is closest to hunting, also below contact_lo, where contact_decay_rate
// does not look. Empty under the conditions of rest_stability; -inf where the law is singular.
std::vector<double> contact_rate_profile(const SimulationProblem& pb,
                                         const std::vector<double>& fractions, int theta_grid = 41);

}  // namespace gts
