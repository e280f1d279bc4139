// The open-loop integrator of identification (identify/open_loop.hpp) on a stiff, realistic
// gear (J_m = 2e-4, J_l = 0.05, N0 = 10, k ≈ 300–400 N·m/rad, logged at 2 kHz): the
// documented sub-step rule ω_max·h ≤ 0.25 keeps RK4's error far below encoder noise, and
// RK4 converges at order 4 on the smooth model. The horizon is that of a multiple-shooting
// segment (tens of ms): over seconds the open-loop gear, with its free rigid-body mode and
// repeated impacts, amplifies any difference, which says nothing about the step.
#include <catch2/catch.hpp>
#include <cmath>

#include "identify/identify.hpp"
#include "identify/open_loop.hpp"
#include "support/stiff_gear.hpp"

using namespace gts;
using gts::test::max_theta_error;
using gts::test::stiff_gear;

namespace {

// A torque log at 2 kHz that pushes the gear back and forth through the gap.
ExperimentLog torque_log(double T, double rate) {
  ExperimentLog log;
  log.name = "stiff";
  for (int k = 0; k <= int(T * rate); ++k) {
    const double t = k / rate;
    log.t.push_back(t);
    log.tau.push_back(0.2 * std::sin(2 * M_PI * 3 * t) + 0.05 * std::sin(2 * M_PI * 41 * t));
    log.theta_m.push_back(0.0);
    log.theta_l.push_back(0.0);
  }
  return log;
}

}  // namespace

TEST_CASE("identify: RK4 sub-step rule on a stiff gear", "[identify]") {
  const PlantParams p = stiff_gear();
  const double rate = 2000.0, h = 1.0 / rate;
  const ExperimentLog log = torque_log(0.05, rate);
  const int n = rk4_substeps(std::max(p.k_l, p.k_r), p.J_m, p.J_l, p.N0, p.c_m, p.c_l, h);
  // ω_max = sqrt(400·(1/2e-4 + 100/0.05)) ≈ 1673 rad/s, + 50 + 4 1/s; h = 0.5 ms → 3.5 → 4.
  CHECK(n == 4);
  const PlantState<double> x0 = PlantState<double>::Zero();
  for (const PlantModel m :
       {PlantModel{DeadzoneKind::smooth, 20.0}, PlantModel{DeadzoneKind::hard, 0}}) {
    const auto ref = simulate_log(p, log, x0, InputHold::linear, 64 * n, m);
    const auto at_n = simulate_log(p, log, x0, InputHold::linear, n, m);
    const double e = max_theta_error(at_n, ref, p.N0);
    INFO((m.kind == DeadzoneKind::hard ? "hard" : "smooth")
         << ": max error at the rule's step " << e);
    // Below the encoder noise of the acceptance logs (3e-5 rad with quantisation), by far on
    // the smooth model; on the hard one RK4 loses order at each kink (error O(h²) there).
    CHECK(e < (m.kind == DeadzoneKind::hard ? 1e-5 : 1e-7));
  }
  {
    // Order 4 where the model is smooth on the step scale (ϱ = 2: corner 1.3e-3 rad wide):
    // halving the step divides the error by about 16.
    const PlantModel soft{DeadzoneKind::smooth, 2.0};
    const auto ref = simulate_log(p, log, x0, InputHold::linear, 64 * n, soft);
    const double e =
        max_theta_error(simulate_log(p, log, x0, InputHold::linear, n, soft), ref, p.N0);
    const double e2 =
        max_theta_error(simulate_log(p, log, x0, InputHold::linear, 2 * n, soft), ref, p.N0);
    INFO("soft: " << e << " → " << e2);
    CHECK(e / e2 > 12.0);
    CHECK(e / e2 < 20.0);
  }
  // One step per sample (ω h ≈ 0.84: inside RK4's stability interval |ωh| < 2.83, but
  // inaccurate): the error is then at the level of the encoder resolution.
  const PlantModel sm{DeadzoneKind::smooth, 20.0};
  const auto ref = simulate_log(p, log, x0, InputHold::linear, 64 * n, sm);
  const double e1 = max_theta_error(simulate_log(p, log, x0, InputHold::linear, 1, sm), ref, p.N0);
  const double en = max_theta_error(simulate_log(p, log, x0, InputHold::linear, n, sm), ref, p.N0);
  INFO("one step per sample: " << e1 << ", rule: " << en);
  CHECK(e1 > 50 * en);
}
