// The feedback-linearising law (15)-(17),(21) (DESIGN.md "The law must be derived"):
// on the smooth plant (Dead replaced by T_s with the controller's own ρ) the derived law
// must make z = Φ(x) of (15) obey ż = A_c z + b k_g r exactly; the law as printed in (17)
// does so only when J_l = 1.
#include <ceres/jet.h>

#include <Eigen/Core>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <unsupported/Eigen/MatrixFunctions>

#include "control/fl_law.hpp"
#include "control/pole_placement.hpp"
#include "sim/simulate.hpp"
#include "support/paper_cases.hpp"

using namespace gts;

namespace {

using Jet4 = ceres::Jet<double, 4>;

// ż along the smooth plant (14) (D = T_s) at x under torque τ, by the chain rule
// ż = (∂Φ/∂x) ẋ with ∂Φ/∂x from Jets through the same templated fl_coordinates.
Eigen::Vector4d z_dot_smooth(const PlantState<double>& x, double tau, const PlantParams& p,
                             double rho) {
  PlantState<Jet4> xj;
  for (int i = 0; i < 4; ++i) xj[i] = Jet4(x[i], i);
  const FlCoordinates<Jet4> cj = fl_coordinates(xj, p, rho);
  const PlantState<double> xdot = plant_rhs(x, tau, p, PlantModel{DeadzoneKind::smooth, rho});
  Eigen::Vector4d zd;
  for (int r = 0; r < 4; ++r) zd[r] = cj.z[r].v.dot(xdot);
  return zd;
}

struct Residual {
  double z_rel = 0;  // max_t ‖z(t) - z_exact(t)‖∞ / max_t ‖z_exact(t)‖∞
  double final_z1_err = 0;
  Status status = Status::ok;
};

// Simulates the smooth plant under the FL law `type` (r constant) and compares z(t) from
// the coordinate change (15) with the exact solution of ż = A_c z + b k_g r:
//   z(t) = z* + e^{A_c t} (z0 - z*),  z* = -A_c⁻¹ b k_g r.
Residual linearisation_residual(const PlantParams& p, double rho, ControllerType type,
                                const PlantState<double>& x0, double r, double t_final) {
  SimulationProblem pb;
  pb.plant = p;
  pb.plant_model = PlantModel{DeadzoneKind::smooth, rho};
  pb.controller.type = type;
  pb.controller.rho = rho;
  pb.controller.gains = place_poles(pb.controller.poles);
  pb.reference.type = Reference::Type::step;
  pb.reference.value = r;
  pb.x0 = x0;
  pb.t_final = t_final;
  pb.integrator.rtol = 1e-13;
  pb.integrator.atol = 1e-15;
  pb.integrator.output_dt = 0.01;
  const SimulationResult res = simulate(pb);

  const Eigen::Matrix4d Ac = closed_loop_matrix(pb.controller.gains.k);
  const Eigen::Vector4d zs = -Ac.fullPivLu().solve(chain_b() * pb.controller.gains.k_g * r);
  const Eigen::Vector4d z0 = fl_coordinates(x0, p, rho).z;
  Residual out;
  out.status = res.stats.status;
  double num = 0, den = 0;
  for (size_t i = 0; i < res.traj.t.size(); ++i) {
    const Eigen::Matrix4d E = (Ac * res.traj.t[i]).exp();
    const Eigen::Vector4d ze = zs + E * (z0 - zs);
    const PlantState<double> x = res.traj.x[i].head<4>();
    const Eigen::Vector4d z = fl_coordinates(x, p, rho).z;
    num = std::max(num, (z - ze).cwiseAbs().maxCoeff());
    den = std::max(den, ze.cwiseAbs().maxCoeff());
    out.final_z1_err = std::abs(z[0] - ze[0]);
  }
  out.z_rel = num / den;
  if (res.traj.t.empty() || res.traj.t.back() < t_final) out.z_rel = INFINITY;
  return out;
}

PlantState<double> random_state(std::mt19937& g, const PlantParams& p, double theta_scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PlantState<double> x;
  x[0] = 3 * u(g);
  x[1] = 2 * u(g);
  const double theta = theta_scale * u(g) + 0.5 * (p.alpha_r - p.alpha_l);
  x[2] = theta + p.N0 * x[0];
  x[3] = 5 * u(g);
  return x;
}

}  // namespace

