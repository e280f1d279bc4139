#include "analysis/iota_range.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/deadzone.hpp"

namespace gts {

IotaRange iota_range(const PlantParams& p, double rho, const ThetaGridOptions& grid_opt) {
  IotaRange r;
  r.rho = rho;
  r.k_m = std::min(p.k_l, p.k_r);
  r.k_M = std::max(p.k_l, p.k_r);
  const ThetaGrid g = theta_grid(p, rho, grid_opt);
  // ι and λ are smooth on ℝ: search the three pieces as one sorted grid.
  std::vector<double> xs(g.left);
  xs.insert(xs.end(), g.gap.begin() + 1, g.gap.end());
  xs.insert(xs.end(), g.right.begin() + 1, g.right.end());
  const auto roots = sign_change_roots([&](double th) { return lambda(th, p, rho); }, xs);
  r.critical_points = int(roots.size());
  const double inf = std::numeric_limits<double>::infinity();
  // Limits: ι → k_l as θ → -∞ and ι → k_r as θ → +∞.
  r.inf = p.k_l;
  r.theta_inf = -inf;
  r.sup = p.k_l;
  r.theta_sup = -inf;
  if (p.k_r < r.inf) {
    r.inf = p.k_r;
    r.theta_inf = inf;
  }
  if (p.k_r > r.sup) {
    r.sup = p.k_r;
    r.theta_sup = inf;
  }
  for (double th : roots) {
    const double v = iota(th, p, rho);
    if (v < r.inf) {
      r.inf = v;
      r.theta_inf = th;
    }
    if (v > r.sup) {
      r.sup = v;
      r.theta_sup = th;
    }
  }
  return r;
}

}  // namespace gts
