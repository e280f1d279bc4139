#pragma once
// Global 1-D searches over the relative displacement θ ∈ ℝ for functions that are smooth on
// each of the three pieces of the hard deadzone (2): (-∞, -α_l], [-α_l, α_r], [α_r, +∞).
//
// Every function searched here (η = Dead - T_s, ι, λ and the modelling error σ(θ) of (18))
// varies on the length scale ℓ = 1/(ϱ k_M) next to the break points and decays like
// e^{-ϱ k_m d} at distance d from the gap, so a grid that is dense (spacing ℓ/per_scale) at
// the break points and grows geometrically (by 1 + 1/(8 per_scale) per point beyond 8ℓ)
// resolves every feature: exponential-type features at distance d have width ~ d.
// Candidates found on the grid (sign changes, local maxima of |f|) are then refined to
// machine precision by bisection or golden-section search.
#include <functional>
#include <vector>

#include "model/plant_params.hpp"

namespace gts {

struct ThetaGridOptions {
  int per_scale = 16;        // grid points per length ℓ = 1/(ϱ k_M) at the break points  [-]
  double reach = 60.0;       // outer pieces extend to reach/(ϱ k_m) beyond the gap          [-]
  long max_points = 400000;  // cap on points per piece (very wide gaps at huge ϱ)         [-]
};

// Sample points of the three pieces, each sorted and including its finite ends
// (left = [-α_l - L, -α_l], gap = [-α_l, α_r], right = [α_r, α_r + L]).
struct ThetaGrid {
  std::vector<double> left, gap, right;
  double far_distance = 0.0;  // L: distance from the gap covered on each side      [rad]
};

ThetaGrid theta_grid(const PlantParams& p, double rho, const ThetaGridOptions& o = {});

// Points in [x0, x1]: spacing h0 at both ends, growing geometrically (scale `ell`) towards
// the middle; always includes x0 and x1 and at least `min_inner` interior points.
std::vector<double> graded_points(double x0, double x1, double h0, double ell, long max_points,
                                  int min_inner = 8);

// Roots of f on the sorted points xs: each sign change between consecutive points is
// bisected to machine precision (f continuous on [xs.front(), xs.back()]). Exact zeros on
// the grid are returned too.
std::vector<double> sign_change_roots(const std::function<double(double)>& f,
                                      const std::vector<double>& xs);

struct ThetaExtremum {
  double theta = 0.0;  // argmax of |f|                 [rad]
  double value = 0.0;  // f(theta), signed
};

// max |f| over [xs.front(), xs.back()] for f smooth there: the grid's local maxima of |f|
// (ends included) refined by golden-section search on their brackets.
ThetaExtremum max_abs_on_points(const std::function<double(double)>& f,
                                const std::vector<double>& xs);

// max |f| over the whole grid (all three pieces, each searched on its own so that kinks at
// the break points are respected).
ThetaExtremum max_abs_on_grid(const std::function<double(double)>& f, const ThetaGrid& g);

}  // namespace gts