TEST_CASE("Derived law: z-dynamics are exactly the chain of integrators, pointwise", "[fl_law]") {
  // For random states and torques, ż from the chain rule must equal (z2, z3, z4, ·) and,
  // under the derived law, ż4 = u = -kᵀz + k_g r.
  std::mt19937 gen(7);
  const Eigen::Vector4d k(81, 108, 54, 12);
  const double kg = 81, r = 2.0;
  for (const PlantParams& p : {test::paper_plant(), test::generic_plant()}) {
    for (double rho : {2.0, 20.0, 300.0}) {
      for (double theta_scale : {1e-3, 1e-2, 1.0}) {
        for (int trial = 0; trial < 40; ++trial) {
          const PlantState<double> x = random_state(gen, p, theta_scale);
          const FlCoordinates<double> c = fl_coordinates(x, p, rho);
          bool singular = false;
          const double tau = fl_torque(x, r, p, rho, k, kg, FlVariant::derived, 1e-12, &singular);
          REQUIRE_FALSE(singular);
          const Eigen::Vector4d zd = z_dot_smooth(x, tau, p, rho);
          const double u = -k.dot(c.z) + kg * r;
          const double scale = 1.0 + c.z.cwiseAbs().maxCoeff() + std::abs(u);
          INFO("rho = " << rho << ", x = " << x.transpose());
          CHECK(std::abs(zd[0] - c.z[1]) <= 1e-12 * scale);
          CHECK(std::abs(zd[1] - c.z[2]) <= 1e-12 * scale);
          CHECK(std::abs(zd[2] - c.z[3]) <= 1e-12 * scale);
          CHECK(std::abs(zd[3] - u) <= 1e-10 * scale);
        }
      }
    }
  }
}

TEST_CASE("Derived law on the smooth plant follows z' = A_c z + b k_g r to 1e-8 over 10 s",
          "[fl_law][linearisation]") {
  struct Case {
    const char* name;
    PlantParams p;
    double rho;
    PlantState<double> x0;
  };
  const Case cases[] = {
      {"paper plant, rho 20", test::paper_plant(), 20.0, PlantState<double>(2.0, 0.5, 10.0, 1.0)},
      {"paper plant, rho 2", test::paper_plant(), 2.0, PlantState<double>(2.0, 0.5, 10.0, 1.0)},
      {"generic plant, rho 20", test::generic_plant(), 20.0,
       PlantState<double>(0.3, -0.2, 1.2, 0.4)},
      {"generic plant, rho 150", test::generic_plant(), 150.0,
       PlantState<double>(0.3, -0.2, 1.2, 0.4)},
  };
  for (const Case& c : cases) {
    const Residual res = linearisation_residual(c.p, c.rho, ControllerType::fl, c.x0, 2.0, 10.0);
    INFO(c.name << ": max‖z - z_exact‖∞ / max‖z_exact‖∞ = " << res.z_rel);
    CHECK(res.status == Status::ok);
    CHECK(res.z_rel <= 1e-8);
  }
}

