#include "identify/hold_choice.hpp"

#include <algorithm>
#include <cmath>

namespace gts {

double repeated_torque_fraction(const std::vector<ExperimentLog>& logs) {
  long equal = 0, pairs = 0;
  for (const auto& l : logs) {
    double m = 0;
    for (double v : l.tau) m = std::max(m, std::abs(v));
    const double tol = 1e-12 * m;
    for (size_t k = 1; k < l.tau.size(); ++k, ++pairs)
      if (std::abs(l.tau[k] - l.tau[k - 1]) <= tol) ++equal;
  }
  return pairs > 0 ? double(equal) / double(pairs) : 0.0;
}

}  // namespace gts
