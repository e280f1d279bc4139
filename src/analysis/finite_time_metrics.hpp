#pragma once
// Finite-time accuracy of a run, exact on the integrator's per-step polynomials of the load
// angle y = θ_l (sim/load_segment.hpp), not sampled from the output grid:
//  - the range of y over a window [t_a, t_b]: the extremes of each step's quartic are at the
//    window's ends or at roots of y'(s), found on the pieces where y' is monotone (split at
//    the roots of the quadratic y''); window_error = max |r - y| over the window;
//  - y at a given time;
//  - the last time y is outside a band |y - c| ≤ w: settling (c = r_f, w = settling band) and
//    time to rest (c = y(t_final), w = rest tolerance). On a monotone piece |y - c| is
//    V-shaped, so the last crossing into the band is unique there (bisection).
#include <optional>
#include <vector>

#include "sim/load_segment.hpp"

namespace gts {

struct LoadRange {
  double lo = 0.0, hi = 0.0;
  bool empty = true;  // no segment overlaps the window
};

// min and max of y over [t_a, t_b] (clipped to the run).
LoadRange load_range(const std::vector<LoadSegment>& segs, double t_a, double t_b);

// y(t), t clipped to the run; nullopt without segments.
std::optional<double> load_at(const std::vector<LoadSegment>& segs, double t);

// max |r - y(t)| over [t_a, t_b] for a constant r; nullopt when the window misses the run.
std::optional<double> window_error(const std::vector<LoadSegment>& segs, double r, double t_a,
                                   double t_b);

// The last time t with |y(t) - c| > w: 0 when y never leaves the band, nullopt when it is
// still outside at the end of the run.
std::optional<double> last_time_outside(const std::vector<LoadSegment>& segs, double c, double w);

}  // namespace gts
