#include "analysis/equilibrium.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gts {

double equilibrium_error(double theta, double r, const PlantParams& p, const ControllerSpec& c) {
  const ControllerParamsT<double> cp = controller_params<double>(c);
  // τ at rest with load angle y and relative displacement θ (observer at rest: T̂ = 0).
  auto tau_at = [&](double y) {
    LoopState<double> X;
    X << y, 0.0, theta + p.N0 * y, 0.0, 0.0, 0.0;
    bool singular = false;
    const double tau = controller_torque(X, r, p, c, cp, &singular);
    return singular ? std::numeric_limits<double>::quiet_NaN() : tau;
  };
  const double y0 = r, y1 = r + 1.0;
  const double t0 = tau_at(y0), t1 = tau_at(y1);
  if (!std::isfinite(t0) || !std::isfinite(t1) || t1 == t0)
    return std::numeric_limits<double>::quiet_NaN();
  const double y_star = y0 - t0 * (y1 - y0) / (t1 - t0);
  return r - y_star;
}

EquilibriumSet equilibrium_set(double r, const PlantParams& p, const ControllerSpec& c, int n) {
  return equilibrium_set(r, p, p, c, n);
}

EquilibriumSet equilibrium_set(double r, const PlantParams& p, const PlantParams& law_p,
                               const ControllerSpec& c, int n) {
  EquilibriumSet es;
  n = std::max(n, 3);
  const double a = -p.alpha_l, b = p.alpha_r;
  size_t best = 0;
  for (int i = 0; i < n; ++i) {
    const double th = a + (b - a) * double(i) / double(n - 1);
    const double e = equilibrium_error(th, r, law_p, c);
    if (!std::isfinite(e)) es.singular = true;
    es.theta.push_back(th);
    es.error.push_back(e);
    if (std::isfinite(e) && std::abs(e) > std::abs(es.error[best])) best = size_t(i);
  }
  if (es.singular) {
    es.worst = std::numeric_limits<double>::quiet_NaN();
    return es;
  }
  // Golden-section refinement of max |e| on the bracket around the best grid point.
  double lo = es.theta[best > 0 ? best - 1 : 0];
  double hi = es.theta[std::min(best + 1, size_t(n - 1))];
  auto g = [&](double th) { return std::abs(equilibrium_error(th, r, law_p, c)); };
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  double g1 = g(x1), g2 = g(x2);
  for (int it = 0; it < 80 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++it) {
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
  es.worst = std::abs(es.error[best]);
  es.theta_worst = es.theta[best];
  const double th_ref = 0.5 * (lo + hi);
  if (g(th_ref) > es.worst) {
    es.worst = g(th_ref);
    es.theta_worst = th_ref;
  }
  return es;
}

}  // namespace gts
