// The modelling error σ of (18) (analysis/modelling_error.hpp): the toolkit's derived σ(θ)
// against ż − (A z + b u) measured along hard-plant trajectories with ż from automatic
// differentiation of the coordinate map (15) (independent of the analytic Jacobian), and
// the paper's printed σ, which does not match when N0 ≠ 1.
#include <ceres/jet.h>

#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "analysis/modelling_error.hpp"
#include "control/fl_law.hpp"
#include "control/pole_placement.hpp"
#include "sim/simulate.hpp"
#include "support/paper_cases.hpp"

using namespace gts;

namespace {

using Jet1 = ceres::Jet<double, 1>;
using Jet4 = ceres::Jet<double, 4>;

// ż = d/dε z(x + ε ẋ) at ε = 0: one forward-mode derivative through fl_coordinates.
Eigen::Vector4d zdot_ad(const PlantState<double>& x, const PlantState<double>& xd,
                        const PlantParams& p, double rho) {
  PlantState<Jet1> xj;
  for (int i = 0; i < 4; ++i) {
    xj[i] = Jet1(x[i]);
    xj[i].v[0] = xd[i];
  }
  const FlCoordinates<Jet1> c = fl_coordinates(xj, p, rho);
  return {c.z[0].v[0], c.z[1].v[0], c.z[2].v[0], c.z[3].v[0]};
}

SimulationProblem hard_problem(const PlantParams& p, double rho, ControllerType type) {
  SimulationProblem pb;
  pb.plant = p;
  pb.plant_model = PlantModel{DeadzoneKind::hard, rho};
  pb.controller.type = type;
  pb.controller.rho = rho;
  pb.controller.poles = {std::complex<double>(-2, 1), std::complex<double>(-2, -1), -3.0, -4.0};
  pb.controller.gains = place_poles(pb.controller.poles);
  pb.reference.type = Reference::Type::square;
  pb.reference.amplitude = 1.0;
  pb.reference.period = 6.0;
  pb.x0 = PlantState<double>(0.7, -0.3, p.N0 * 0.7 + 0.01, p.N0 * -0.3 + 0.4);
  pb.t_final = 12.0;
  pb.integrator.output_dt = 2e-3;
  return pb;
}

}  // namespace

TEST_CASE("∂z/∂x of (15) equals the Jacobian by automatic differentiation", "[verify][sigma]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (const PlantParams& p : {test::paper_plant(), test::generic_plant()})
    for (double rho : {2.0, 200.0, 5000.0})
      for (int n = 0; n < 200; ++n) {
        const double thl = 2 * U(rng), th = 0.01 * U(rng);
        const PlantState<double> x(thl, U(rng), p.N0 * thl + th, 3 * U(rng));
        PlantState<Jet4> xj;
        for (int i = 0; i < 4; ++i) xj[i] = Jet4(x[i], i);
        const FlCoordinates<Jet4> c = fl_coordinates(xj, p, rho);
        const Eigen::Matrix4d J = fl_jacobian(x, p, rho);
        double scale = 0, err = 0;
        for (int r = 0; r < 4; ++r)
          for (int k = 0; k < 4; ++k) {
            scale = std::max(scale, std::abs(c.z[r].v[k]));
            err = std::max(err, std::abs(c.z[r].v[k] - J(r, k)));
          }
        CHECK(err <= 1e-13 * scale);
      }
}

