#include "analysis/edge_response.hpp"

#include <algorithm>
#include <cmath>

namespace gts {

std::vector<EdgeResponse> edge_responses(const Trajectory& tr, double band) {
  std::vector<EdgeResponse> out;
  const size_t n = tr.t.size();
  // Jumps: consecutive samples with different reference levels.
  std::vector<size_t> starts;
  for (size_t i = 1; i < n; ++i)
    if (tr.ref[i] != tr.ref[i - 1]) starts.push_back(i);
  for (size_t e = 0; e < starts.size(); ++e) {
    const size_t i0 = starts[e];
    const size_t i1 = e + 1 < starts.size() ? starts[e + 1] : n;  // exclusive
    EdgeResponse r;
    r.t_edge = tr.t[i0 - 1];
    r.level = tr.ref[i0];
    r.step = tr.ref[i0] - tr.ref[i0 - 1];
    const double sgn = r.step >= 0 ? 1.0 : -1.0;
    long last_out = -1;
    for (size_t i = i0; i < i1; ++i) {
      const double d = tr.x[i][0] - r.level;
      r.overshoot = std::max(r.overshoot, sgn * d);
      if (std::abs(d) > band) last_out = long(i);
    }
    if (last_out < 0)
      r.settle_lag = tr.t[i0] - r.t_edge;
    else if (size_t(last_out) + 1 < i1)
      r.settle_lag = tr.t[size_t(last_out) + 1] - r.t_edge;
    out.push_back(r);
  }
  return out;
}

}  // namespace gts
