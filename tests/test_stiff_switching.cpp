// The stiff path of the adaptive integrator (IntegratorOptions::stiff_switching, the default
// method `auto`): DOPRI5 switching to RODAS4 (sim/rodas4.hpp) while stiff. Closed forms for the
// accuracy of the steps, their dense output (the observers' polynomials) and events located
// in a stiff phase; on the closed loop, a tight explicit reference over 1000 s.
#include <Eigen/Core>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "sim/dopri5.hpp"
#include "sim/simulate.hpp"
#include "support/paper_cases.hpp"

using namespace gts;

namespace {

// x' = -L (x - g(t)) + g'(t), g(t) = 1 - t/10: x(t) = g(t) + (x0 - 1) e^{-L t}. Stiff once the
// transient has died (the solution is a straight line, the eigenvalue -L). A second component
// y' = -y/2 keeps a slow mode beside it. Event 0: x = 0.5, reached at t = 5 (to e^{-5L}).
struct StiffRamp {
  static constexpr int N = 2;
  static constexpr int kNumEvents = 1;
  using State = Eigen::Matrix<double, 2, 1>;
  double L = 1000.0;
  int initial_mode(const State&) const { return 0; }
  void rhs(double t, const State& x, int, State& dx) const {
    dx[0] = -L * (x[0] - (1.0 - t / 10.0)) - 0.1;
    dx[1] = -0.5 * x[1];
  }
  double event(int, const State& x) const { return x[0] - 0.5; }
  int event_side(int, int mode) const { return mode == 0 ? 1 : -1; }
  int mode_after(int, int mode) const { return 1 - mode; }
  double next_time_stop(double) const { return INFINITY; }
  void on_time_stop(double, const State&, int) {}
  Status failure() const { return Status::ok; }
  State exact(double t, const State& x0) const {
    return State(1.0 - t / 10.0 + (x0[0] - 1.0) * std::exp(-L * t), x0[1] * std::exp(-0.5 * t));
  }
};

// Records the step ends, the events and the dense output's error at each step's middle.
struct DenseCheck {
  DenseCheck(const StiffRamp& s, const StiffRamp::State& x) : sys(s), x0(x) {}
  const StiffRamp& sys;
  StiffRamp::State x0;
  std::vector<double> event_times;
  double worst_mid = 0.0, worst_end = 0.0;
  StiffRamp::State last = StiffRamp::State::Zero();
  void sample(double, const StiffRamp::State&, int) {}
  void step(double t, const StiffRamp::State& x, int) {
    worst_end = std::max(worst_end, (x - sys.exact(t, x0)).lpNorm<Eigen::Infinity>());
    last = x;
  }
  void event(double t, const StiffRamp::State&, int, int, int) { event_times.push_back(t); }
  void dense(const Dopri5Dense<StiffRamp::State>& d, double s_end) {
    StiffRamp::State m;
    d.eval(0.5 * s_end, m);
    const double tm = d.t0 + 0.5 * s_end * d.h;
    if (tm > 0.02)  // past the initial layer, where only the slow solution is followed
      worst_mid = std::max(worst_mid, (m - sys.exact(tm, x0)).lpNorm<Eigen::Infinity>());
  }
};

IntegratorStats run_ramp(bool switching, DenseCheck& obs, double t_final = 10.0) {
  StiffRamp sys;
  IntegratorOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-10;
  o.output_dt = t_final;
  o.stiff_switching = switching;
  return integrate_dopri5(sys, 0.0, obs.x0, t_final, o, obs);
}

}  // namespace

