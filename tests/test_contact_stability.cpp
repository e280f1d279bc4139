// The closed-form contact stability of analysis/contact_stability.hpp against independent
// computations: the eigenvalues of a finite-difference Jacobian of the full closed loop
// (control/closed_loop_rhs.hpp) with the deadzone replaced by a contact spring N (θ - θ0);
// a dense grid in N for the bisection; and the simulation of the hard plant for what the
// condition predicts (hunting or rest).

// The rest analysis is also evaluated in long double below (extended-precision differences,
// as in test_tune_gradient.cpp); value_of must know that scalar before any gts header.
namespace gts {
inline double value_of(long double x) { return double(x); }
}  // namespace gts

#include <ceres/jet.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <vector>

#include "analysis/contact_stability.hpp"
#include "analysis/rest_analysis.hpp"
#include "control/closed_loop_rhs.hpp"
#include "control/pole_placement.hpp"
#include "sim/simulate.hpp"
#include "support/fl_designs.hpp"

using namespace gts;

namespace {

using test::fl_design;

PlantParams paper_plant() { return PlantParams{}; }  // Table I (the defaults)

// Designs: the paper's; tail_design and contact_stable_design (tests/support/fl_designs.hpp);
// and a large ϱ (the law nonlinear at rest).
using test::contact_stable_design;
using test::tail_design;
ControllerSpec paper_design() { return fl_design(20, {-3, -3, -3, -3}); }
ControllerSpec stiff_rho_design() { return fl_design(500, {-2, -2.5, -3, -4}); }

// Largest real part of the eigenvalues of the closed loop's Jacobian (plant states) at the
// rest point of θ0, with D = N (θ - θ0) in place of the deadzone, by central differences.
double jacobian_max_real(const PlantParams& p, const ControllerSpec& spec,
                         const RestPoint<double>& rp, double theta0, double r, double N) {
  const ControllerParamsT<double> c = controller_params<double>(spec);
  auto f = [&](const Eigen::Vector4d& x) {
    LoopState<double> X;
    X << x[0], x[1], x[2], x[3], 0.0, 0.0;
    bool s = false;
    const double tau = controller_torque(X, r, p, spec, c, &s);
    const double th = x[2] - p.N0 * x[0];
    return closed_loop_rhs_given<double, double>(X, tau, N * (th - theta0), p, spec)
        .head<4>()
        .eval();
  };
  const double y = r - rp.error;
  const Eigen::Vector4d x0(y, 0.0, theta0 + p.N0 * y, 0.0);
  Eigen::Matrix4d J;
  for (int j = 0; j < 4; ++j) {
    Eigen::Vector4d a = x0, b = x0;
    const double h = j % 2 == 0 ? 1e-7 : 1e-4;
    a[j] += h;
    b[j] -= h;
    J.col(j) = (f(a) - f(b)) / (2 * h);
  }
  const Eigen::Vector4cd ev = Eigen::EigenSolver<Eigen::Matrix4d>(J, false).eigenvalues();
  double m = -1e300;
  for (int i = 0; i < 4; ++i) m = std::max(m, ev[i].real());
  return m;
}

RestPoint<double> rest_of(const PlantParams& p, const ControllerSpec& spec, double theta0,
                          double r) {
  return rest_point<double>(theta0, r, p, p, spec, controller_params<double>(spec),
                            rest_theta_step(p, p, 1e4));
}

// Load motion over [t_end - 20 s, t_end] of a run of the hard plant from x0.
double late_load_motion(const PlantParams& p, const ControllerSpec& spec, PlantState<double> x0,
                        double t_end) {
  SimulationProblem pb;
  pb.plant = p;
  pb.plant_model = PlantModel{DeadzoneKind::hard, spec.rho};
  pb.controller = spec;
  pb.reference.type = Reference::Type::step;
  pb.reference.value = pb.reference.initial = 2.0;
  pb.x0 = x0;
  pb.t_final = t_end;
  pb.integrator.output_dt = 0.05;
  const SimulationResult res = simulate(pb);
  REQUIRE(res.stats.status == Status::ok);
  double lo = 1e300, hi = -1e300;
  for (size_t i = 0; i < res.traj.t.size(); ++i)
    if (res.traj.t[i] >= t_end - 20.0) {
      lo = std::min(lo, res.traj.x[i][0]);
      hi = std::max(hi, res.traj.x[i][0]);
    }
  return hi - lo;
}

}  // namespace

TEST_CASE(
    "contact polynomial: its roots are the eigenvalues of the closed loop with a contact spring",
    "[tune][contact]") {
  const PlantParams p = paper_plant();
  const double r = 2.0;
  for (const ControllerSpec& spec :
       {paper_design(), tail_design(), contact_stable_design(), stiff_rho_design()}) {
    for (double theta0 : {-p.alpha_l, 0.5 * (p.alpha_r - p.alpha_l), p.alpha_r}) {
      const RestPoint<double> rp = rest_of(p, spec, theta0, r);
      REQUIRE_FALSE(rp.singular);
      const ContactPolynomial<double> P = contact_polynomial(rp, p);
      for (double N : {0.0, 0.001, 0.01, 0.03, 0.1, 0.3}) {
        const double closed_form = -contact_decay_rate_at(P, N);
        const double jac = jacobian_max_real(p, spec, rp, theta0, r, N);
        INFO("rho " << spec.rho << ", theta0 " << theta0 << ", N " << N);
        CHECK(closed_form == Approx(jac).margin(2e-5).epsilon(1e-5));
      }
    }
  }
}

