#pragma once
// Softening error η = Dead - T_s of Theorem 1, (6)-(8): its exact supremum over θ ∈ ℝ.
//
// With a = ϱ k_r (θ - α_r), b = -ϱ k_l (θ + α_l), sp(x) = ln(1+e^x), S the logistic function:
//   θ ≥ α_r:       η = [sp(b) - sp(-a)]/ϱ,   η' = k_r - ι = k_r S(-a) - k_l S(b)
//   -α_l < θ < α_r: η = [sp(b) - sp(a)]/ϱ,    η' = -ι < 0 (strictly decreasing)
//   θ ≤ -α_l:      η = [sp(-b) - sp(a)]/ϱ,   η' = k_l - ι = k_l S(-b) - k_r S(a)
// (forms free of cancellation). Every sp argument above is ≤ 0 on its piece, so each
// term lies in (0, ln 2] and |η| < ln2/ϱ for every θ (a rigorous bound, reached as
// ϱ k (α_l+α_r) → ∞). The break-point values are
//   η(α_r)  = -(1/ϱ) ln(2/(1 + e^{-ϱ k_l (α_l+α_r)})) < 0,
//   η(-α_l) = +(1/ϱ) ln(2/(1 + e^{-ϱ k_r (α_l+α_r)})) > 0,
// (k_l at α_r and k_r at -α_l: (4) and (7) print them the other way round, and with the
// opposite signs). For k_l ≠ k_r the outer pieces change sign: e.g. for k_l < k_r,
// sp(b) decays slower than sp(-a) as θ → +∞, so η > 0 far right although η(α_r) < 0.
// sup|η| is therefore found by root-finding η' on each outer piece (graded grid + bisection,
// see theta_search.hpp) and comparing |η| at those critical points, at the break points and
// the limits 0 at ±∞; beyond the searched distance L, |η| ≤ e^{-ϱ k_m L}/ϱ (tail_bound).
#include "analysis/theta_search.hpp"
#include "model/plant_params.hpp"

namespace gts {

// η(θ) on its piece, in the cancellation-free forms above.
double softening_error_stable(double theta, const PlantParams& p, double rho);
// η'(θ) on its piece (one-sided at the break points: `piece` = -1 left, 0 gap, +1 right).
double softening_error_slope(double theta, const PlantParams& p, double rho, int piece);

struct SofteningErrorSup {
  double rho = 0.0;             // soft degree ϱ                                  [1/(N·m)]
  double sup_abs = 0.0;         // sup_θ |η(θ)|                                   [N·m]
  double theta_sup_abs = 0.0;   // where it is attained                           [rad]
  double max_value = 0.0;       // sup_θ η(θ) (≥ 0: η → 0 at ±∞)                 [N·m]
  double theta_max = 0.0;       //                                                [rad]
  double min_value = 0.0;       // inf_θ η(θ) (≤ 0)                               [N·m]
  double theta_min = 0.0;       //                                                [rad]
  double eta_at_alpha_r = 0.0;  // η(α_r)                                         [N·m]
  double eta_at_minus_alpha_l = 0.0;  // η(-α_l)                                   [N·m]
  double ln2_over_rho = 0.0;          // the rigorous bound ln2/ϱ                       [N·m]
  double tail_bound = 0.0;            // |η| beyond the searched range is below this    [N·m]
  double search_distance = 0.0;       // L, searched on both sides of the gap           [rad]
  int critical_points = 0;            // roots of η' found on the outer pieces
  // Extremes of η on each piece: index 0 = left (θ ≤ -α_l), 1 = gap, 2 = right (θ ≥ α_r);
  // the outer pieces include their limit 0 at ±∞.
  double piece_max[3] = {0, 0, 0}, piece_min[3] = {0, 0, 0};              // [N·m]
  double theta_piece_max[3] = {0, 0, 0}, theta_piece_min[3] = {0, 0, 0};  // [rad]
};

SofteningErrorSup softening_error_sup(const PlantParams& p, double rho,
                                      const ThetaGridOptions& grid = {});

// Bound (8) exactly as printed: lower = -(1/ϱ) ln((1+e^{-ϱ k_l w})/2) > 0 and
// upper = (1/ϱ) ln((1+e^{-ϱ k_r w})/2) < 0 with w = α_l + α_r: lower > upper, an empty
// interval. The intended reading (signs repaired, k_l/k_r as in (7)) is
// [-(1/ϱ)ln(2/(1+e^{-ϱ k_l w})), (1/ϱ)ln(2/(1+e^{-ϱ k_r w}))] = [η(α_r), η(-α_l)].
struct PaperBound8 {
  double lower_printed = 0.0, upper_printed = 0.0;    // [N·m]
  double lower_repaired = 0.0, upper_repaired = 0.0;  // [N·m]
};
PaperBound8 paper_bound_8(const PlantParams& p, double rho);

}  // namespace gts
