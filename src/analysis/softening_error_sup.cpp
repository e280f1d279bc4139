#include "analysis/softening_error_sup.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/deadzone.hpp"

namespace gts {

namespace {
// ln(1 + e^x) for x ≤ 0 (the only arguments used on each piece), exact to rounding.
double sp_neg(double x) { return std::log1p(std::exp(x)); }
double sp(double x) { return x > 0 ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x)); }
double S(double x) { return detail::logistic(x); }
}  // namespace

double softening_error_stable(double theta, const PlantParams& p, double rho) {
  const double a = rho * p.k_r * (theta - p.alpha_r);
  const double b = -rho * p.k_l * (theta + p.alpha_l);
  if (theta >= p.alpha_r) return (sp_neg(b) - sp_neg(-a)) / rho;
  if (theta <= -p.alpha_l) return (sp_neg(-b) - sp_neg(a)) / rho;
  return (sp(b) - sp(a)) / rho;  // both arguments ≤ 0 inside the gap
}

double softening_error_slope(double theta, const PlantParams& p, double rho, int piece) {
  const double a = rho * p.k_r * (theta - p.alpha_r);
  const double b = -rho * p.k_l * (theta + p.alpha_l);
  if (piece > 0) return p.k_r * S(-a) - p.k_l * S(b);
  if (piece < 0) return p.k_l * S(-b) - p.k_r * S(a);
  return -(p.k_r * S(a) + p.k_l * S(b));
}

SofteningErrorSup softening_error_sup(const PlantParams& p, double rho,
                                      const ThetaGridOptions& grid_opt) {
  SofteningErrorSup r;
  r.rho = rho;
  r.ln2_over_rho = std::log(2.0) / rho;
  const ThetaGrid g = theta_grid(p, rho, grid_opt);
  r.search_distance = g.far_distance;
  r.tail_bound = std::exp(-rho * std::min(p.k_l, p.k_r) * g.far_distance) / rho;
  auto eta = [&](double th) { return softening_error_stable(th, p, rho); };
  r.eta_at_alpha_r = eta(p.alpha_r);
  r.eta_at_minus_alpha_l = eta(-p.alpha_l);

  // Candidates per piece: its ends (break points, searched ends) and the critical points
  // (η is strictly decreasing in the gap, so the gap has none).
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cand[3];
  cand[0] =
      sign_change_roots([&](double th) { return softening_error_slope(th, p, rho, -1); }, g.left);
  cand[2] =
      sign_change_roots([&](double th) { return softening_error_slope(th, p, rho, +1); }, g.right);
  r.critical_points = int(cand[0].size() + cand[2].size());
  cand[0].push_back(-p.alpha_l);
  cand[0].push_back(g.left.front());
  cand[1] = {-p.alpha_l, p.alpha_r};
  cand[2].push_back(p.alpha_r);
  cand[2].push_back(g.right.back());
  r.max_value = r.min_value = 0.0;  // the limits at ±∞: sup η ≥ 0 ≥ inf η
  r.theta_max = r.theta_min = inf;
  for (int k = 0; k < 3; ++k) {
    const bool outer = k != 1;
    r.piece_max[k] = outer ? 0.0 : -inf;
    r.piece_min[k] = outer ? 0.0 : inf;
    r.theta_piece_max[k] = r.theta_piece_min[k] = k == 0 ? -inf : inf;
    for (double th : cand[k]) {
      const double e = eta(th);
      if (e > r.piece_max[k]) {
        r.piece_max[k] = e;
        r.theta_piece_max[k] = th;
      }
      if (e < r.piece_min[k]) {
        r.piece_min[k] = e;
        r.theta_piece_min[k] = th;
      }
      if (e > r.max_value) {
        r.max_value = e;
        r.theta_max = th;
      }
      if (e < r.min_value) {
        r.min_value = e;
        r.theta_min = th;
      }
      if (std::abs(e) > r.sup_abs) {
        r.sup_abs = std::abs(e);
        r.theta_sup_abs = th;
      }
    }
  }
  return r;
}

PaperBound8 paper_bound_8(const PlantParams& p, double rho) {
  const double w = p.alpha_l + p.alpha_r;
  PaperBound8 b;
  const double Ll = std::log1p(std::exp(-rho * p.k_l * w)) - std::log(2.0);  // ln((1+e)/2)
  const double Lr = std::log1p(std::exp(-rho * p.k_r * w)) - std::log(2.0);
  b.lower_printed = -Ll / rho;
  b.upper_printed = Lr / rho;
  b.lower_repaired = Ll / rho;   // = -(1/ϱ) ln(2/(1+e^{-ϱ k_l w})) = η(α_r)
  b.upper_repaired = -Lr / rho;  // = (1/ϱ) ln(2/(1+e^{-ϱ k_r w})) = η(-α_l)
  return b;
}

}  // namespace gts