TEST_CASE("Stiff switching: a stiff linear ramp to its closed form in far fewer steps",
          "[integrator][stiff]") {
  StiffRamp sys;
  const StiffRamp::State x0(2.0, 1.0);
  DenseCheck a{sys, x0}, b{sys, x0};
  const IntegratorStats st = run_ramp(true, a);
  const IntegratorStats ex = run_ramp(false, b);
  REQUIRE(st.status == Status::ok);
  REQUIRE(ex.status == Status::ok);
  INFO("auto: " << st.steps_accepted << " steps (" << st.steps_stiff
                << " stiff), explicit: " << ex.steps_accepted);
  CHECK(st.switches >= 1);
  CHECK(st.steps_stiff > 0);
  // The explicit method is held at h ≈ 3.3/L over the 10 s: about 3000 steps.
  CHECK(ex.steps_accepted > 2500);
  CHECK(st.steps_accepted * 10 < ex.steps_accepted);
  // Accuracy of the steps and of the dense output against the closed form: the local
  // tolerance is 1e-8 relative; the global error stays within a small multiple of it.
  CHECK(a.worst_end < 1e-7);
  CHECK(a.worst_mid < 1e-7);
  // The event x = 0.5 at t = 5, located on RODAS4's dense output in the stiff phase, to the
  // width the tolerance leaves in time: rtol·|x| / |x'| = 1e-8 · 0.5 / 0.1 = 5e-8 s.
  REQUIRE(a.event_times.size() == 1);
  CHECK(std::abs(a.event_times[0] - 5.0) < 5e-8);
  REQUIRE(b.event_times.size() == 1);
  CHECK(std::abs(b.event_times[0] - 5.0) < 5e-8);
}

TEST_CASE("Stiff switching: the 10 s paper step never switches and is bit-identical to dopri5",
          "[integrator][stiff]") {
  SimulationProblem pb = test::paper_problem(ControllerType::fl, 20.0, 10.0);
  pb.integrator.stiff_switching = true;
  const SimulationResult a = simulate(pb);
  pb.integrator.stiff_switching = false;
  const SimulationResult b = simulate(pb);
  REQUIRE(a.stats.status == Status::ok);
  CHECK(a.stats.switches == 0);
  CHECK(a.stats.steps_accepted == b.stats.steps_accepted);
  CHECK(a.traj.x.size() == b.traj.x.size());
  CHECK(a.traj.x.back() == b.traj.x.back());
  CHECK(a.traj.tau == b.traj.tau);
  CHECK(a.traj.torque_peak_all_steps == b.traj.torque_peak_all_steps);
}

TEST_CASE("Stiff switching: 1000 s of the paper loop at rest, against a tight reference",
          "[integrator][stiff][slow]") {
  for (ControllerType law : {ControllerType::fl, ControllerType::fl_printed}) {
    INFO((law == ControllerType::fl ? "derived law" : "printed law (17)"));
    SimulationProblem pb = test::paper_problem(ControllerType::fl, 20.0, 10.0);
    pb.controller.type = law;
    pb.t_final = 1000.0;
    pb.integrator.output_dt = 1.0;
    SimulationProblem ref = pb;
    ref.integrator.stiff_switching = false;
    ref.integrator.rtol = 1e-13;
    ref.integrator.atol = 1e-15;
    SimulationProblem explicit_only = pb;
    explicit_only.integrator.stiff_switching = false;
    const SimulationResult r = simulate(ref), a = simulate(pb), e = simulate(explicit_only);
    REQUIRE(r.stats.status == Status::ok);
    REQUIRE(a.stats.status == Status::ok);
    REQUIRE(e.stats.status == Status::ok);
    const double err_auto = (a.traj.x.back() - r.traj.x.back()).lpNorm<Eigen::Infinity>();
    const double err_explicit = (e.traj.x.back() - r.traj.x.back()).lpNorm<Eigen::Infinity>();
    INFO("auto: " << a.stats.steps_accepted << " steps, " << a.stats.rhs_evals << " rhs, error "
                  << err_auto << "; explicit: " << e.stats.steps_accepted << " steps, "
                  << e.stats.rhs_evals << " rhs, error " << err_explicit);
    CHECK(a.stats.steps_stiff > 0);
    // Equal accuracy or better, for a fifth of the work or less.
    CHECK(err_auto <= 2.0 * err_explicit + 1e-12);
    CHECK(err_auto < 1e-9);
    CHECK(5 * a.stats.rhs_evals < e.stats.rhs_evals);
    // The contact events of the reference, no more: L-stable steps at rest do not ring
    // across a flank (the explicit method at its stability bound does, under the printed law).
    CHECK(a.stats.events == r.stats.events);
    // Samples on the whole output grid, the last at t_final.
    CHECK(a.traj.t.size() == r.traj.t.size());
    CHECK(a.traj.t.back() == 1000.0);
  }
}
