#pragma once
// The sampling of a log: its intervals t_{k+1} − t_k, their jitter and its gaps (dropped
// samples). The fit integrates on the timestamps as they are (open_loop.hpp: each interval
// with its own h; the RK4 sub-steps of a segment from its longest interval), so an irregular
// log is not resampled; these statistics say how irregular it was (report.json, terminal).
#include <cstddef>
#include <vector>

namespace gts {

struct SamplingGap {
  std::size_t row = 0;  // the sample after the gap (0-based: t[row] − t[row−1] is the gap)
  double t = 0;         // t[row − 1], the gap's start [s]
  double dt = 0;        // its length [s]
};

struct SamplingStats {
  std::size_t samples = 0;
  double median_dt = 0, min_dt = 0, max_dt = 0;  // [s]
  // RMS of (dt − median)/median over the intervals that are not gaps [%].
  double jitter_percent = 0;
  double gap_factor = 1.5;            // an interval longer than gap_factor · median is a gap
  std::size_t gaps = 0;               // how many
  double gap_time = 0;                // their total length [s]
  std::vector<SamplingGap> gap_list;  // the first max_listed of them
  bool regular() const { return gaps == 0 && jitter_percent < 1.0; }
};

// Statistics of `t` (strictly increasing, ≥ 2 samples).
SamplingStats sampling_stats(const std::vector<double>& t, double gap_factor = 1.5,
                             std::size_t max_listed = 20);

}  // namespace gts
