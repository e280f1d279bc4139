// Reference signals r(t) and the integrator's time stops (reference edges, ZOH samples).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "model/errors.hpp"
#include "sim/closed_loop.hpp"
#include "sim/reference.hpp"
#include "sim/simulate.hpp"
#include "support/paper_cases.hpp"

using namespace gts;

TEST_CASE("Square wave: levels, left limits at the edges, next breakpoint", "[reference]") {
  Reference r;
  r.type = Reference::Type::square;
  r.amplitude = 2.0;
  r.offset = 0.5;
  r.period = 20.0;
  r.time = 0.0;
  CHECK(r(0.0) == 2.5);
  CHECK(r(9.999) == 2.5);
  CHECK(r(10.0) == -1.5);
  CHECK(r(19.0) == -1.5);
  CHECK(r(20.0) == 2.5);
  CHECK(r(35.0) == -1.5);
  CHECK(r.left_limit(10.0) == 2.5);  // r(10⁻)
  CHECK(r.left_limit(20.0) == -1.5);
  CHECK(r.left_limit(30.0) == 2.5);
  CHECK(r.left_limit(15.0) == r(15.0));
  CHECK(r.next_breakpoint(0.0) == 10.0);
  CHECK(r.next_breakpoint(10.0) == 20.0);
  CHECK(r.next_breakpoint(12.3) == 20.0);
  // Just before an edge the next breakpoint is that edge, however close: the integrator
  // may sit there after an event located just before the edge.
  for (double eps : {1e-6, 1e-9, 5e-12, 1e-13}) {
    INFO("t = 10 - " << eps);
    CHECK(r.next_breakpoint(10.0 - eps) == 10.0);
    CHECK(r.next_breakpoint(30.0 - eps) == 30.0);
  }
  CHECK(r.next_breakpoint(std::nextafter(10.0, 0.0)) == 10.0);
  CHECK_FALSE(r.constant_after(0.0));
}

TEST_CASE("Step, ramp, sine and piecewise-linear references", "[reference]") {
  Reference s;
  s.type = Reference::Type::step;
  s.initial = -1.0;
  s.value = 2.0;
  s.time = 1.5;
  CHECK(s(1.0) == -1.0);
  CHECK(s(1.5) == 2.0);
  CHECK(s.left_limit(1.5) == -1.0);
  CHECK(s.next_breakpoint(0.0) == 1.5);
  CHECK(std::isinf(s.next_breakpoint(1.5)));
  CHECK(s.constant_after(0.0));

  Reference ramp;
  ramp.type = Reference::Type::ramp;
  ramp.offset = 1.0;
  ramp.slope = 0.25;
  ramp.time = 2.0;
  CHECK(ramp(1.0) == 1.0);
  CHECK(ramp(6.0) == Approx(2.0).epsilon(1e-15));
  CHECK(ramp.next_breakpoint(0.0) == 2.0);
  CHECK(std::isinf(ramp.next_breakpoint(2.0)));

  Reference sine;
  sine.type = Reference::Type::sine;
  sine.amplitude = 0.7;
  sine.frequency = 0.5;
  sine.offset = 0.1;
  sine.phase = 0.3;
  CHECK(sine(1.25) == Approx(0.1 + 0.7 * std::sin(2 * M_PI * 0.5 * 1.25 + 0.3)).epsilon(1e-15));

  Reference pwl;
  pwl.type = Reference::Type::pwl;
  pwl.pwl_t = {0.0, 1.0, 3.0};
  pwl.pwl_r = {0.0, 2.0, 2.0};
  CHECK(pwl(-1.0) == 0.0);
  CHECK(pwl(0.25) == Approx(0.5).epsilon(1e-15));
  CHECK(pwl(2.0) == 2.0);
  CHECK(pwl(9.0) == 2.0);
  CHECK(pwl.next_breakpoint(0.5) == 1.0);
  CHECK(pwl.next_breakpoint(1.0) == 3.0);
  CHECK(std::isinf(pwl.next_breakpoint(3.0)));
  CHECK_FALSE(pwl.constant_after(0.0));
  CHECK(pwl.constant_after(1.0));
}

TEST_CASE("Reference validation throws InputError naming the key", "[reference][errors]") {
  Reference r;
  r.type = Reference::Type::square;
  r.period = 0.0;
  CHECK_THROWS_AS(r.validate("reference"), InputError);
  try {
    r.validate("reference");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("reference.period") != std::string::npos);
  }
  Reference n;
  n.value = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(n.validate("reference"), InputError);
  Reference p;
  p.type = Reference::Type::pwl;
  p.source = "ref.csv";
  p.pwl_t = {0.0, 1.0, 1.0};
  p.pwl_r = {0.0, 1.0, 2.0};
  try {
    p.validate("reference");
    FAIL("non-monotone time accepted");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("ref.csv: row 3") != std::string::npos);
  }
}

TEST_CASE("Sampled-data (ZOH) controller: time stops at every sample, DOPRI5 = RK4",
          "[reference][zoh]") {
  SimulationProblem pb = test::paper_problem(ControllerType::pd, 20.0, 5.0);
  pb.controller.sample_time = 1e-3;
  const ClosedLoop loop(pb.plant, pb.plant_model, pb.controller, pb.reference);
  CHECK(loop.next_time_stop(0.0) == Approx(1e-3).epsilon(1e-15));
  for (int k : {1, 5, 77, 1000, 4321}) {
    const double tk = k * 1e-3;
    INFO("sample " << k);
    CHECK(loop.next_time_stop(tk) == Approx((k + 1) * 1e-3).epsilon(1e-14));
    // Just before a sample instant the next stop is that instant, not the one after.
    CHECK(loop.next_time_stop(tk - 1e-13) == Approx(tk).epsilon(1e-14));
    CHECK(loop.next_time_stop(tk - 1e-13) > tk - 1e-13);
  }
  // Both integrators hold τ between samples; RK4 with h = Ts/10 is a fine reference.
  pb.integrator.output_dt = 1e-2;
  pb.integrator.rtol = 1e-11;
  pb.integrator.atol = 1e-13;
  const test::BothIntegrators both = test::simulate_both(pb, 1e-4);
  const SimulationResult &dp = both.dopri5, &rk = both.rk4;
  REQUIRE(dp.stats.status == Status::ok);
  REQUIRE(dp.traj.t.size() == rk.traj.t.size());
  double worst = 0;
  for (size_t i = 0; i < dp.traj.t.size(); ++i)
    worst = std::max(worst, (dp.traj.x[i] - rk.traj.x[i]).head<4>().cwiseAbs().maxCoeff());
  INFO("ZOH PD, Ts = 1 ms: max |x_dp - x_rk4| = " << worst << "; dopri steps "
                                                  << dp.stats.steps_accepted);
  CHECK(worst <= 1e-7);
  // ZOH is not the continuous law: the runs differ measurably.
  pb.controller.sample_time = 0.0;
  const SimulationResult cont = simulate(pb);
  double diff = 0;
  for (size_t i = 0; i < dp.traj.t.size(); ++i)
    diff = std::max(diff, (dp.traj.x[i] - cont.traj.x[i]).head<4>().cwiseAbs().maxCoeff());
  CHECK(diff > 100 * worst);
}
