// Per-edge response of a square-wave run, on a synthetic trajectory with a closed form:
// after each jump y approaches the new level as level - Δ·e^{-(t - t_e)/T}, so it enters the
// band b for good at t_e + T ln(|Δ|/b); no overshoot.
#include <catch2/catch.hpp>
#include <cmath>

#include "analysis/edge_response.hpp"

using namespace gts;

namespace {
// Appends one output sample with load angle y (other states zero).
void push_sample(Trajectory& tr, double t, double level, double y) {
  LoopState<double> x = LoopState<double>::Zero();
  x[0] = y;
  tr.t.push_back(t);
  tr.ref.push_back(level);
  tr.tau.push_back(0.0);
  tr.x.push_back(x);
}
}  // namespace

TEST_CASE("edge_responses: settle lag of exponential approach equals T ln(|Δ|/band)", "[metrics]") {
  Trajectory tr;
  const double T = 0.5, band = 0.02, dt = 1e-4, period = 20.0;
  double y = 2.0;
  for (int i = 0; i < int(40.0 / dt); ++i) {  // [0, 40): three jumps, at 10, 20, 30 s
    const double t = i * dt;
    const double level = std::fmod(t, period) < 10.0 ? 2.0 : -2.0;
    const double te = std::floor(t / 10.0) * 10.0;
    y = (t < 10.0) ? 2.0 : level - (level - (-level)) * std::exp(-(t - te) / T);
    push_sample(tr, t, level, y);
  }
  const auto er = edge_responses(tr, band);
  REQUIRE(er.size() == 3);
  const double expected = T * std::log(4.0 / band);
  for (const auto& e : er) {
    CHECK(std::abs(e.step) == Approx(4.0));
    CHECK(e.settle_lag == Approx(expected).margin(2 * dt));
    CHECK(e.overshoot == Approx(0.0).margin(1e-12));
  }
  CHECK(er[0].t_edge == Approx(10.0).margin(dt));
  CHECK(er[1].level == 2.0);
}

TEST_CASE("edge_responses: overshoot of a constructed bump and a run that never settles",
          "[metrics]") {
  Trajectory tr;
  const double dt = 1e-3;
  for (int i = 0; i <= 4000; ++i) {
    const double t = i * dt;
    const double level = t < 1.0 ? 0.0 : 1.0;
    // After the jump: y = 1 + 0.3 sin(π (t-1)) for t in [1, 2], then 1 + 0.5 (never settles
    // within band 0.1).
    double y = 0.0;
    if (t >= 1.0 && t <= 2.0) y = 1.0 + 0.3 * std::sin(M_PI * (t - 1.0));
    if (t > 2.0) y = 1.5;
    push_sample(tr, t, level, y);
  }
  const auto er = edge_responses(tr, 0.1);
  REQUIRE(er.size() == 1);
  CHECK(er[0].overshoot == Approx(0.5));
  CHECK(er[0].settle_lag == -1.0);
}