TEST_CASE(
    "σ of (18): the derived formula matches ż − (Az + bu) on the hard plant, the printed one does "
    "not",
    "[verify][sigma]") {
  const PlantParams p = test::generic_plant();  // J_l ≠ 1, N0 ≠ 1, k_l ≠ k_r
  for (double rho : {5.0, 500.0}) {
    const SimulationProblem pb = hard_problem(p, rho, ControllerType::fl);
    const SimulationResult res = simulate(pb);
    REQUIRE(res.stats.status == Status::ok);
    const auto& tr = res.traj;
    const PlantModel hard{DeadzoneKind::hard, rho};
    double zscale = 0, mis_d = 0, mis_p = 0, s4 = 0;
    for (size_t i = 0; i < tr.t.size(); ++i) {
      const PlantState<double> x = tr.x[i].head<4>();
      const PlantState<double> xd = plant_rhs(x, tr.tau[i], p, hard);
      const Eigen::Vector4d zd = zdot_ad(x, xd, p, rho);
      const FlCoordinates<double> c = fl_coordinates(x, p, rho);
      const double u = -pb.controller.gains.k.dot(c.z) + pb.controller.gains.k_g * tr.ref[i];
      const Eigen::Vector4d sm = zd - chain_A() * c.z - chain_b() * u;
      const double th = x[2] - p.N0 * x[0];
      zscale = std::max(zscale, zd.cwiseAbs().maxCoeff());
      mis_d = std::max(mis_d, (sm - sigma_derived(th, p, rho)).cwiseAbs().maxCoeff());
      mis_p = std::max(mis_p, (sm - sigma_paper(th, p, rho)).cwiseAbs().maxCoeff());
      s4 = std::max(s4, std::abs(sigma_derived(th, p, rho)[3]));
      CHECK(sm[0] == 0.0);  // σ1 = 0: ż1 = x2 = z2 exactly
    }
    CAPTURE(rho, zscale, mis_d, mis_p, s4);
    CHECK(mis_d <= 1e-10 * std::max(1.0, zscale));
    CHECK(mis_p >= 1e-2 * s4);  // N0 ι/J_l for N0² ι/J_l: off by (N0² − N0)ιη N0/J_l²
    // The library's measurement (analytic Jacobian) agrees.
    const SigmaAlongTrajectory sa = sigma_along_trajectory(pb, tr);
    CHECK(sa.mismatch_derived <= 1e-10 * std::max(1.0, sa.zdot_scale));
    CHECK(sa.mismatch_paper >= 1e-2 * s4);
    CHECK(sa.samples == long(tr.t.size()));
  }
}

TEST_CASE("with N0 = 1 the printed σ equals the derived one", "[verify][sigma]") {
  PlantParams p = test::generic_plant();
  p.N0 = 1.0;
  for (double th : {-0.3, -0.003, 0.0, 0.001, 0.02, 0.5}) {
    const Eigen::Vector4d a = sigma_derived(th, p, 40.0), b = sigma_paper(th, p, 40.0);
    CHECK((a - b).cwiseAbs().maxCoeff() <= 1e-15 * (1 + a.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE(
    "linearisation residual on the smooth plant: zero for the derived law, not for (17) unless J_l "
    "= 1",
    "[verify][sigma]") {
  for (double Jl : {0.73, 1.0}) {
    PlantParams p = test::generic_plant();
    p.J_l = Jl;
    for (ControllerType type : {ControllerType::fl, ControllerType::fl_printed}) {
      SimulationProblem pb = hard_problem(p, 50.0, type);
      pb.plant_model = PlantModel{DeadzoneKind::smooth, 50.0};
      pb.t_final = 5.0;
      const SimulationResult res = simulate(pb);
      REQUIRE(res.stats.status == Status::ok);
      double resid = 0, zscale = 0;
      for (size_t i = 0; i < res.traj.t.size(); ++i) {
        const PlantState<double> x = res.traj.x[i].head<4>();
        const FlCoordinates<double> c = fl_coordinates(x, p, 50.0);
        const double u =
            -pb.controller.gains.k.dot(c.z) + pb.controller.gains.k_g * res.traj.ref[i];
        const Eigen::Vector4d r =
            linearisation_residual(x, res.traj.tau[i], u, p, 50.0, pb.plant_model);
        resid = std::max(resid, r.cwiseAbs().maxCoeff());
        zscale = std::max(zscale, std::abs(u));
      }
      CAPTURE(Jl, to_string(type), resid, zscale);
      if (type == ControllerType::fl || Jl == 1.0)
        CHECK(resid <= 1e-11 * std::max(1.0, zscale));
      else
        CHECK(resid >= 1e-2 * zscale);
    }
  }
}
