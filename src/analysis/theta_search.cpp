#include "analysis/theta_search.hpp"

#include <algorithm>
#include <cmath>

namespace gts {

namespace {

// Offsets 0 = d_0 < d_1 < … from one end: spacing h0 up to 8ℓ, then growing geometrically.
std::vector<double> graded_offsets(double span, double h0, double ell, long max_points) {
  std::vector<double> d{0.0};
  const double grow = 1.0 / (8.0 * ell);
  double x = 0.0;
  while (long(d.size()) < max_points) {
    x += h0 * std::max(1.0, x * grow);
    if (x >= span) break;
    d.push_back(x);
  }
  return d;
}

}  // namespace

std::vector<double> graded_points(double x0, double x1, double h0, double ell, long max_points,
                                  int min_inner) {
  std::vector<double> pts;
  if (!(x1 > x0)) return {x0};
  const double mid = 0.5 * (x0 + x1);
  const double half = mid - x0;
  const std::vector<double> d = graded_offsets(half, h0, ell, max_points / 2);
  pts.reserve(2 * d.size() + 2 + size_t(min_inner));
  for (double di : d) pts.push_back(x0 + di);
  pts.push_back(mid);
  for (auto it = d.rbegin(); it != d.rend(); ++it) pts.push_back(x1 - *it);
  // Guarantee a minimum resolution on tiny intervals.
  if (long(pts.size()) < min_inner + 2) {
    pts.clear();
    for (int i = 0; i <= min_inner + 1; ++i)
      pts.push_back(x0 + (x1 - x0) * double(i) / double(min_inner + 1));
  }
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  pts.front() = x0;
  pts.back() = x1;
  return pts;
}

ThetaGrid theta_grid(const PlantParams& p, double rho, const ThetaGridOptions& o) {
  const double kM = std::max(p.k_l, p.k_r), km = std::min(p.k_l, p.k_r);
  const double ell = 1.0 / (rho * kM);
  const double h0 = ell / double(o.per_scale);
  ThetaGrid g;
  g.far_distance = o.reach / (rho * km);
  const double L = g.far_distance;
  // Outer pieces: graded from the break point outwards only (the far end is artificial).
  const std::vector<double> d = graded_offsets(L, h0, ell, o.max_points);
  g.right.reserve(d.size() + 1);
  for (double di : d) g.right.push_back(p.alpha_r + di);
  g.right.push_back(p.alpha_r + L);
  g.left.reserve(d.size() + 1);
  g.left.push_back(-p.alpha_l - L);
  for (auto it = d.rbegin(); it != d.rend(); ++it) g.left.push_back(-p.alpha_l - *it);
  g.gap = graded_points(-p.alpha_l, p.alpha_r, h0, ell, o.max_points);
  return g;
}

std::vector<double> sign_change_roots(const std::function<double(double)>& f,
                                      const std::vector<double>& xs) {
  std::vector<double> roots;
  if (xs.empty()) return roots;
  double xa = xs[0], fa = f(xa);
  if (fa == 0.0) roots.push_back(xa);
  for (size_t i = 1; i < xs.size(); ++i) {
    const double xb = xs[i], fb = f(xb);
    if (fb == 0.0) {
      roots.push_back(xb);
    } else if (fa != 0.0 && std::signbit(fa) != std::signbit(fb)) {
      double lo = xa, hi = xb, flo = fa;
      for (int it = 0; it < 200; ++it) {
        const double m = 0.5 * (lo + hi);
        if (m <= lo || m >= hi) break;
        const double fm = f(m);
        if (fm == 0.0) {
          lo = hi = m;
          break;
        }
        if (std::signbit(fm) == std::signbit(flo)) {
          lo = m;
          flo = fm;
        } else {
          hi = m;
        }
      }
      roots.push_back(0.5 * (lo + hi));
    }
    xa = xb;
    fa = fb;
  }
  return roots;
}

ThetaExtremum max_abs_on_points(const std::function<double(double)>& f,
                                const std::vector<double>& xs) {
  ThetaExtremum best;
  const size_t n = xs.size();
  if (n == 0) return best;
  std::vector<double> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = f(xs[i]);
  auto consider = [&](double th, double val) {
    if (std::abs(val) > std::abs(best.value) || (best.value == 0.0 && best.theta == 0.0)) {
      best.theta = th;
      best.value = val;
    }
  };
  best.theta = xs[0];
  best.value = v[0];
  for (size_t i = 0; i < n; ++i) consider(xs[i], v[i]);
  // Local maxima of |f| on the grid, largest first; refine the 24 largest.
  std::vector<size_t> peaks;
  for (size_t i = 0; i < n; ++i) {
    const double a = std::abs(v[i]);
    const double l = i > 0 ? std::abs(v[i - 1]) : -1.0;
    const double r = i + 1 < n ? std::abs(v[i + 1]) : -1.0;
    if (a > 0.0 && a >= l && a >= r && (a > l || a > r)) peaks.push_back(i);
  }
  std::sort(peaks.begin(), peaks.end(),
            [&](size_t a, size_t b) { return std::abs(v[a]) > std::abs(v[b]); });
  if (peaks.size() > 24) peaks.resize(24);
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  auto g = [&](double x) { return std::abs(f(x)); };
  for (size_t i : peaks) {
    double lo = xs[i > 0 ? i - 1 : 0], hi = xs[std::min(i + 1, n - 1)];
    if (!(hi > lo)) continue;
    double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
    double g1 = g(x1), g2 = g(x2);
    for (int it = 0; it < 200; ++it) {
      if (!(x1 > lo && x2 < hi && x1 < x2)) break;
      if (g1 >= g2) {
        hi = x2;
        x2 = x1;
        g2 = g1;
        x1 = hi - phi * (hi - lo);
        g1 = g(x1);
      } else {
        lo = x1;
        x1 = x2;
        g1 = g2;
        x2 = lo + phi * (hi - lo);
        g2 = g(x2);
      }
    }
    const double xm = 0.5 * (lo + hi);
    consider(xm, f(xm));
    consider(x1, f(x1));
    consider(x2, f(x2));
  }
  return best;
}

ThetaExtremum max_abs_on_grid(const std::function<double(double)>& f, const ThetaGrid& g) {
  ThetaExtremum best = max_abs_on_points(f, g.gap);
  for (const auto* piece : {&g.left, &g.right}) {
    const ThetaExtremum e = max_abs_on_points(f, *piece);
    if (std::abs(e.value) > std::abs(best.value)) best = e;
  }
  return best;
}

}  // namespace gts
