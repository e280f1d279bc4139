#include "analysis/finite_time_metrics.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace gts {

namespace {

// Pieces of [a, b] on which y is monotone: the breaks are the roots of y'(s). y' is a cubic;
// between consecutive roots of y'' (a quadratic, solved in closed form) it is monotone and has
// at most one root, located by bisection. Writes the sorted breaks a = p0 < ... < pk = b.
int monotone_breaks(const LoadSegment& g, double a, double b, std::array<double, 8>& p) {
  std::array<double, 4> q{};  // a, roots of y'' in (a, b), b
  int nq = 0;
  q[nq++] = a;
  const double A = 12 * g.c[4], B = 6 * g.c[3], C = 2 * g.c[2];
  double r[2];
  int nr = 0;
  if (A != 0.0) {
    const double disc = B * B - 4 * A * C;
    if (disc > 0) {
      const double sq = std::sqrt(disc);
      const double t = -0.5 * (B + (B >= 0 ? sq : -sq));  // stable roots
      r[nr++] = t / A;
      if (t != 0.0) r[nr++] = C / t;
    }
  } else if (B != 0.0) {
    r[nr++] = -C / B;
  }
  std::sort(r, r + nr);
  for (int i = 0; i < nr; ++i)
    if (r[i] > a && r[i] < b) q[nq++] = r[i];
  q[nq++] = b;
  int np = 0;
  p[np++] = a;
  for (int i = 0; i + 1 < nq; ++i) {
    double lo = q[i], hi = q[i + 1];
    double flo = g.dy_ds(lo), fhi = g.dy_ds(hi);
    if (flo != 0.0 && fhi != 0.0 && (flo < 0) != (fhi < 0)) {
      // Newton on y' (y'' is exact), kept inside the bracket [lo, hi] of the sign change
      // (bisection when a step leaves it): converges in a few steps where plain bisection to
      // 1e-15 took ~50 evaluations (half of a tune's time went here). The extremum's value
      // y(s) is flat in s, so the last digits of s do not reach it.
      double s = 0.5 * (lo + hi);
      for (int it = 0; it < 100 && hi - lo > 1e-15; ++it) {
        const double fs = g.dy_ds(s);
        if (fs == 0.0) break;
        if ((fs < 0) == (flo < 0))
          lo = s;
        else
          hi = s;
        const double d2 = g.d2y_ds2(s);
        double next = d2 != 0.0 ? s - fs / d2 : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - s) <= 1e-16 * std::max(1.0, std::abs(s))) {
          s = next;
          break;
        }
        s = next;
      }
      if (s > p[np - 1] && s < b) p[np++] = s;
    }
    if (i + 2 < nq && q[i + 1] > p[np - 1]) p[np++] = q[i + 1];
  }
  p[np++] = b;
  return np;
}

// A bound on y over the whole segment (s ∈ [0, s_end] ⊂ [0, 1]): |y(s) - c0| ≤ Σ_{i≥1} |c_i|,
// widened by 1e-12 of its size so that rounding in y(s) cannot reach past it. A segment whose
// bound cannot change a result is skipped without locating its extrema (exact: skipping it
// gives the same numbers).
struct Bound {
  double lo, hi;
};
Bound coarse_bound(const LoadSegment& g) {
  const double S = std::abs(g.c[1]) + std::abs(g.c[2]) + std::abs(g.c[3]) + std::abs(g.c[4]);
  const double slack = 1e-12 * (std::abs(g.c[0]) + S);
  return {g.c[0] - S - slack, g.c[0] + S + slack};
}

// The segment's parameter range inside [t_a, t_b]; false when they do not overlap.
bool clip(const LoadSegment& g, double t_a, double t_b, double& a, double& b) {
  if (!(g.h > 0)) return false;
  a = std::max(0.0, (t_a - g.t0) / g.h);
  b = std::min(g.s_end, (t_b - g.t0) / g.h);
  return a <= b;
}

}  // namespace

LoadRange load_range(const std::vector<LoadSegment>& segs, double t_a, double t_b) {
  LoadRange r;
  r.lo = INFINITY;
  r.hi = -INFINITY;
  // Segments are in time order: skip to the first that ends at or after t_a.
  auto it = std::lower_bound(segs.begin(), segs.end(), t_a,
                             [](const LoadSegment& g, double t) { return g.t1() < t; });
  std::array<double, 8> p{};
  for (; it != segs.end() && it->t0 <= t_b; ++it) {
    double a, b;
    if (!clip(*it, t_a, t_b, a, b)) continue;
    if (!r.empty) {
      const Bound bd = coarse_bound(*it);
      if (bd.lo >= r.lo && bd.hi <= r.hi) continue;  // inside the range so far
    }
    const int np = monotone_breaks(*it, a, b, p);
    for (int i = 0; i < np; ++i) {
      const double y = it->y(p[i]);
      r.lo = std::min(r.lo, y);
      r.hi = std::max(r.hi, y);
    }
    r.empty = false;
  }
  return r;
}

std::optional<double> load_at(const std::vector<LoadSegment>& segs, double t) {
  if (segs.empty()) return std::nullopt;
  auto it = std::lower_bound(segs.begin(), segs.end(), t,
                             [](const LoadSegment& g, double tt) { return g.t1() < tt; });
  if (it == segs.end()) --it;
  const double s = std::clamp((t - it->t0) / it->h, 0.0, it->s_end);
  return it->y(s);
}

std::optional<double> window_error(const std::vector<LoadSegment>& segs, double r, double t_a,
                                   double t_b) {
  const LoadRange lr = load_range(segs, t_a, t_b);
  if (lr.empty) return std::nullopt;
  return std::max(std::abs(r - lr.lo), std::abs(r - lr.hi));
}

std::optional<double> last_time_outside(const std::vector<LoadSegment>& segs, double c, double w) {
  std::array<double, 8> p{};
  for (auto it = segs.rbegin(); it != segs.rend(); ++it) {
    const LoadSegment& g = *it;
    const Bound bd = coarse_bound(g);
    if (bd.lo >= c - w && bd.hi <= c + w) continue;  // inside the band over the whole step
    const int np = monotone_breaks(g, 0.0, g.s_end, p);
    for (int i = np - 1; i >= 1; --i) {
      // Monotone piece [p[i-1], p[i]]: |y - c| is largest at one of its ends.
      const double e_lo = std::abs(g.y(p[i - 1]) - c), e_hi = std::abs(g.y(p[i]) - c);
      if (e_hi > w) {
        if (it == segs.rbegin() && i == np - 1) return std::nullopt;  // outside at the end
        return g.t0 + p[i] * g.h;
      }
      if (e_lo <= w) continue;
      double lo = p[i - 1], hi = p[i];  // outside at lo, inside at hi: one crossing
      for (int k = 0; k < 100 && hi - lo > 1e-15; ++k) {
        const double m = 0.5 * (lo + hi);
        if (std::abs(g.y(m) - c) > w)
          lo = m;
        else
          hi = m;
      }
      return g.t0 + lo * g.h;
    }
  }
  return 0.0;
}

}  // namespace gts