TEST_CASE("contact_decay_rate: the bisection on the Liénard–Chipart rows equals the minimum over N",
          "[tune][contact]") {
  const PlantParams p = paper_plant();
  const double N_lo = 0.003, N_hi = 0.3;
  for (const ControllerSpec& spec :
       {paper_design(), tail_design(), contact_stable_design(), stiff_rho_design()}) {
    const ContactPolynomial<double> P = contact_polynomial(rest_of(p, spec, -p.alpha_l, 2.0), p);
    double grid = 1e300;
    for (int i = 0; i <= 20000; ++i)
      grid = std::min(grid, contact_decay_rate_at(P, N_lo * std::pow(N_hi / N_lo, i / 20000.0)));
    const double bis = contact_decay_rate(P, N_lo, N_hi);
    INFO("rho " << spec.rho);
    // The grid can only miss the minimum from above, by O(grid step²) near a smooth minimum
    // (a kink, where two roots exchange the lead, by O(step)).
    CHECK(bis <= grid + 1e-9);
    CHECK(bis == Approx(grid).margin(2e-4 * (1 + std::abs(grid))));
    // Rows at the limit: met a little below it, violated a little above.
    auto met = [&](double s) {
      const auto rows = contact_rows(P, s, N_lo, N_hi);
      return std::all_of(rows.begin(), rows.end(), [](double x) { return x > 0; });
    };
    CHECK(met(bis - 1e-6 * (1 + std::abs(bis))));
    CHECK_FALSE(met(bis + 1e-6 * (1 + std::abs(bis))));
  }
}

TEST_CASE(
    "contact_decay_rate predicts hunting: negative hunts from some x0, positive comes to rest",
    "[tune][contact]") {
  const PlantParams p = paper_plant();
  const double kmax = std::max(p.k_l, p.k_r), N_lo = 0.01 * kmax, N_hi = kmax;
  auto rate = [&](const ControllerSpec& spec) {
    double m = 1e300;
    for (int j = 0; j < 9; ++j)
      m = std::min(
          m, contact_decay_rate(contact_polynomial(rest_of(p, spec, gap_point(p, j, 9), 2.0), p),
                                N_lo, N_hi));
    return m;
  };
  const PlantState<double> x_paper{2.0, 0.5, 10.0, 1.0}, x_other{1.9, 0.0, 9.5, 0.0},
      x_zero{0, 0, 0, 0};
  // The design tuned with tail_motion only: unstable against soft contacts.
  const ControllerSpec tail = tail_design();
  CHECK(rate(tail) < 0.0);
  CHECK(late_load_motion(p, tail, x_paper, 150.0) < 1e-9);  // at rest from the paper's x0 ...
  CHECK(late_load_motion(p, tail, x_other, 150.0) > 1e-4);  // ... a limit cycle from this one
  // Stable against every contact stiffness: at rest from each initial state.
  for (const ControllerSpec& spec : {paper_design(), contact_stable_design()}) {
    CHECK(rate(spec) > 0.0);
    for (const auto& x0 : {x_paper, x_other, x_zero})
      CHECK(late_load_motion(p, spec, x0, 150.0) < 1e-9);
  }
}

TEST_CASE("contact_decay_rate: the implicit (Jet) derivative agrees with central differences",
          "[tune][contact]") {
  using J = ceres::Jet<double, 5>;
  const PlantParams p = paper_plant();
  const double N_lo = 0.003, N_hi = 0.3, r = 2.0;
  for (const ControllerSpec& spec :
       {paper_design(), tail_design(), contact_stable_design(), stiff_rho_design()}) {
    const double theta0 = p.alpha_r;
    const double step = rest_theta_step(p, p, 1e4);
    // Design variables: k1..k4 and ϱ.
    // The rest point in long double: its difference quotients (step ~1e-6) would otherwise
    // put ~1e-7 of rounding noise into a central difference of the rate.
    auto rate_d = [&](const std::array<double, 5>& x) {
      ControllerParamsT<long double> c;
      for (int i = 0; i < 4; ++i) c.k[i] = x[size_t(i)];
      c.k_g = x[0];
      c.rho = x[4];
      c.kp = c.kd = c.ks = 0.0L;
      const ContactPolynomial<long double> Pl =
          contact_polynomial(rest_point<long double>(theta0, r, p, p, spec, c, step), p);
      ContactPolynomial<double> P;
      for (int j = 0; j < 4; ++j) {
        P.u[size_t(j)] = double(Pl.u[size_t(j)]);
        P.v[size_t(j)] = double(Pl.v[size_t(j)]);
      }
      return contact_decay_rate(P, N_lo, N_hi);
    };
    std::array<double, 5> x0{spec.gains.k[0], spec.gains.k[1], spec.gains.k[2], spec.gains.k[3],
                             spec.rho};
    ControllerParamsT<J> cj;
    for (int i = 0; i < 4; ++i) cj.k[i] = J(x0[size_t(i)], i);
    cj.k_g = cj.k[0];
    cj.rho = J(x0[4], 4);
    cj.kp = cj.kd = cj.ks = J(0.0);
    const J rj = contact_decay_rate_t(
        contact_polynomial(rest_point<J>(theta0, r, p, p, spec, cj, step), p), N_lo, N_hi);
    CHECK(rj.a == Approx(rate_d(x0)).epsilon(1e-7));  // double against long double rest point
    for (int i = 0; i < 5; ++i) {
      const double h = 1e-4 * std::abs(x0[size_t(i)]);
      std::array<double, 5> xp = x0, xm = x0;
      xp[size_t(i)] += h;
      xm[size_t(i)] -= h;
      const double fd = (rate_d(xp) - rate_d(xm)) / (2 * h);
      INFO("rho " << spec.rho << ", variable " << i << ": jet " << rj.v[i] << ", fd " << fd);
      CHECK(rj.v[i] == Approx(fd).epsilon(1e-5).margin(1e-9));
    }
  }
}
