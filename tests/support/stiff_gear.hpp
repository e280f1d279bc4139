#pragma once
// A trajectory comparison for the stiff gear of issue 5 (stiff_gear() lives in
// support/paper_cases.hpp), shared by the identification integrator tests.
#include <algorithm>
#include <cmath>
#include <vector>

#include "model/plant.hpp"
#include "paper_cases.hpp"  // stiff_gear()

namespace gts::test {

// Largest difference of θ_m or N0·θ_l between two trajectories [rad].
inline double max_theta_error(const std::vector<PlantState<double>>& a,
                              const std::vector<PlantState<double>>& b, double N0) {
  double e = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    e = std::max(e, std::abs(a[k][2] - b[k][2]));
    e = std::max(e, std::abs(N0 * (a[k][0] - b[k][0])));
  }
  return e;
}

}  // namespace gts::test
