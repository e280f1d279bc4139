// The recorded torque of sampled (zero-order-hold) controllers and at reference edges:
// both integrators record τ right-continuous (sim/simulate.hpp): at a sampling instant
// t_k, τ(t_k) = law(x(t_k)), the torque held on [t_k, t_{k+1}); between samples the held
// value; the last row (t_final) what is in force up to the end. A `gts simulate --log` of a sampled
// loop is then reproduced by identification's open-loop plant with `input_hold: zoh`
// (identify/open_loop.hpp).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "analysis/metrics.hpp"
#include "control/fl_law.hpp"
#include "identify/open_loop.hpp"
#include "io/csv.hpp"
#include "sim/simulate.hpp"
#include "support/cli_run.hpp"
#include "support/paper_cases.hpp"

using namespace gts;

namespace {

// The law written out here, outside the simulation: PD (25) with the derivative on the
// measurement, or the derived FL law (17)/(21) on the plant the problem gives it.
double law_at(const SimulationProblem& pb, const LoopState<double>& X, double r) {
  const ControllerSpec& c = pb.controller;
  if (c.type == ControllerType::pd) return c.kp * (r - X[0]) - c.kd * X[1];
  bool singular = false;
  const PlantState<double> x = X.head<4>();
  const double tau = fl_torque(x, r, law_params(pb), c.rho, c.gains.k, c.gains.k_g,
                               FlVariant::derived, c.iota_min, &singular);
  REQUIRE_FALSE(singular);
  return tau;
}

bool on_sample(double t, double Ts) { return std::abs(t - Ts * std::round(t / Ts)) <= 1e-9 * Ts; }

SimulationProblem sampled_problem(ControllerType type, double output_dt, IntegrationMethod m) {
  SimulationProblem pb = test::paper_problem(type, 20.0, 4.0);
  pb.controller.sample_time = 0.01;
  pb.integrator.output_dt = output_dt;
  pb.integrator.rtol = 1e-11;
  pb.integrator.atol = 1e-13;
  pb.method = m;
  pb.rk4_dt = 1e-4;
  return pb;
}

const char* name_of(IntegrationMethod m) { return m == IntegrationMethod::rk4 ? "rk4" : "dopri5"; }

}  // namespace

TEST_CASE(
    "Sampled controllers: tau(t_k) is the law at x(t_k), held until t_{k+1}, "
    "for both integrators",
    "[sim][zoh][tau]") {
  for (ControllerType type : {ControllerType::fl, ControllerType::pd}) {
    for (double output_dt : {0.01, 0.005}) {
      SimulationResult runs[2];
      int r = 0;
      for (IntegrationMethod m : {IntegrationMethod::dopri5, IntegrationMethod::rk4}) {
        const SimulationProblem pb = sampled_problem(type, output_dt, m);
        const SimulationResult res = simulate(pb);
        INFO(to_string(type) << ", output_dt " << output_dt << ", " << name_of(m));
        REQUIRE(res.stats.status == Status::ok);
        const Trajectory& tr = res.traj;
        REQUIRE(tr.t.size() == size_t(std::llround(pb.t_final / output_dt)) + 1);
        double worst = 0.0, held = 0.0, peak = 0.0;
        long n_samples = 0, n_between = 0;
        for (size_t k = 0; k < tr.t.size(); ++k) {
          double expected;
          // t_final = 4 s is a sampling instant too, but nothing is applied after it: the
          // last row holds the torque of [t_final - Ts, t_final).
          const bool last = k + 1 == tr.t.size();
          if (on_sample(tr.t[k], pb.controller.sample_time) && !last) {
            expected = law_at(pb, tr.x[k], pb.reference(tr.t[k]));
            held = expected;
            peak = std::max(peak, std::abs(expected));
            ++n_samples;
          } else {
            expected = held;  // the value taken at the last sampling instant
            ++n_between;
          }
          worst = std::max(worst,
                           std::abs(tr.tau[k] - expected) / std::max(std::abs(expected), 1e-300));
        }
        INFO("samples " << n_samples << ", between " << n_between << ", worst rel " << worst);
        CHECK(n_samples == 400);
        CHECK(n_between == (output_dt < 0.01 ? 401 : 1));
        CHECK(worst <= 1e-12);
        // torque_peak: the same values (every held value lies on this output grid).
        const Metrics mt = compute_metrics(pb, res);
        CHECK(mt.torque_peak == Approx(peak).epsilon(1e-14));
        runs[r++] = res;
      }
      // The two integrators' torque columns agree (up to their state errors, amplified by
      // the law's gain).
      const Trajectory &dp = runs[0].traj, &rk = runs[1].traj;
      REQUIRE(dp.t.size() == rk.t.size());
      double dtau = 0.0, tau_max = 0.0;
      for (size_t k = 0; k < dp.t.size(); ++k) {
        dtau = std::max(dtau, std::abs(dp.tau[k] - rk.tau[k]));
        tau_max = std::max(tau_max, std::abs(dp.tau[k]));
      }
      INFO(to_string(type) << ", output_dt " << output_dt << ": max |tau_dp - tau_rk4| = " << dtau
                           << " of max |tau| = " << tau_max);
      CHECK(dtau <= 1e-7 * tau_max);
    }
  }
}

