#pragma once
// The load angle y = θ_l over one accepted integrator step, as a polynomial in s:
//   y(t0 + s·h) = c0 + c1 s + c2 s² + c3 s³ + c4 s⁴,   s ∈ [0, s_end],
// the step covering [t0, t0 + s_end·h] (s_end < 1 when the step was cut at an event).
//  * DOPRI5: the 4th-order dense output of Hairer, Nørsett & Wanner (Solving ODEs I, §II.6),
//    y = r1 + s(r2 + (1-s)(r3 + s(r4 + (1-s) r5))), expanded into monomials;
//  * fixed-step RK4: the cubic Hermite interpolant of (θ_l, ω_l) at the step's ends.
// The finite-time metrics (analysis/finite_time_metrics.hpp) are exact on these pieces: a
// window's extremes come from the roots of y'(s), not from the output grid.
#include <array>

namespace gts {

struct LoadSegment {
  double t0 = 0.0, h = 0.0, s_end = 1.0;
  std::array<double, 5> c{};
  double t1() const { return t0 + s_end * h; }
  double y(double s) const { return c[0] + s * (c[1] + s * (c[2] + s * (c[3] + s * c[4]))); }
  double dy_ds(double s) const { return c[1] + s * (2 * c[2] + s * (3 * c[3] + s * 4 * c[4])); }
  double d2y_ds2(double s) const { return 2 * c[2] + s * (6 * c[3] + s * 12 * c[4]); }

  // From DOPRI5's dense-output coefficients of the load angle (component 0).
  static LoadSegment from_dopri5(double t0, double h, double s_end, double r1, double r2, double r3,
                                 double r4, double r5) {
    LoadSegment g;
    g.t0 = t0;
    g.h = h;
    g.s_end = s_end;
    g.c = {r1, r2 + r3, -r3 + r4 + r5, -r4 - 2 * r5, r5};
    return g;
  }
  // Cubic Hermite through (y0, v0) at t0 and (y1, v1) at t0 + h (v = dy/dt = ω_l).
  static LoadSegment hermite(double t0, double h, double y0, double v0, double y1, double v1) {
    LoadSegment g;
    g.t0 = t0;
    g.h = h;
    g.s_end = 1.0;
    const double m0 = h * v0, m1 = h * v1;
    g.c = {y0, m0, -3 * y0 - 2 * m0 + 3 * y1 - m1, 2 * y0 + m0 - 2 * y1 + m1, 0.0};
    return g;
  }
};

}  // namespace gts
