#include "analysis/rest_stability.hpp"

#include <algorithm>
#include <functional>
#include <limits>

#include "analysis/contact_stability.hpp"
#include "analysis/rest_analysis.hpp"

namespace gts {

namespace {

// Calls `visit` with the rest point at each of `theta_grid` points of the plant's gap (the law
// with the problem's law plant); false, after the visits so far, when one is singular.
bool for_each_rest_point(const SimulationProblem& pb, int theta_grid,
                         const std::function<void(const RestPoint<double>&)>& visit) {
  const PlantParams& law = law_params(pb);
  const ControllerParamsT<double> c = controller_params<double>(pb.controller);
  const double step = rest_theta_step(pb.plant, law, pb.controller.rho);
  const int n = std::max(2, theta_grid);
  for (int j = 0; j < n; ++j) {
    const RestPoint<double> rp = rest_point<double>(gap_point(pb.plant, j, n), pb.reference.value,
                                                    pb.plant, law, pb.controller, c, step);
    if (rp.singular) return false;
    visit(rp);
  }
  return true;
}

bool analysable(const SimulationProblem& pb) {
  return pb.controller.is_fl() && pb.reference.type == Reference::Type::step;
}

}  // namespace

std::optional<RestStability> rest_stability(const SimulationProblem& pb, int theta_grid,
                                            double contact_lo, double contact_hi) {
  if (!analysable(pb)) return std::nullopt;
  RestStability rs;
  rs.contact_lo = contact_lo;
  rs.contact_hi = contact_hi;
  rs.rest_decay_rate = rs.contact_decay_rate = std::numeric_limits<double>::infinity();
  const double kmax = std::max(pb.plant.k_l, pb.plant.k_r);
  rs.singular = !for_each_rest_point(pb, theta_grid, [&](const RestPoint<double>& rp) {
    rs.rest_decay_rate = std::min(rs.rest_decay_rate, decay_rate(rp.d, rp.q));
    rs.contact_decay_rate = std::min(
        rs.contact_decay_rate,
        contact_decay_rate(contact_polynomial(rp, pb.plant), contact_lo * kmax, contact_hi * kmax));
  });
  if (rs.singular)
    rs.rest_decay_rate = rs.contact_decay_rate = -std::numeric_limits<double>::infinity();
  return rs;
}

std::vector<double> contact_rate_profile(const SimulationProblem& pb,
                                         const std::vector<double>& fractions, int theta_grid) {
  if (!analysable(pb)) return {};
  std::vector<double> rate(fractions.size(), std::numeric_limits<double>::infinity());
  const double kmax = std::max(pb.plant.k_l, pb.plant.k_r);
  const bool ok = for_each_rest_point(pb, theta_grid, [&](const RestPoint<double>& rp) {
    const ContactPolynomial<double> P = contact_polynomial(rp, pb.plant);
    for (size_t i = 0; i < fractions.size(); ++i)
      rate[i] = std::min(rate[i], contact_decay_rate_at(P, fractions[i] * kmax));
  });
  if (!ok) std::fill(rate.begin(), rate.end(), -std::numeric_limits<double>::infinity());
  return rate;
}

}  // namespace gts
