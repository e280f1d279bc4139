// Rest analysis of gts tune (analysis/rest_analysis.hpp) against independent expectations:
// the equilibrium error against the analysis layer and against the closed form derived for
// the derived FL law, and the rest decay rate against the eigenvalues of a numerical Jacobian
// of the full closed-loop right-hand side at the rest point.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "analysis/equilibrium.hpp"
#include "analysis/rest_analysis.hpp"
#include "control/closed_loop_rhs.hpp"
#include "support/fl_designs.hpp"

using namespace gts;

namespace {
using test::fl_design;
}  // namespace

TEST_CASE("equilibrium error: analysis layer and closed form", "[tune][rest]") {
  const PlantParams p;
  for (const auto& spec :
       {fl_design(20, {-3, -3, -3, -3}), fl_design(0.5, {{-1.6, 4.7}, {-1.6, -4.7}, -1.7, -2.1}),
        fl_design(300, {-2.5, -2.5, -4, -4})}) {
    const ControllerParamsT<double> c = controller_params<double>(spec);
    const double h = rest_theta_step(p, p, 1e4);
    for (double th : {-p.alpha_l, -0.0013, -0.0002, 0.0004, p.alpha_r}) {
      const RestPoint<double> rp = rest_point<double>(th, 2.0, p, p, spec, c, h);
      REQUIRE_FALSE(rp.singular);
      CHECK(rp.error == Approx(equilibrium_error(th, 2.0, p, spec)).epsilon(1e-9).margin(1e-15));
      // e = N0 T_s B / (J_l k1), B = k3 - k4 c_l/J_l + c_l²/J_l² - ι (N0²/J_l + 1/J_m):
      // τ = 0 at rest with z3 = N0 T_s/J_l, z4 = -c_l z3/J_l in the derived law.
      const Eigen::Vector4d& k = spec.gains.k;
      const double Ts = dead_smooth(th, p, spec.rho), io = iota(th, p, spec.rho);
      const double B = k[2] - k[3] * p.c_l / p.J_l + p.c_l * p.c_l / (p.J_l * p.J_l) -
                       io * (p.N0 * p.N0 / p.J_l + 1.0 / p.J_m);
      CHECK(rp.error == Approx(p.N0 * Ts * B / (p.J_l * k[0])).epsilon(1e-9).margin(1e-15));
      // B is the motor's restoring stiffness in the gap, q = -(∂τ/∂θ_m)/J_m, up to the terms
      // in ι' = dι/dθ, small while ϱ k (α_l + α_r) ≪ 1: so e ∝ q ≈ d σ_rest
      // (results/tuning/README.md, "Why").
      if (spec.rho <= 20) CHECK(rp.q == Approx(B).epsilon(0.006));
    }
  }
}

TEST_CASE("rest decay rate equals the slowest motor eigenvalue of the linearised loop",
          "[tune][rest]") {
  const PlantParams p;
  for (const auto& spec :
       {fl_design(20, {-3, -3, -3, -3}), fl_design(2, {-2.6, -2.6, -2.6, -2.6}),
        fl_design(5, {{-1.59, 4.74}, {-1.59, -4.74}, {-1.72, 0.41}, {-1.72, -0.41}})}) {
    const ControllerParamsT<double> c = controller_params<double>(spec);
    const double th = -0.0007;
    const RestPoint<double> rp =
        rest_point<double>(th, 2.0, p, p, spec, c, rest_theta_step(p, p, 1e4));
    // Rest state: y = r - e, θ in the gap, all speeds zero.
    Eigen::Matrix<double, 4, 1> x0;
    x0 << 2.0 - rp.error, 0.0, th + p.N0 * (2.0 - rp.error), 0.0;
    auto f = [&](const Eigen::Matrix<double, 4, 1>& x) {
      LoopState<double> X;
      X << x, x[3], 0.0;
      bool sing = false;
      const LoopState<double> d =
          closed_loop_rhs(X, 2.0, p, PlantModel{DeadzoneKind::hard, spec.rho}, spec, c, &sing);
      return Eigen::Matrix<double, 4, 1>(d.head<4>());
    };
    CHECK(f(x0).norm() < 1e-9);  // it is an equilibrium
    Eigen::Matrix4d J;
    for (int j = 0; j < 4; ++j) {
      const double hj = 1e-7;
      Eigen::Matrix<double, 4, 1> a = x0, b = x0;
      a[j] += hj;
      b[j] -= hj;
      J.col(j) = (f(a) - f(b)) / (2 * hj);
    }
    const Eigen::Vector4cd ev = Eigen::EigenSolver<Eigen::Matrix4d>(J).eigenvalues();
    // Eigenvalues: 0 (along the equilibrium set), -c_l/J_l (the coasting load) and the
    // motor's two; the slowest decay among the motor's is the rest decay rate.
    std::vector<std::complex<double>> motor;
    for (int i = 0; i < 4; ++i) {
      const bool zero = std::abs(ev[i]) < 1e-5;
      const bool load = std::abs(ev[i] - std::complex<double>(-p.c_l / p.J_l, 0)) < 1e-5;
      if (!zero && !load) motor.push_back(ev[i]);
    }
    REQUIRE(motor.size() == 2);
    const double slowest = std::min(-motor[0].real(), -motor[1].real());
    CHECK(decay_rate(rp.d, rp.q) == Approx(slowest).epsilon(1e-5));
    // And λ² + dλ + q has these roots: sum -d, product q.
    CHECK((motor[0] + motor[1]).real() == Approx(-rp.d).epsilon(1e-5));
    CHECK((motor[0] * motor[1]).real() == Approx(rp.q).epsilon(1e-5));
  }
}