TEST_CASE("Printed law (17) does not linearise when J_l != 1", "[fl_law][printed]") {
  struct Case {
    const char* name;
    PlantParams p;
    PlantState<double> x0;
  };
  const Case cases[] = {
      {"paper plant (J_l = 0.5)", test::paper_plant(), PlantState<double>(2.0, 0.5, 10.0, 1.0)},
      {"generic plant (J_l = 0.73)", test::generic_plant(),
       PlantState<double>(0.3, -0.2, 1.2, 0.4)},
  };
  for (const Case& c : cases) {
    const Residual derived = linearisation_residual(c.p, 20.0, ControllerType::fl, c.x0, 2.0, 10.0);
    const Residual printed =
        linearisation_residual(c.p, 20.0, ControllerType::fl_printed, c.x0, 2.0, 10.0);
    INFO(c.name << ": residual derived = " << derived.z_rel << ", printed = " << printed.z_rel
                << ", printed |z1 - z1_exact|(10 s) = " << printed.final_z1_err);
    CHECK(derived.z_rel <= 1e-8);
    CHECK(printed.z_rel >= 1e-2);  // six orders of magnitude above the derived law's bound
  }
  // Pointwise: under the printed law ż4 - u = (1/J_l - 1) u + (c_l/J_l)(1 - 1/J_l) N0 ι θ̇ ...,
  // not zero; the derived law's ż4 - u is zero (previous test).
  std::mt19937 gen(11);
  const PlantParams p = test::paper_plant();
  const Eigen::Vector4d k(81, 108, 54, 12);
  double worst = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const PlantState<double> x = random_state(gen, p, 1e-2);
    const FlCoordinates<double> c = fl_coordinates(x, p, 20.0);
    const double u = -k.dot(c.z) + 81.0 * 2.0;
    const double tau = fl_torque(x, 2.0, p, 20.0, k, 81.0, FlVariant::printed, 1e-12, nullptr);
    worst = std::max(worst, std::abs(z_dot_smooth(x, tau, p, 20.0)[3] - u) / (1 + std::abs(u)));
  }
  INFO("printed law, paper plant: max |z4' - u| / (1 + |u|) = " << worst);
  CHECK(worst > 0.1);
}

TEST_CASE("Printed law equals the derived law when J_l = 1", "[fl_law][printed]") {
  PlantParams p = test::generic_plant();
  p.J_l = 1.0;
  std::mt19937 gen(3);
  const Eigen::Vector4d k(81, 108, 54, 12);
  for (double rho : {2.0, 20.0, 300.0}) {
    for (int trial = 0; trial < 100; ++trial) {
      const PlantState<double> x = random_state(gen, p, 1e-2);
      const double a = fl_torque(x, 2.0, p, rho, k, 81.0, FlVariant::derived, 1e-12, nullptr);
      const double b = fl_torque(x, 2.0, p, rho, k, 81.0, FlVariant::printed, 1e-12, nullptr);
      INFO("rho = " << rho << ", x = " << x.transpose());
      CHECK(b == Approx(a).epsilon(1e-10).margin(1e-12));
    }
  }
  const PlantState<double> x0(0.3, -0.2, 1.2, 0.4);
  const Residual printed =
      linearisation_residual(p, 20.0, ControllerType::fl_printed, x0, 2.0, 10.0);
  INFO("J_l = 1: printed-law residual = " << printed.z_rel);
  CHECK(printed.z_rel <= 1e-8);
}

TEST_CASE("FL law reports singularity instead of returning inf", "[fl_law][errors]") {
  const PlantParams p = test::paper_plant();
  const Eigen::Vector4d k(81, 108, 54, 12);
  // Centre of the gap at ρ = 1e6: ι underflows to 0.
  const double theta = 0.5 * (p.alpha_r - p.alpha_l);
  const PlantState<double> x(2.0, 0.0, theta + p.N0 * 2.0, 0.0);
  bool singular = false;
  const double tau = fl_torque(x, 2.0, p, 1e6, k, 81.0, FlVariant::derived, 1e-12, &singular);
  CHECK(singular);
  CHECK(std::isfinite(tau));
  singular = false;
  fl_torque(x, 2.0, p, 20.0, k, 81.0, FlVariant::derived, 1e-12, &singular);
  CHECK_FALSE(singular);
}
