// Controllers on the paper's plant: PD (25) ends in a limit cycle, the FL law does not;
// the Brandenburg observer (26) recovers the transmission torque in permanent contact.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>
#include <vector>

#include "analysis/metrics.hpp"
#include "support/paper_cases.hpp"

using namespace gts;

namespace {

// Cycles delimited by successive impacts of one kind (gap → left flank) after t0: their
// spacing, and per cycle the half peak-to-peak of y and of θ, from the recorded samples.
struct ImpactCycles {
  std::vector<double> period, amp_y, amp_theta;
};

ImpactCycles impact_cycles(const Trajectory& tr, double N0, double t0) {
  std::vector<double> t_imp;
  for (const ContactEvent& e : tr.events)
    if (e.t >= t0 && e.from == int(Contact::gap) && e.to == int(Contact::left))
      t_imp.push_back(e.t);
  ImpactCycles c;
  for (size_t k = 1; k < t_imp.size(); ++k) {
    double ylo = INFINITY, yhi = -INFINITY, tlo = INFINITY, thi = -INFINITY;
    for (size_t i = 0; i < tr.t.size(); ++i) {
      if (tr.t[i] < t_imp[k - 1] || tr.t[i] > t_imp[k]) continue;
      ylo = std::min(ylo, tr.x[i][0]);
      yhi = std::max(yhi, tr.x[i][0]);
      tlo = std::min(tlo, tr.theta(i, N0));
      thi = std::max(thi, tr.theta(i, N0));
    }
    c.period.push_back(t_imp[k] - t_imp[k - 1]);
    c.amp_y.push_back(0.5 * (yhi - ylo));
    c.amp_theta.push_back(0.5 * (thi - tlo));
  }
  return c;
}

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}
double rel_spread(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return (*hi - *lo) / mean(v);
}

}  // namespace

TEST_CASE("PD on the paper plant ends in a limit cycle (period and amplitude by two methods)",
          "[controllers][pd][limit_cycle]") {
  // problems/paper_pd_step.yaml: kp 0.5, kd 0.05, x0 = (2, 0.5, 10, 1), r = 2, 60 s.
  const SimulationProblem pb = test::paper_problem(ControllerType::pd, 20.0, 60.0);
  const SimulationResult res = simulate(pb);
  REQUIRE(res.stats.status == Status::ok);
  const Metrics m = compute_metrics(pb, res);
  const LimitCycle& lc = m.limit_cycle;

  // Second method: cycles between successive gap→left impacts on the same tail
  // (t ≥ 42 s), from a separate run sampled 10× finer at a tighter tolerance.
  SimulationProblem fine = pb;
  fine.integrator.output_dt = 1e-4;
  fine.integrator.rtol = 1e-11;
  fine.integrator.atol = 1e-13;
  const SimulationResult rf = simulate(fine);
  const ImpactCycles ic = impact_cycles(rf.traj, pb.plant.N0, 42.0);
  REQUIRE(ic.period.size() >= 3);
  const double T_imp = mean(ic.period), Ay = mean(ic.amp_y), Ath = mean(ic.amp_theta);
  INFO("metrics: detected " << lc.detected << ", period " << lc.period << " s, amplitude_y "
                            << lc.amplitude_y << " rad, amplitude_theta " << lc.amplitude_theta
                            << " rad, " << lc.cycles << " cycles");
  INFO("impacts: " << ic.period.size() << " cycles, period " << T_imp << " s (spread "
                   << rel_spread(ic.period) << "), amplitude_y " << Ay << " (spread "
                   << rel_spread(ic.amp_y) << "), amplitude_theta " << Ath);
  CHECK(lc.detected);
  CHECK(lc.cycles >= 3);
  // A periodic orbit: impact spacing and per-cycle amplitudes repeat.
  CHECK(rel_spread(ic.period) <= 1e-4);
  CHECK(rel_spread(ic.amp_y) <= 1e-2);
  // The two methods agree: zero crossings of y - mean vs impact spacing; tail-wide half
  // peak-to-peak vs per-cycle half peak-to-peak.
  CHECK(lc.period == Approx(T_imp).epsilon(1e-3));
  CHECK(lc.amplitude_y == Approx(Ay).epsilon(0.02));
  CHECK(lc.amplitude_theta == Approx(Ath).epsilon(0.02));
  // θ sweeps the whole gap and enters both flanks every cycle.
  CHECK(lc.amplitude_theta > 0.5 * (pb.plant.alpha_l + pb.plant.alpha_r));
  // The orbit is stable: after another 60 s the same period and amplitude.
  SimulationProblem longer = pb;
  longer.t_final = 120.0;
  const SimulationResult rl = simulate(longer);
  const ImpactCycles il = impact_cycles(rl.traj, pb.plant.N0, 100.0);
  REQUIRE(il.period.size() >= 3);
  INFO("100-120 s: period " << mean(il.period) << " s, amplitude_y " << mean(il.amp_y));
  CHECK(mean(il.period) == Approx(T_imp).epsilon(1e-4));
  CHECK(mean(il.amp_y) == Approx(Ay).epsilon(0.01));
}

