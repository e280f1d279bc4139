// The simulation kernel: DOPRI5 order, accuracy and dense output on closed-form
// problems, event location at the deadzone break points, agreement with fine fixed-step
// RK4 on the hard-deadzone closed loop, and the failure statuses.
#include <Eigen/Core>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "sim/dopri5.hpp"
#include "sim/simulate.hpp"
#include "support/paper_cases.hpp"

using namespace gts;

namespace {

// ẍ + 2ζω ẋ + ω² x = 0 (ζ < 1), x = [position, velocity]; no events.
struct DampedOscillator {
  static constexpr int N = 2;
  static constexpr int kNumEvents = 0;
  using State = Eigen::Matrix<double, 2, 1>;
  double w = 2.0, zeta = 0.1;
  int initial_mode(const State&) const { return 0; }
  void rhs(double, const State& x, int, State& dx) const {
    dx[0] = x[1];
    dx[1] = -w * w * x[0] - 2 * zeta * w * x[1];
  }
  double event(int, const State&) const { return 1.0; }
  int event_side(int, int) const { return 1; }
  int mode_after(int, int m) const { return m; }
  double next_time_stop(double) const { return INFINITY; }
  void on_time_stop(double, const State&, int) {}
  Status failure() const { return Status::ok; }
  State exact(double t, const State& x0) const {
    const double wd = w * std::sqrt(1 - zeta * zeta), s = zeta * w;
    const double A = x0[0], B = (x0[1] + s * x0[0]) / wd;
    const double e = std::exp(-s * t), c = std::cos(wd * t), sn = std::sin(wd * t);
    State x;
    x[0] = e * (A * c + B * sn);
    x[1] = e * (-s * (A * c + B * sn) + (-A * wd * sn + B * wd * c));
    return x;
  }
};

// ẋ = x², x(0) = 1: x = 1/(1 - t) blows up at t = 1.
struct BlowUp {
  static constexpr int N = 1;
  static constexpr int kNumEvents = 0;
  using State = Eigen::Matrix<double, 1, 1>;
  int initial_mode(const State&) const { return 0; }
  void rhs(double, const State& x, int, State& dx) const { dx[0] = x[0] * x[0]; }
  double event(int, const State&) const { return 1.0; }
  int event_side(int, int) const { return 1; }
  int mode_after(int, int m) const { return m; }
  double next_time_stop(double) const { return INFINITY; }
  void on_time_stop(double, const State&, int) {}
  Status failure() const { return Status::ok; }
};

// ẋ = v, one event at x = 1 (crossing time 1/v), so steps grow without bound.
struct SlowRamp {
  static constexpr int N = 1;
  static constexpr int kNumEvents = 1;
  using State = Eigen::Matrix<double, 1, 1>;
  double v = 1e-3;
  int initial_mode(const State&) const { return 0; }
  void rhs(double, const State&, int, State& dx) const { dx[0] = v; }
  double event(int, const State& x) const { return x[0] - 1.0; }
  int event_side(int, int m) const { return m == 0 ? -1 : 1; }
  int mode_after(int, int m) const { return 1 - m; }
  double next_time_stop(double) const { return INFINITY; }
  void on_time_stop(double, const State&, int) {}
  Status failure() const { return Status::ok; }
};

template <class State>
struct Samples {
  std::vector<double> t;
  std::vector<State> x;
  void sample(double tt, const State& xx, int) {
    t.push_back(tt);
    x.push_back(xx);
  }
  void step(double, const State&, int) {}
  std::vector<double> event_t;
  void event(double tt, const State&, int, int, int) { event_t.push_back(tt); }
};

// Fixed step h with DOPRI5: the step is capped at h and the tolerances are made so loose
// that no step is rejected or shrunk.
IntegratorOptions fixed_step(double h) {
  IntegratorOptions o;
  o.h_init = h;
  o.h_max = h;
  o.rtol = 1e30;
  o.atol = 1e30;
  return o;
}

// Open-loop GTS plant (τ = 0) on the hard deadzone (2): load at rest, motor coasting.
SimulationProblem coasting_problem(double theta_l0, double theta0, double omega_m0,
                                   double t_final) {
  SimulationProblem pb;
  pb.plant = test::paper_plant();
  pb.plant_model = PlantModel{DeadzoneKind::hard, 20.0};
  pb.controller.type = ControllerType::open_loop;
  pb.reference.type = Reference::Type::step;
  pb.x0 = PlantState<double>(theta_l0, 0.0, pb.plant.N0 * theta_l0 + theta0, omega_m0);
  pb.t_final = t_final;
  pb.integrator.rtol = 1e-12;
  pb.integrator.atol = 1e-14;
  pb.integrator.output_dt = 1e-3;
  return pb;
}

// The affine linear dynamics of (14) with one piece of (2) frozen, as a 5×5 matrix acting
// on [x; 1]: D = k (θ - θ_b), θ = θ_m - N0 θ_l.
Eigen::Matrix<double, 5, 5> frozen_piece_matrix(const PlantParams& p, double k, double theta_b) {
  Eigen::Matrix<double, 5, 5> M = Eigen::Matrix<double, 5, 5>::Zero();
  M(0, 1) = 1;
  M(1, 0) = -p.N0 * k * p.N0 / p.J_l;
  M(1, 2) = p.N0 * k / p.J_l;
  M(1, 1) = -p.c_l / p.J_l;
  M(1, 4) = -p.N0 * k * theta_b / p.J_l;
  M(2, 3) = 1;
  M(3, 0) = k * p.N0 / p.J_m;
  M(3, 2) = -k / p.J_m;
  M(3, 3) = -p.c_m / p.J_m;
  M(3, 4) = k * theta_b / p.J_m;
  return M;
}

double max_abs_diff(const LoopState<double>& a, const LoopState<double>& b) {
  return (a - b).head<4>().cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("DOPRI5 converges with order 5 at fixed step", "[integrator][order]") {
  DampedOscillator sys;
  const DampedOscillator::State x0(1.0, 0.0);
  const double T = 10.0;
  std::vector<double> hs{0.1, 0.05, 0.025, 0.0125}, err;
  for (double h : hs) {
    Samples<DampedOscillator::State> obs;
    IntegratorOptions o = fixed_step(h);
    o.output_dt = T;  // only the end points
    const IntegratorStats st = integrate_dopri5(sys, 0.0, x0, T, o, obs);
    REQUIRE(st.status == Status::ok);
    CHECK(st.steps_rejected == 0);
    CHECK(std::abs(st.steps_accepted - std::lround(T / h)) <= 1);
    err.push_back((obs.x.back() - sys.exact(T, x0)).cwiseAbs().maxCoeff());
  }
  for (size_t i = 1; i < hs.size(); ++i) {
    const double order = std::log2(err[i - 1] / err[i]);
    INFO("h = " << hs[i - 1] << " → " << hs[i] << ": error " << err[i - 1] << " → " << err[i]
                << ", observed order " << order);
    CHECK(order > 4.8);
    CHECK(order < 5.3);
  }
}

TEST_CASE("DOPRI5 dense output converges with order >= 4 between steps", "[integrator][dense]") {
  DampedOscillator sys;
  const DampedOscillator::State x0(1.0, 0.0);
  const double T = 10.0;
  std::vector<double> hs{0.1, 0.05, 0.025}, err;
  for (double h : hs) {
    Samples<DampedOscillator::State> obs;
    IntegratorOptions o = fixed_step(h);
    o.output_dt = h * 0.3183;  // samples fall strictly inside the steps
    integrate_dopri5(sys, 0.0, x0, T, o, obs);
    double e = 0;
    for (size_t i = 0; i < obs.t.size(); ++i)
      e = std::max(e, (obs.x[i] - sys.exact(obs.t[i], x0)).cwiseAbs().maxCoeff());
    err.push_back(e);
  }
  for (size_t i = 1; i < hs.size(); ++i) {
    const double order = std::log2(err[i - 1] / err[i]);
    INFO("dense output: h = " << hs[i] << ", max error " << err[i] << ", observed order " << order);
    CHECK(order > 4.0);
  }
}

TEST_CASE("Adaptive DOPRI5 meets its tolerance on a closed-form problem, dense output included",
          "[integrator][accuracy]") {
  DampedOscillator sys;
  sys.w = 3.0;
  sys.zeta = 0.05;
  const DampedOscillator::State x0(0.7, -1.3);
  std::vector<double> errs;
  for (double tol : {1e-6, 1e-8, 1e-10, 1e-12}) {
    Samples<DampedOscillator::State> obs;
    IntegratorOptions o;
    o.rtol = tol;
    o.atol = tol;
    o.output_dt = 0.0137;
    const IntegratorStats st = integrate_dopri5(sys, 0.0, x0, 20.0, o, obs);
    REQUIRE(st.status == Status::ok);
    double e = 0;
    for (size_t i = 0; i < obs.t.size(); ++i)
      e = std::max(e, (obs.x[i] - sys.exact(obs.t[i], x0)).cwiseAbs().maxCoeff());
    INFO("tol = " << tol << ": max error over the dense samples = " << e << " ("
                  << st.steps_accepted << " steps)");
    // Global error of a tolerance-proportional method over ~10 oscillation periods: a
    // small multiple of the tolerance times the solution's scale (≈ 4 here).
    CHECK(e <= 100 * tol);
    CHECK(obs.t.back() == 20.0);
    errs.push_back(e);
  }
  CHECK(errs.front() / errs.back() > 1e4);  // 6 decades of tolerance → > 4 decades of error
}

TEST_CASE("Step-size underflow on a finite-time blow-up is a status, not a crash",
          "[integrator][status]") {
  BlowUp sys;
  Samples<BlowUp::State> obs;
  IntegratorOptions o;
  o.output_dt = 0.1;
  const IntegratorStats st = integrate_dopri5(sys, 0.0, BlowUp::State(1.0), 2.0, o, obs);
  INFO("status " << to_string(st.status) << " at t = " << st.t_end << ": " << st.message);
  CHECK(st.status != Status::ok);
  CHECK((st.status == Status::step_size_underflow || st.status == Status::non_finite_state ||
         st.status == Status::max_steps_exceeded));
  // The numerical solution blows up where the exact one does, up to the accumulated
  // relative error (~rtol): t_end ≈ 1.
  CHECK(st.t_end == Approx(1.0).margin(1e-6));
}

TEST_CASE("Coasting motor: free mass-damper in the gap and contact time to 1e-10 s",
          "[integrator][events]") {
  // In the gap D = 0: the load stays at rest and J_m ω̇_m = -c_m ω_m, so
  //   θ(t) = θ0 + ω_m0 (J_m/c_m)(1 - e^{-c_m t/J_m}),
  // and θ reaches the break point θ_b (α_r for ω_m0 > 0, -α_l for ω_m0 < 0) at
  //   t* = -(J_m/c_m) ln(1 - (θ_b - θ0) c_m/(J_m ω_m0))      (closed form, log1p).
  // After contact the piece is linear and the next switch (separation, θ back to the break
  // point) is the root of a matrix-exponential solution, found by bisection to 1e-15 s.
  const PlantParams p = test::paper_plant();
  const double tc = p.J_m / p.c_m;
  struct Case {
    double theta0, omega_m0, theta_b, k;
    int contact;
  };
  const Case cases[] = {{0.0, 0.05, p.alpha_r, p.k_r, int(Contact::right)},
                        {0.0, -0.08, -p.alpha_l, p.k_l, int(Contact::left)},
                        {-0.0017, 0.2, p.alpha_r, p.k_r, int(Contact::right)}};
  for (const Case& c : cases) {
    const SimulationProblem pb = coasting_problem(0.3, c.theta0, c.omega_m0, 3.0);
    const SimulationResult res = simulate(pb);
    REQUIRE(res.stats.status == Status::ok);
    REQUIRE(res.traj.events.size() >= 2);
    const double t_star = -tc * std::log1p(-(c.theta_b - c.theta0) / (tc * c.omega_m0));
    const ContactEvent& e1 = res.traj.events[0];
    INFO("omega_m0 = " << c.omega_m0 << ": t* = " << t_star << " s, located at " << e1.t
                       << " s, |error| = " << std::abs(e1.t - t_star) << " s");
    CHECK(e1.from == int(Contact::gap));
    CHECK(e1.to == c.contact);
    CHECK(std::abs(e1.t - t_star) <= 1e-10);
    // Impact speed = ω_m(t*) (load at rest).
    CHECK(e1.theta_dot == Approx(c.omega_m0 * std::exp(-t_star / tc)).epsilon(1e-9));
    // Dense output in the gap against the closed form of the mass-damper.
    double worst = 0;
    for (size_t i = 0; i < res.traj.t.size() && res.traj.t[i] < t_star; ++i) {
      const double t = res.traj.t[i];
      const double om = c.omega_m0 * std::exp(-t / tc);
      const double thm = pb.x0[2] + c.omega_m0 * tc * (-std::expm1(-t / tc));
      worst = std::max({worst, std::abs(res.traj.x[i][2] - thm), std::abs(res.traj.x[i][3] - om),
                        std::abs(res.traj.x[i][0] - pb.x0[0]), std::abs(res.traj.x[i][1])});
    }
    INFO("max |x - x_exact| in the gap = " << worst);
    CHECK(worst <= 1e-12);

    // Separation: the frozen piece from the exact contact state.
    Eigen::Matrix<double, 5, 1> xc;
    xc << pb.x0[0], 0.0, p.N0 * pb.x0[0] + c.theta_b, c.omega_m0 * std::exp(-t_star / tc), 1.0;
    const Eigen::Matrix<double, 5, 5> M = frozen_piece_matrix(p, c.k, c.theta_b);
    auto g = [&](double t) {
      const Eigen::Matrix<double, 5, 1> x = (M * (t - t_star)).exp() * xc;
      return (x[2] - p.N0 * x[0]) - c.theta_b;
    };
    const double side = c.contact == int(Contact::right) ? 1.0 : -1.0;
    double a = t_star + 1e-6, b = a;
    while (side * g(b) > 0 && b < 3.0) b += 1e-3;
    REQUIRE(b < 3.0);
    a = b - 1e-3;
    while (b - a > 1e-15) {
      const double m = 0.5 * (a + b);
      (side * g(m) > 0 ? a : b) = m;
    }
    const ContactEvent& e2 = res.traj.events[1];
    INFO("separation: exact " << b << " s, located at " << e2.t
                              << " s, |error| = " << std::abs(e2.t - b));
    CHECK(e2.from == c.contact);
    CHECK(e2.to == int(Contact::gap));
    CHECK(std::abs(e2.t - b) <= 1e-10);
  }
}

TEST_CASE("Adaptive DOPRI5 and fine fixed-step RK4 agree on the hard-deadzone closed loop",
          "[integrator][rk4]") {
  // Tolerance from error estimates of both methods (triangle inequality):
  //   |x_dp(1e-10) - x_rk4(h/2)| ≤ err_dp + err_rk4, with
  //   err_dp  ≈ |x_dp(1e-10) - x_dp(1e-12)|   (the tighter run is ~100× more accurate),
  //   err_rk4 ≤ |x_rk4(h) - x_rk4(h/2)|       (any convergent method: the finer run's error
  //                                             is below the difference once asymptotic).
  // in the sup norm over the output grid (pointwise the RK4 difference can pass through
  // zero while its error does not). The assertion allows a factor 2 on the sum, plus
  // 1e-12 for rounding.
  struct Case {
    const char* name;
    ControllerType type;
    double t_final, h;
  };
  const Case cases[] = {{"paper PD", ControllerType::pd, 60.0, 2e-4},
                        {"paper FL rho 20", ControllerType::fl, 10.0, 2e-4}};
  for (const Case& c : cases) {
    SimulationProblem pb = test::paper_problem(c.type, 20.0, c.t_final);
    pb.integrator.output_dt = 0.01;
    pb.integrator.rtol = 1e-10;
    pb.integrator.atol = 1e-12;
    const SimulationResult dp = simulate(pb);
    pb.integrator.rtol = 1e-12;
    pb.integrator.atol = 1e-14;
    const SimulationResult dp_fine = simulate(pb);
    pb.method = IntegrationMethod::rk4;
    pb.rk4_dt = c.h;
    const SimulationResult rk = simulate(pb);
    pb.rk4_dt = c.h / 2;
    const SimulationResult rk_fine = simulate(pb);
    REQUIRE(dp.stats.status == Status::ok);
    REQUIRE(rk_fine.stats.status == Status::ok);
    REQUIRE(dp.traj.t.size() == rk_fine.traj.t.size());
    double worst = 0, e_dp = 0, e_rk = 0;
    for (size_t i = 0; i < dp.traj.t.size(); ++i) {
      REQUIRE(dp.traj.t[i] == Approx(rk_fine.traj.t[i]).margin(1e-9));
      worst = std::max(worst, max_abs_diff(dp.traj.x[i], rk_fine.traj.x[i]));
      e_dp = std::max(e_dp, max_abs_diff(dp.traj.x[i], dp_fine.traj.x[i]));
      e_rk = std::max(e_rk, max_abs_diff(rk.traj.x[i], rk_fine.traj.x[i]));
    }
    INFO(c.name << ": max |x_dp - x_rk4| = " << worst << ", max err_dp = " << e_dp
                << ", max err_rk4 = " << e_rk << ", events dp/rk4 = " << dp.traj.events.size()
                << "/" << rk_fine.traj.events.size());
    CHECK(worst <= 2 * (e_dp + e_rk) + 1e-12);
    CHECK(e_rk <= 1e-6);  // the fine RK4 run is a meaningful reference
    CHECK(dp.traj.events.size() == rk_fine.traj.events.size());
  }
}

TEST_CASE("Step budget exhaustion gives Status::max_steps_exceeded", "[integrator][status]") {
  SimulationProblem pb = test::paper_problem(ControllerType::fl, 20.0, 10.0);
  pb.integrator.max_steps = 50;
  const SimulationResult res = simulate(pb);
  INFO(res.stats.message);
  CHECK(res.stats.status == Status::max_steps_exceeded);
  CHECK(res.stats.t_end < pb.t_final);
  CHECK_FALSE(res.stats.message.empty());
  CHECK(test::all_finite(res.traj));
}

TEST_CASE("rho = 1e8 on the paper FL case is controller_singular, never NaN",
          "[integrator][status]") {
  for (auto method : {IntegrationMethod::dopri5, IntegrationMethod::rk4}) {
    SimulationProblem pb = test::paper_problem(ControllerType::fl, 1e8, 10.0);
    pb.method = method;
    const SimulationResult res = simulate(pb);
    INFO("method " << int(method) << ": " << res.stats.message);
    CHECK(res.stats.status == Status::controller_singular);
    CHECK(res.stats.message.find("singular") != std::string::npos);
    CHECK(test::all_finite(res.traj));
    CHECK(res.stats.t_end < pb.t_final);
  }
}

TEST_CASE(
    "A law that becomes singular mid-run stops both integrators at the same time, "
    "with only valid samples recorded",
    "[integrator][status]") {
  // iota_min raised to 1.2·min(k_l,k_r) = 0.24: at θ(0) = 0, ι ≈ 0.249 (ρ = 20), and the
  // law turns "singular" once θ drifts left of the gap where ι → k_l = 0.2.
  // The time the trajectory reaches ι = 0.24, from a run with the default threshold
  // sampled every 1 µs: t_true ∈ (t_a, t_b].
  SimulationProblem pb = test::paper_problem(ControllerType::fl, 20.0, 0.05);
  pb.integrator.output_dt = 1e-6;
  const SimulationResult ref = simulate(pb);
  double t_a = -1, t_b = -1;
  for (size_t i = 1; i < ref.traj.t.size(); ++i)
    if (iota(ref.traj.theta(i, pb.plant.N0), pb.plant, 20.0) < 1.2 * pb.plant.k_l) {
      t_a = ref.traj.t[i - 1];
      t_b = ref.traj.t[i];
      break;
    }
  REQUIRE(t_a > 0);
  pb.t_final = 10.0;
  pb.controller.iota_min = 1.2;
  pb.integrator.output_dt = 1e-4;
  const test::BothIntegrators both = test::simulate_both(pb, 1e-4);
  const SimulationResult &dp = both.dopri5, &rk = both.rk4;
  REQUIRE(dp.stats.status == Status::controller_singular);
  REQUIRE(rk.stats.status == Status::controller_singular);
  INFO("singular at t = " << dp.stats.t_end << " (dopri5), " << rk.stats.t_end
                          << " (rk4); last rk4 sample at " << rk.traj.t.back());
  INFO("trajectory reaches iota = 0.24 in (" << t_a << ", " << t_b << "]");
  // DOPRI5 (stage failures reject and halve the step) stops where the trajectory does;
  // RK4 stops at the last step before it.
  CHECK(dp.stats.t_end >= t_a - 1e-9);
  CHECK(dp.stats.t_end <= t_b + 1e-9);
  CHECK(rk.stats.t_end >= t_a - 1e-4 - 1e-9);
  CHECK(rk.stats.t_end <= t_b + 1e-9);
  // Every recorded RK4 sample is a state reached with the valid law: it matches DOPRI5's
  // dense output on the common grid (RK4 error at h = 1e-4 is ~1e-9 here).
  const size_t n = std::min(dp.traj.t.size(), rk.traj.t.size());
  REQUIRE(n > 10);
  double worst = 0;
  for (size_t i = 0; i < n; ++i) worst = std::max(worst, max_abs_diff(dp.traj.x[i], rk.traj.x[i]));
  INFO("max |x_dp - x_rk4| over " << n << " common samples = " << worst);
  CHECK(worst <= 1e-7);
  CHECK(rk.traj.t.back() <= dp.stats.t_end + 1e-4);
}

TEST_CASE("Event location terminates and is exact to rounding when steps are very long",
          "[integrator][events]") {
  // With a linear solution the error estimate vanishes and h grows ×10 per step. Once
  // h·ulp(s) exceeds event_tol the bracket in s cannot shrink below event_tol/h; the
  // Illinois loop used to spin forever there (h ≳ 1e3 s with event_tol = 1e-13 s).
  for (double v : {1.0, 1e-3, 1e-6}) {
    SlowRamp sys;
    sys.v = v;
    Samples<SlowRamp::State> obs;
    IntegratorOptions o;
    o.output_dt = 1e12;
    const IntegratorStats st = integrate_dopri5(sys, 0.0, SlowRamp::State(0.0), 100.0 / v, o, obs);
    REQUIRE(st.status == Status::ok);
    REQUIRE(obs.event_t.size() == 1);
    INFO("v = " << v << ": event at " << obs.event_t[0] << " (exact " << 1 / v << "), "
                << st.steps_accepted << " steps");
    CHECK(obs.event_t[0] == Approx(1.0 / v).epsilon(1e-14));
  }
}
