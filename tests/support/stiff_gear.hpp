#pragma once
// The stiff, realistic gear of issue 5 (problems/identify_stiff_gear_pd_sine.yaml) and a
// trajectory comparison, shared by the identification integrator tests.
#include <algorithm>
#include <cmath>
#include <vector>

#include "model/plant.hpp"

namespace gts::test {

// J_m = 2e-4, J_l = 0.05, N0 = 10, k_l = 300, k_r = 400 N·m/rad, gap −0.005 … 0.003 rad.
inline PlantParams stiff_gear() {
  PlantParams p;
  p.J_m = 2e-4;
  p.J_l = 0.05;
  p.c_m = 0.01;
  p.c_l = 0.2;
  p.N0 = 10;
  p.k_l = 300;
  p.k_r = 400;
  p.alpha_l = 0.005;
  p.alpha_r = 0.003;
  return p;
}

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