TEST_CASE(
    "Reference edges: ref and tau are recorded with the new level r(t_e), "
    "both integrators",
    "[sim][tau][reference]") {
  // Square wave of period 2 s: edges at 1, 2, 3 s lie on the 1 ms output grid.
  for (ControllerType type : {ControllerType::fl, ControllerType::pd}) {
    SimulationProblem pb = test::paper_problem(type, 20.0, 3.5);
    pb.reference.type = Reference::Type::square;
    pb.reference.amplitude = 0.5;
    pb.reference.offset = 2.0;
    pb.reference.period = 2.0;
    pb.reference.time = 0.0;
    pb.integrator.rtol = 1e-11;
    pb.integrator.atol = 1e-13;
    const test::BothIntegrators both = test::simulate_both(pb, 1e-4);
    const SimulationResult &dp = both.dopri5, &rk = both.rk4;
    REQUIRE(dp.stats.status == Status::ok);
    REQUIRE(rk.stats.status == Status::ok);
    REQUIRE(dp.traj.t.size() == rk.traj.t.size());
    int edges = 0;
    for (size_t k = 1; k < dp.traj.t.size(); ++k) {
      const double t = dp.traj.t[k];
      if (std::abs(t - std::round(t)) > 1e-9 || t < 0.5) continue;
      ++edges;
      INFO(to_string(type) << ": edge at t = " << t);
      const double r_new = pb.reference(t);
      REQUIRE(r_new != pb.reference.left_limit(t));
      CHECK(dp.traj.ref[k] == r_new);
      CHECK(rk.traj.ref[k] == r_new);
      const double law_dp = law_at(pb, dp.traj.x[k], r_new);
      CHECK(std::abs(dp.traj.tau[k] - law_dp) <= 1e-12 * std::abs(law_dp));
      // RK4 agrees with the adaptive run at the edge (a left-limit recording would differ
      // by the law's jump k_g·Δr·J_m·J_l/(N0·ι) for FL, kp·Δr for PD).
      const double jump = std::abs(law_dp - law_at(pb, dp.traj.x[k], pb.reference.left_limit(t)));
      CHECK(std::abs(rk.traj.tau[k] - dp.traj.tau[k]) <= 1e-6 * jump);
    }
    CHECK(edges == 3);
    // iae is a trapezoid that takes r(t_i⁻) at each interval's end: edges on the grid cost
    // no O(Δr·dt) error, so the 1 ms and 0.1 ms grids agree far below Δr·dt/2 = 5e-4 per edge.
    {
      SimulationProblem fine = pb;
      fine.integrator.output_dt = 1e-4;
      const double iae_1ms = compute_metrics(pb, dp).iae;
      const double iae_fine = compute_metrics(fine, simulate(fine)).iae;
      INFO("iae: 1 ms grid " << iae_1ms << ", 0.1 ms grid " << iae_fine << ", diff "
                             << iae_1ms - iae_fine);
      CHECK(std::abs(iae_1ms - iae_fine) <= 1e-5);
    }
    // A run that ends on an edge: the last row is r(t_final⁻) and its torque (nothing is
    // applied after t_final), for both integrators.
    pb.t_final = 3.0;
    const test::BothIntegrators end = test::simulate_both(pb, 1e-4);
    for (const SimulationResult* res : {&end.dopri5, &end.rk4}) {
      REQUIRE(res->stats.status == Status::ok);
      const Trajectory& tr = res->traj;
      REQUIRE(tr.t.back() == Approx(3.0).epsilon(1e-14));
      const double r_end = pb.reference.left_limit(3.0);
      REQUIRE(r_end != pb.reference(3.0));
      CHECK(tr.ref.back() == r_end);
      const double law_end = law_at(pb, tr.x.back(), r_end);
      CHECK(std::abs(tr.tau.back() - law_end) <= 1e-12 * std::abs(law_end));
    }
  }
}

