// Equilibrium-set analysis of the FL law on the hard plant for a constant reference.
//
// Closed form used as the independent expectation. At rest in the gap (ω = 0, Dead = 0,
// τ = 0) with z from (15): z1 = y, z2 = 0, z3 = N0 T_s/J_l, z4 = -c_l z3/J_l, and the
// derived law τ = J_m/(N0ι)[J_l u + N0² ι z3 + c_l z4] + T_s = 0 with u = k1 (r - y)
// - k3 z3 - k4 z4 gives
//   e(θ) = r - y* = N0 T_s(θ)/(J_l k1) · [k3 - k4 c_l/J_l + c_l²/J_l² - ι(θ)(1/J_m + N0²/J_l)].
// Limits: ρ → 0: T_s → [k_r(θ-α_r) + k_l(θ+α_l)]/2, ι → (k_l+k_r)/2 (e linear in θ);
// ρ → ∞ at θ = -α_l: ρ T_s → -ln2, ι → k_l/2, so ρ·e(-α_l) → a constant.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "analysis/equilibrium.hpp"
#include "support/paper_cases.hpp"

using namespace gts;

namespace {

double bracket(const PlantParams& p, const Eigen::Vector4d& k, double io) {
  return k[2] - k[3] * p.c_l / p.J_l + p.c_l * p.c_l / (p.J_l * p.J_l) -
         io * (1.0 / p.J_m + p.N0 * p.N0 / p.J_l);
}

double e_closed_form(double theta, const PlantParams& p, const Eigen::Vector4d& k, double rho) {
  return p.N0 * dead_smooth(theta, p, rho) / (p.J_l * k[0]) * bracket(p, k, iota(theta, p, rho));
}

ControllerSpec fl_spec(double rho) {
  ControllerSpec c;
  c.type = ControllerType::fl;
  c.rho = rho;
  c.gains = place_poles(c.poles);
  return c;
}

}  // namespace

TEST_CASE("equilibrium_error equals the closed form e(theta) over the gap", "[equilibrium]") {
  for (const PlantParams& p : {test::paper_plant(), test::generic_plant()}) {
    for (double rho : {1e-3, 2.0, 20.0, 200.0, 2000.0, 2e4}) {
      const ControllerSpec c = fl_spec(rho);
      for (int i = 0; i <= 50; ++i) {
        const double th = -p.alpha_l + (p.alpha_l + p.alpha_r) * i / 50.0;
        const double e = equilibrium_error(th, 2.0, p, c);
        const double ef = e_closed_form(th, p, c.gains.k, rho);
        INFO("rho = " << rho << ", theta = " << th << ": e = " << e << ", closed form " << ef);
        CHECK(e == Approx(ef).epsilon(1e-8).margin(1e-15));
      }
    }
  }
}

TEST_CASE("FL on the paper plant comes to rest in the gap at the predicted steady-state error",
          "[equilibrium][fl]") {
  for (double rho : {2.0, 20.0, 200.0, 2000.0, 2e4}) {
    const SimulationProblem pb = test::paper_problem(ControllerType::fl, rho, 30.0);
    const SimulationResult res = simulate(pb);
    REQUIRE(res.stats.status == Status::ok);
    const size_t n = res.traj.t.size() - 1;
    const double th = res.traj.theta(n, pb.plant.N0);
    const double e_sim = res.traj.ref[n] - res.traj.x[n][0];
    const double e_eq = equilibrium_error(th, 2.0, pb.plant, pb.controller);
    INFO("rho = " << rho << ": theta(30 s) = " << th << ", error(30 s) = " << e_sim
                  << ", equilibrium_error(theta) = " << e_eq
                  << ", |diff| = " << std::abs(e_sim - e_eq) << ", speeds " << res.traj.x[n][1]
                  << ", " << res.traj.x[n][3]);
    CHECK(th >= -pb.plant.alpha_l - 1e-12);
    CHECK(th <= pb.plant.alpha_r + 1e-12);
    CHECK(std::abs(e_sim - e_eq) <= 1e-6);
    const EquilibriumSet es = equilibrium_set(2.0, pb.plant, pb.controller);
    CHECK(std::abs(e_sim) <= es.worst * (1 + 1e-9));
  }
}

TEST_CASE("Worst steady-state error: bounds every grid point and has the right limits in rho",
          "[equilibrium][rho]") {
  const PlantParams p = test::paper_plant();
  std::vector<double> rhos{1e-3, 2.0, 20.0, 200.0, 2000.0, 2e4, 5e4}, worst;
  for (double rho : rhos) {
    const ControllerSpec c = fl_spec(rho);
    const EquilibriumSet es = equilibrium_set(2.0, p, c);
    REQUIRE_FALSE(es.singular);
    double grid_max = 0;
    for (int i = 0; i <= 20000; ++i) {
      const double th = -p.alpha_l + (p.alpha_l + p.alpha_r) * i / 20000.0;
      grid_max = std::max(grid_max, std::abs(equilibrium_error(th, 2.0, p, c)));
    }
    for (double e : es.error) CHECK(es.worst >= std::abs(e));
    CHECK(es.worst >= grid_max * (1 - 1e-12));
    CHECK(es.worst <= grid_max * (1 + 1e-9));  // a refinement, not an overestimate
    INFO("rho = " << rho << ": worst = " << es.worst << " at theta = " << es.theta_worst);
    CHECK(std::abs(es.theta_worst + p.alpha_l) <= 1e-9);  // at the left break point here
    worst.push_back(es.worst);
  }
  // ρ → 0 limit: e linear in θ, worst at -α_l with T_s = -k_r(α_l+α_r)/2, ι = (k_l+k_r)/2.
  const Eigen::Vector4d k = fl_spec(1.0).gains.k;
  const double g = p.alpha_l + p.alpha_r;
  const double e0 = p.N0 * (-p.k_r * g / 2) / (p.J_l * k[0]) * bracket(p, k, 0.5 * (p.k_l + p.k_r));
  CHECK(worst[0] == Approx(std::abs(e0)).epsilon(1e-3));
  // ρ → ∞ limit: ρ·worst → (N0 ln2/(J_l k1))·|bracket(k_l/2)|.
  const double L = p.N0 * std::log(2.0) / (p.J_l * k[0]) * std::abs(bracket(p, k, 0.5 * p.k_l));
  INFO("worst steady-state error vs rho: 1e-3: "
       << worst[0] << ", 2: " << worst[1] << ", 20: " << worst[2] << ", 200: " << worst[3]
       << ", 2000: " << worst[4] << ", 2e4: " << worst[5] << ", 5e4: " << worst[6]
       << "; rho→0 limit " << std::abs(e0) << ", rho·worst limit " << L);
  CHECK(2e4 * worst[5] == Approx(L).epsilon(1e-3));
  CHECK(5e4 * worst[6] == Approx(L).epsilon(1e-3));
  // Larger ρ gives a smaller worst error once ρ k (α_l+α_r) ≳ 1 (ρ ≥ 2000 here: 1.2, 12, 30)...
  CHECK(worst[5] < worst[4]);
  CHECK(worst[6] < worst[5]);
  // ...but not before: for ρ k (α_l+α_r) ≪ 1 the worst error grows slowly with ρ, from
  // the ρ → 0 limit (Theorem 4's "y_ss → r" is only the ρ → ∞ end of the curve).
  CHECK(worst[1] < worst[2]);
  CHECK(worst[2] < worst[3]);
  CHECK(worst[3] < worst[4]);
  // For larger ρ the law is singular inside the gap (ι underflows) and the analysis says so.
  CHECK(equilibrium_set(2.0, p, fl_spec(1e6)).singular);
}
