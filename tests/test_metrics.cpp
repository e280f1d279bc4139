// Metrics on synthetic trajectories with known values: overshoot, rise and settling time of
// a second-order step response, IAE of a first-order response, contact switches and
// impact speeds of a constructed event list, limit-cycle detection.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "analysis/metrics.hpp"
#include "support/paper_cases.hpp"

using namespace gts;

namespace {

constexpr double kPi = 3.14159265358979323846;

SimulationProblem step_problem(double r) {
  SimulationProblem pb;
  pb.controller.type = ControllerType::pd;  // equilibrium analysis of PD: e ≡ 0
  pb.reference.type = Reference::Type::step;
  pb.reference.value = r;
  pb.reference.time = 0.0;
  return pb;
}

// Samples y(t) on [0, T] every dt into a trajectory (θ_m = N0 y + θ(t)).
SimulationResult synthetic(const std::function<double(double)>& y, double r, double T, double dt,
                           double N0 = 5.0, const std::function<double(double)>& theta = nullptr) {
  SimulationResult res;
  const long n = std::lround(T / dt);
  for (long i = 0; i <= n; ++i) {
    const double t = i * dt;
    LoopState<double> X = LoopState<double>::Zero();
    X[0] = y(t);
    X[2] = N0 * X[0] + (theta ? theta(t) : 0.0);
    res.traj.t.push_back(t);
    res.traj.ref.push_back(r);
    res.traj.tau.push_back(0.3 * std::sin(t));
    res.traj.x.push_back(X);
  }
  res.stats.t_end = T;
  return res;
}

// First t in [a, b] with f(t) = 0, f(a) < 0 < f(b) (bisection to 1e-14).
double bisect(const std::function<double(double)>& f, double a, double b) {
  while (b - a > 1e-14) {
    const double m = 0.5 * (a + b);
    (f(m) < 0 ? a : b) = m;
  }
  return 0.5 * (a + b);
}

}  // namespace

TEST_CASE("Overshoot, rise and settling time of a second-order step response", "[metrics]") {
  // y = 1 - e^{-ζωt}(cos ω_d t + ζ/√(1-ζ²) sin ω_d t): peak at π/ω_d, overshoot
  // 100·exp(-ζπ/√(1-ζ²)) %. Rise (10→90 %) and settling (last exit from |y-1| ≤ 0.02)
  // from the closed form by bisection.
  const double zeta = 0.3, w = 2.0, wd = w * std::sqrt(1 - zeta * zeta);
  auto y = [&](double t) {
    return 1.0 - std::exp(-zeta * w * t) *
                     (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
  };
  const double T = 20.0, dt = 1e-3;
  const SimulationProblem pb = step_problem(1.0);
  const SimulationResult res = synthetic(y, 1.0, T, dt);
  const Metrics m = compute_metrics(pb, res);

  const double os = 100.0 * std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta));
  const double tp = kPi / wd;
  const double t10 = bisect([&](double t) { return y(t) - 0.1; }, 0.0, tp);
  const double t90 = bisect([&](double t) { return y(t) - 0.9; }, 0.0, tp);
  // Settling: scan back from T for the last time |y - 1| > 0.02, then bisect the exit.
  double ts_hi = T;
  while (std::abs(y(ts_hi) - 1.0) <= 0.02) ts_hi -= 1e-4;
  const double ts =
      bisect([&](double t) { return 0.02 - std::abs(y(t) - 1.0); }, ts_hi, ts_hi + 1e-4);
  REQUIRE(m.overshoot);
  REQUIRE(m.rise_time);
  REQUIRE(m.settling_time);
  INFO("overshoot " << *m.overshoot << " % (exact " << os << "), rise " << *m.rise_time
                    << " s (exact " << t90 - t10 << "), settling " << *m.settling_time
                    << " s (exact " << ts << ")");
  CHECK(*m.overshoot == Approx(os).epsilon(1e-5));
  CHECK(*m.rise_time == Approx(t90 - t10).margin(1e-6));
  CHECK(*m.settling_time == Approx(ts).margin(1e-6));
  CHECK(m.peak_deviation == Approx(1.0).epsilon(1e-12));  // |y(0) - r| = 1
  CHECK(m.final_error == Approx(1.0 - y(T)).margin(1e-15));
  CHECK(m.torque_peak == Approx(0.3).epsilon(1e-6));  // max |0.3 sin t| on [0, 20]
  REQUIRE(m.steady_state_error_worst);
  CHECK(*m.steady_state_error_worst == Approx(0.0).margin(1e-12));  // PD: e ≡ 0 at rest
}

