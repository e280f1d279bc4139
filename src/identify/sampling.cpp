#include "identify/sampling.hpp"

#include <algorithm>
#include <cmath>

namespace gts {

SamplingStats sampling_stats(const std::vector<double>& t, double gap_factor,
                             std::size_t max_listed) {
  SamplingStats s;
  s.samples = t.size();
  s.gap_factor = gap_factor;
  if (t.size() < 2) return s;
  std::vector<double> dt(t.size() - 1);
  for (std::size_t k = 0; k + 1 < t.size(); ++k) dt[k] = t[k + 1] - t[k];
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
  s.median_dt = sorted[sorted.size() / 2];
  const auto [lo, hi] = std::minmax_element(dt.begin(), dt.end());
  s.min_dt = *lo;
  s.max_dt = *hi;
  double ss = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < dt.size(); ++k) {
    if (dt[k] > gap_factor * s.median_dt) {
      ++s.gaps;
      s.gap_time += dt[k];
      if (s.gap_list.size() < max_listed) s.gap_list.push_back({k + 1, t[k], dt[k]});
      continue;
    }
    const double e = (dt[k] - s.median_dt) / s.median_dt;
    ss += e * e;
    ++n;
  }
  s.jitter_percent = n > 0 ? 100.0 * std::sqrt(ss / double(n)) : 0.0;
  return s;
}

}  // namespace gts