TEST_CASE(
    "A gts simulate --log of a sampled PD loop is reproduced by identify's zoh "
    "open-loop plant",
    "[sim][zoh][tau][cli]") {
  test::ScratchDir s("zoh_log");
  // Noise-free, unquantised sensor; sampled PD at 10 ms; tight integrator tolerances.
  s.write("pd.yaml",
          test::plant_block_yaml(test::paper_plant()) +
              "initial_state: {theta_l: 2.0, omega_l: 0.5, theta_m: 10.0, omega_m: 1.0}\n"
              "reference: {type: square, offset: 2.0, amplitude: 0.3, period: 2.0}\n"
              "controller: {type: pd, kp: 0.5, kd: 0.05, sample_time: 0.01}\n"
              "simulation: {t_final: 4, rtol: 1.0e-11, atol: 1.0e-13, output_dt: 0.001}\n");
  const PlantParams p = test::paper_plant();
  const PlantModel hard{DeadzoneKind::hard, 20.0};
  for (const char* rate : {"100", "1000"}) {
    const std::string log = std::string("log_") + rate + ".csv";
    const test::CliRun run =
        test::run_cli("simulate pd.yaml --no-plots --out out_" + std::string(rate) +
                          " --set sensor.rate=" + rate + " --log " + log,
                      s);
    INFO(run.err);
    REQUIRE(run.rc == 0);
    const SensorLog L = read_log((s.dir / log).string());
    REQUIRE(L.has_omega_m());
    REQUIRE(L.size() == size_t(4 * std::stoi(rate)) + 1);
    // Each log interval from the logged state: zoh (the held command τ_k on [t_k, t_k+1))
    // reproduces the next logged state; linear interpolation does not.
    double err_zoh = 0.0, err_linear = 0.0;
    for (size_t k = 0; k + 1 < L.size(); ++k) {
      const double h = L.t[k + 1] - L.t[k];
      const int n_sub = int(std::lround(h / 2e-5));  // RK4 sub-steps of 20 µs
      PlantState<double> xz(L.theta_l[k], L.omega_l[k], L.theta_m[k], L.omega_m[k]);
      PlantState<double> xl = xz;
      advance_interval(xz, p, hard, torque_piece(L.t, L.tau, k, InputHold::zoh), h, n_sub);
      advance_interval(xl, p, hard, torque_piece(L.t, L.tau, k, InputHold::linear), h, n_sub);
      err_zoh = std::max(
          {err_zoh, std::abs(xz[2] - L.theta_m[k + 1]), std::abs(xz[0] - L.theta_l[k + 1])});
      err_linear = std::max(
          {err_linear, std::abs(xl[2] - L.theta_m[k + 1]), std::abs(xl[0] - L.theta_l[k + 1])});
    }
    INFO("log at " << rate << " Hz: max one-interval error zoh " << err_zoh << " rad, linear "
                   << err_linear << " rad");
    CHECK(err_zoh <= 1e-9);
    CHECK(err_linear >= 1e3 * err_zoh);
  }
}
