#pragma once
// The peak of |τ(t)| inside one accepted integrator step, from the step's dense output.
//
// τ(t) = law(x(t)) is smooth inside a step (x is the step's dense polynomial; the law (17),(21)
// and PD (25) are smooth in x; the deadzone's mode does not enter the law). Given τ at the
// step's start, midpoint and end (u = 0, ½, 1 of the step), the parabola through the three
//   q(u) = τ0 + b u + c u²,  b = 4τm - 3τ0 - τ1,  c = 2(τ0 + τ1) - 4τm,
// has its vertex at u* = -b/(2c). Only when u* lies inside the step and |q(u*)| exceeds
// `peak_so_far` can the step raise the run's peak; then the extremum of sτ (s = sign of the
// vertex's value) is located by safeguarded successive parabolic interpolation (golden-section
// steps when the vertex leaves the bracket), to |Δu| ≤ 1e-9 or 40 evaluations of τ.
// The peak so found does not depend on any output grid: a 1 ms grid's samples lie below it.
#include <algorithm>
#include <cmath>

namespace gts {

// max |τ| over the step (≥ the three given values); `tau_at(u)` evaluates τ on the dense
// output at the fraction u ∈ [0, 1] of the step.
template <class F>
double step_torque_peak(double tau0, double taum, double tau1, double peak_so_far, F&& tau_at) {
  double peak = std::max({std::abs(tau0), std::abs(taum), std::abs(tau1)});
  const double b = 4.0 * taum - 3.0 * tau0 - tau1, c = 2.0 * (tau0 + tau1) - 4.0 * taum;
  if (!(c != 0.0)) return peak;
  const double u_star = -b / (2.0 * c);
  if (!(u_star > 0.0 && u_star < 1.0)) return peak;
  const double q_star = tau0 - b * b / (4.0 * c);
  if (!(std::abs(q_star) > std::max(peak, peak_so_far))) return peak;
  // Maximise g = s·τ: s = +1 at a maximum of τ (c < 0), -1 at a minimum (c > 0).
  const double s = c < 0.0 ? 1.0 : -1.0;
  auto g = [&](double u) { return s * tau_at(u); };
  // Bracket a < m < z with g(m) ≥ g(a), g(z).
  double a = 0.0, m = 0.5, z = 1.0;
  double ga = s * tau0, gm = s * taum, gz = s * tau1;
  double u = u_star, gu = g(u);
  peak = std::max(peak, std::abs(gu));
  constexpr double kGolden = 0.3819660112501051;  // (3 - √5)/2
  for (int it = 0; it < 40; ++it) {
    // Put u into the bracket: keep the best of the four points with its two neighbours.
    if (u < m) {
      if (gu >= gm) {
        z = m;
        gz = gm;
        m = u;
        gm = gu;
      } else {
        a = u;
        ga = gu;
      }
    } else {
      if (gu >= gm) {
        a = m;
        ga = gm;
        m = u;
        gm = gu;
      } else {
        z = u;
        gz = gu;
      }
    }
    if (z - a <= 1e-9) break;
    // The vertex of the parabola through (a, m, z), or a golden step into the larger side.
    const double p = (m - a) * (m - a) * (gm - gz) - (m - z) * (m - z) * (gm - ga);
    const double q = (m - a) * (gm - gz) - (m - z) * (gm - ga);
    double v = q != 0.0 ? m - 0.5 * p / q : m;
    const double tol = 1e-10;
    if (!(v > a + tol && v < z - tol) || std::abs(v - m) < tol)
      v = (m - a > z - m) ? m - kGolden * (m - a) : m + kGolden * (z - m);
    if (std::abs(v - m) < tol) break;
    u = v;
    gu = g(u);
    peak = std::max(peak, std::abs(gu));
  }
  return peak;
}

}  // namespace gts