TEST_CASE("FL (rho 20, poles -3) on the paper plant has no limit cycle",
          "[controllers][fl][limit_cycle]") {
  const SimulationProblem pb = test::paper_problem(ControllerType::fl, 20.0, 60.0);
  const SimulationResult res = simulate(pb);
  REQUIRE(res.stats.status == Status::ok);
  const Metrics m = compute_metrics(pb, res);
  long tail_impacts = 0;
  for (const ContactEvent& e : res.traj.events)
    if (e.t > 30.0) ++tail_impacts;
  INFO("FL: detected " << m.limit_cycle.detected << ", amplitude_y " << m.limit_cycle.amplitude_y
                       << ", amplitude_theta " << m.limit_cycle.amplitude_theta
                       << ", contact switches " << m.contact_switches << ", final error "
                       << m.final_error);
  CHECK_FALSE(m.limit_cycle.detected);
  CHECK(m.limit_cycle.amplitude_y <= 1e-6);  // PD's is ~4e-4 rad
  CHECK(tail_impacts == 0);
}

TEST_CASE("Brandenburg observer recovers the transmission torque in permanent contact",
          "[controllers][observer]") {
  // α_l = α_r = 0, k_l = k_r = k: Dead[θ] = kθ, a linear spring, always in contact.
  // PD + observer (26) on a ramp r = 2 + 0.1 t: in steady tracking ω_l = 0.1 rad/s and the
  // load equation gives N0 T = c_l ω_l, so T → c_l·0.1/N0 = 2.4e-3 N·m. The observer error
  // obeys J_m ë + c_m ė + k_o e = -(J_m T̈ + c_m Ṫ) (poles -5 ± 8.66i), so T̂ → T once Ṫ → 0.
  SimulationProblem pb = test::paper_problem(ControllerType::pd_observer, 20.0, 100.0);
  pb.plant.alpha_l = pb.plant.alpha_r = 0.0;
  pb.plant.k_l = pb.plant.k_r = 0.3;
  pb.reference.type = Reference::Type::ramp;
  pb.reference.offset = 2.0;
  pb.reference.slope = 0.1;
  pb.reference.time = 0.0;
  const SimulationResult res = simulate(pb);
  REQUIRE(res.stats.status == Status::ok);
  REQUIRE(res.traj.has_observer);
  const double T_ss = pb.plant.c_l * 0.1 / pb.plant.N0;
  auto err_at = [&](size_t i) { return res.traj.x[i][5] - 0.3 * res.traj.theta(i, pb.plant.N0); };
  double early = 0, late = 0;
  for (size_t i = 0; i < res.traj.t.size(); ++i) {
    if (res.traj.t[i] <= 10.0) early = std::max(early, std::abs(err_at(i)));
    if (res.traj.t[i] >= 90.0) late = std::max(late, std::abs(err_at(i)));
  }
  const size_t n = res.traj.t.size() - 1;
  const double T_hat = res.traj.x[n][5], T_true = 0.3 * res.traj.theta(n, pb.plant.N0);
  INFO("T_hat(100 s) = " << T_hat << ", T(100 s) = " << T_true << ", steady-state c_l·0.1/N0 = "
                         << T_ss << ", max|T_hat - T| on [0,10] s = " << early
                         << ", on [90,100] s = " << late);
  CHECK(T_true == Approx(T_ss).epsilon(1e-6));
  CHECK(T_hat == Approx(T_true).epsilon(1e-6));
  CHECK(late < 1e-6 * early);
}

TEST_CASE("Torque limit: the applied torque never exceeds it and the limit is active",
          "[controllers][saturation]") {
  // FL rho 20 from the paper's x0 peaks at |τ| ≈ 0.061 N·m; limit it to 0.02 N·m.
  SimulationProblem pb = test::paper_problem(ControllerType::fl, 20.0, 10.0);
  const SimulationResult free_run = simulate(pb);
  const Metrics mfree = compute_metrics(pb, free_run);
  pb.controller.torque_limit = 0.02;
  for (auto method : {IntegrationMethod::dopri5, IntegrationMethod::rk4}) {
    pb.method = method;
    const SimulationResult res = simulate(pb);
    REQUIRE(res.stats.status == Status::ok);
    const Metrics m = compute_metrics(pb, res);
    long at_limit = 0;
    for (double tau : res.traj.tau) {
      CHECK(std::abs(tau) <= 0.02);
      if (std::abs(tau) == 0.02) ++at_limit;
    }
    INFO("free torque peak " << mfree.torque_peak << " N·m; limited: peak " << m.torque_peak << ", "
                             << at_limit << " samples on the limit");
    CHECK(mfree.torque_peak > 0.05);
    CHECK(m.torque_peak == 0.02);
    CHECK(at_limit > 10);
  }
}
