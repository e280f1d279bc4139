#pragma once
// Range of ι = dT_s/dθ (16) over θ ∈ ℝ.
//
// The paper states k_m = min(k_l,k_r) ≤ ι ≤ k_M = max(k_l,k_r) below (16). In fact
//   ι(θ) = k_r S(a) + k_l S(b) ∈ (0, k_l + k_r),  a = ϱk_r(θ-α_r), b = -ϱk_l(θ+α_l),
// and, with α_l + α_r > 0, ι dips below k_m inside the gap (ι ≈ k_r e^{a} + k_l e^{b} → 0 as
// ϱ grows) and, for k_l ≠ k_r, also far out on the softer flank's side; for k_l ≠ k_r it
// exceeds k_M far out on the stiffer flank's side (the softer flank's logistic term decays
// slower). ι is smooth, so its extrema are the roots of λ = ι' (graded grid + bisection,
// theta_search.hpp) compared with the limits k_l (θ → -∞) and k_r (θ → +∞).
#include "analysis/theta_search.hpp"
#include "model/plant_params.hpp"

namespace gts {

struct IotaRange {
  double rho = 0.0;
  double inf = 0.0;             // inf_θ ι                                          [N·m/rad]
  double theta_inf = 0.0;       // where (±inf when the infimum is a limit)         [rad]
  double sup = 0.0;             // sup_θ ι                                          [N·m/rad]
  double theta_sup = 0.0;       //                                                  [rad]
  double k_m = 0.0, k_M = 0.0;  // min and max of k_l, k_r                         [N·m/rad]
  int critical_points = 0;      // roots of λ found
};

IotaRange iota_range(const PlantParams& p, double rho, const ThetaGridOptions& grid = {});

}  // namespace gts
