#include "analysis/rest_stability.hpp"

#include <algorithm>
#include <limits>

#include "analysis/contact_stability.hpp"
#include "analysis/rest_analysis.hpp"

namespace gts {

std::optional<RestStability> rest_stability(const SimulationProblem& pb, int theta_grid,
                                            double contact_lo, double contact_hi) {
  if (!pb.controller.is_fl() || pb.reference.type != Reference::Type::step) return std::nullopt;
  RestStability rs;
  rs.contact_lo = contact_lo;
  rs.contact_hi = contact_hi;
  rs.rest_decay_rate = rs.contact_decay_rate = std::numeric_limits<double>::infinity();
  const PlantParams& law = law_params(pb);
  const ControllerParamsT<double> c = controller_params<double>(pb.controller);
  const double kmax = std::max(pb.plant.k_l, pb.plant.k_r);
  const double step = rest_theta_step(pb.plant, law, pb.controller.rho);
  const int n = std::max(2, theta_grid);
  for (int j = 0; j < n; ++j) {
    const RestPoint<double> rp =
        rest_point<double>(gap_point(pb.plant, j, n), pb.reference.value, pb.plant, law, pb.controller, c, step);
    if (rp.singular) {
      rs.singular = true;
      rs.rest_decay_rate = rs.contact_decay_rate = -std::numeric_limits<double>::infinity();
      break;
    }
    rs.rest_decay_rate = std::min(rs.rest_decay_rate, decay_rate(rp.d, rp.q));
    rs.contact_decay_rate = std::min(
        rs.contact_decay_rate,
        contact_decay_rate(contact_polynomial(rp, pb.plant), contact_lo * kmax, contact_hi * kmax));
  }
  return rs;
}

}  // namespace gts