TEST_CASE("Step metrics for a downward step and for the paper's step that starts at y = r",
          "[metrics]") {
  // Mirror image: y from 3 down to 1 with the same shape: same overshoot and rise time.
  const double zeta = 0.5, w = 1.5, wd = w * std::sqrt(1 - zeta * zeta);
  auto s = [&](double t) {
    return 1.0 - std::exp(-zeta * w * t) *
                     (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
  };
  const Metrics m = compute_metrics(
      step_problem(1.0), synthetic([&](double t) { return 3.0 - 2.0 * s(t); }, 1.0, 20.0, 1e-3));
  REQUIRE(m.overshoot);
  CHECK(*m.overshoot ==
        Approx(100.0 * std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta))).epsilon(1e-5));
  // y(0) = r: overshoot and rise time undefined (the paper's Section IV step).
  const Metrics m0 = compute_metrics(
      step_problem(2.0),
      synthetic([](double t) { return 2.0 + 0.01 * std::exp(-t) * std::sin(5 * t); }, 2.0, 10.0,
                1e-3));
  CHECK_FALSE(m0.overshoot);
  CHECK_FALSE(m0.rise_time);
  REQUIRE(m0.settling_time);
  CHECK(*m0.settling_time == 0.0);  // never outside the 0.02 rad band
  // Still outside the band at t_final: settling time undefined.
  const Metrics m1 = compute_metrics(
      step_problem(1.0),
      synthetic([](double t) { return 1.0 - std::exp(-t / 50.0); }, 1.0, 10.0, 1e-3));
  CHECK_FALSE(m1.settling_time);
}

TEST_CASE("IAE of a first-order response against its closed form", "[metrics]") {
  // y = 1 - e^{-t/τ}: IAE = ∫_0^T e^{-t/τ} dt = τ(1 - e^{-T/τ}); trapezoid error
  // ≈ dt²/12 · (1/τ)(1 - e^{-T/τ}) ≈ 2e-8 here. No overshoot; settling τ ln(1/0.02).
  const double tau = 0.5, T = 8.0, dt = 1e-3;
  const SimulationResult res =
      synthetic([&](double t) { return 1.0 - std::exp(-t / tau); }, 1.0, T, dt);
  const Metrics m = compute_metrics(step_problem(1.0), res);
  const double iae = tau * (1 - std::exp(-T / tau));
  INFO("IAE " << m.iae << " (exact " << iae << ")");
  CHECK(m.iae == Approx(iae).margin(1e-7));
  REQUIRE(m.overshoot);
  CHECK(*m.overshoot == 0.0);
  REQUIRE(m.settling_time);
  CHECK(*m.settling_time == Approx(tau * std::log(1 / 0.02)).margin(1e-6));
  REQUIRE(m.rise_time);
  CHECK(*m.rise_time == Approx(tau * std::log(9.0)).margin(1e-6));  // ln(0.9/0.1)·τ
}

TEST_CASE("Contact switches and impact speeds from a constructed event list", "[metrics]") {
  SimulationResult res = synthetic([](double) { return 1.0; }, 1.0, 1.0, 1e-2);
  const int L = int(Contact::left), G = int(Contact::gap), R = int(Contact::right);
  res.traj.events = {
      {0.10, G, R, 0.40},   // impact on the right flank
      {0.20, R, G, -0.90},  // separation (not an impact; faster on purpose)
      {0.30, G, L, -0.55},  // impact on the left flank
      {0.40, L, G, 1.70},   // separation
      {0.50, G, R, 0.25},   // impact
      {0.60, R, G, -2.00},  // separation
      // Grazing of the break point by a state resting on it (numerical, not impacts):
      {0.70, G, R, -8.6e-13},  // wrong direction
      {0.71, R, G, -8.5e-13},
      {0.80, G, R, 4e-15},  // right direction, below impact_speed_tol
      {0.90, G, L, 0.9},    // wrong direction (would be the largest speed)
  };
  const Metrics m = compute_metrics(step_problem(1.0), res);
  CHECK(m.contact_switches == 3);
  CHECK(m.impact_speed_max == Approx(0.55).epsilon(1e-15));
  MetricsOptions loose;
  loose.impact_speed_tol = 0.0;
  CHECK(compute_metrics(step_problem(1.0), res, loose).contact_switches == 4);  // + the 4e-15 one
  res.traj.events.clear();
  CHECK(compute_metrics(step_problem(1.0), res).contact_switches == 0);
  CHECK(compute_metrics(step_problem(1.0), res).impact_speed_max == 0.0);
}

