#pragma once
// Per-edge response to a piecewise-constant reference (square wave): for every jump of r
// inside the run, the lag until y enters and stays in the band around the new level
// (until the next jump), and the overshoot beyond the new level.
#include <vector>

#include "sim/simulate.hpp"

namespace gts {

struct EdgeResponse {
  double t_edge = 0.0;       // time of the jump                                   [s]
  double level = 0.0;        // new reference level                              [rad]
  double step = 0.0;         // jump size (new - old)                            [rad]
  double settle_lag = -1.0;  // time from the jump until |y - level| ≤ band for good
                             // (until the next jump); -1 when never               [s]
  double overshoot = 0.0;    // max(0, sign(step)(y - level)) before the next jump [rad]
};

std::vector<EdgeResponse> edge_responses(const Trajectory& tr, double band);

}  // namespace gts