TEST_CASE("Limit-cycle detection on synthetic oscillations", "[metrics][limit_cycle]") {
  const double P = 2.5, A = 3e-4, B = 2e-3;
  // Sustained: y = 2 + A sin(2πt/P), θ = B cos(2πt/P).
  const SimulationResult sus =
      synthetic([&](double t) { return 2.0 + A * std::sin(2 * kPi * t / P); }, 2.0, 60.0, 1e-3, 5.0,
                [&](double t) { return B * std::cos(2 * kPi * t / P); });
  const LimitCycle lc = detect_limit_cycle(sus.traj, 5.0, 0.3, 1e-6);
  INFO("sustained: period " << lc.period << ", amplitude_y " << lc.amplitude_y
                            << ", amplitude_theta " << lc.amplitude_theta << ", cycles "
                            << lc.cycles);
  CHECK(lc.detected);
  CHECK(lc.period == Approx(P).epsilon(1e-6));
  CHECK(lc.amplitude_y == Approx(A).epsilon(1e-6));
  CHECK(lc.amplitude_theta == Approx(B).epsilon(1e-6));
  CHECK(lc.cycles == 7);  // tail [42, 60] s: upward crossings at 42.5, 45, ..., 60 → 7 periods
  // Decaying (time constant 5 s: amplitude halves in 3.5 s, < one tail): not a limit cycle.
  const SimulationResult dec =
      synthetic([&](double t) { return 2.0 + A * std::exp(-t / 5.0) * std::sin(2 * kPi * t / P); },
                2.0, 60.0, 1e-3);
  CHECK_FALSE(detect_limit_cycle(dec.traj, 5.0, 0.3, 1e-9).detected);
  // Below the amplitude tolerance: not detected.
  CHECK_FALSE(detect_limit_cycle(sus.traj, 5.0, 0.3, 1e-3).detected);
}

TEST_CASE("Contact switches on simulated runs: real impacts counted, grazing of a rest point not",
          "[metrics][impacts]") {
  // FL, rho = 2000: two real impacts (left flank at 1.2 ms, right flank at 1.357 s); then the
  // state comes to rest on θ = α_r and the event locator registers several grazing
  // crossings with |θ̇| ~ 1e-12 rad/s (how many depends on rounding), mostly with θ̇
  // pointing away from the flank.
  const SimulationProblem fl = test::paper_problem(ControllerType::fl, 2000.0, 30.0);
  const SimulationResult rf = simulate(fl);
  const Metrics mf = compute_metrics(fl, rf);
  long gap_to_flank = 0, fast = 0;
  for (const ContactEvent& e : rf.traj.events) {
    if (e.from == int(Contact::gap) && e.to != int(Contact::gap)) ++gap_to_flank;
    if (e.from == int(Contact::gap) && e.to != int(Contact::gap) && std::abs(e.theta_dot) > 1e-3)
      ++fast;
  }
  INFO("FL rho 2000: " << rf.traj.events.size() << " events, " << gap_to_flank << " gap→flank, "
                       << fast << " with |theta_dot| > 1e-3; contact_switches = "
                       << mf.contact_switches << ", impact_speed_max = " << mf.impact_speed_max);
  CHECK(mf.contact_switches == fast);
  CHECK(mf.contact_switches == 2);
  // Whether the rest point is grazed at all depends on rounding; the exclusion rule itself
  // is asserted on a constructed event list above.
  if (gap_to_flank == mf.contact_switches) WARN("no grazing crossings in this build's run");
  // PD limit cycle: every gap→flank transition is a real impact (|θ̇| ≥ 2e-3 rad/s).
  const SimulationProblem pd = test::paper_problem(ControllerType::pd, 20.0, 60.0);
  const SimulationResult rp = simulate(pd);
  long pd_impacts = 0;
  double pd_speed = 0;
  for (const ContactEvent& e : rp.traj.events)
    if (e.from == int(Contact::gap) && e.to != int(Contact::gap)) {
      ++pd_impacts;
      pd_speed = std::max(pd_speed, std::abs(e.theta_dot));
    }
  const Metrics mp = compute_metrics(pd, rp);
  INFO("PD: contact_switches = " << mp.contact_switches
                                 << ", impact_speed_max = " << mp.impact_speed_max);
  CHECK(mp.contact_switches == pd_impacts);
  CHECK(mp.impact_speed_max == pd_speed);
}
