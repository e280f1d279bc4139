// Fixed-step RK4 templated on ceres::Jet through the templated closed loop: the Jet
// derivative of the final state w.r.t. the controller's soft degree ρ and a plant
// parameter (J_l) equals a central finite difference of the same discrete map.
#include <ceres/jet.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "control/closed_loop_rhs.hpp"
#include "sim/rk4.hpp"
#include "support/paper_cases.hpp"

using namespace gts;

namespace {

using Jet2 = ceres::Jet<double, 2>;

// Final loop state after n RK4 steps of the FL-controlled smooth plant (plant soft degree
// rho_plant fixed), with controller soft degree `rho` and load inertia `J_l` as scalars T.
template <class T>
LoopState<T> final_state(const T& rho, const T& J_l, double h, long n) {
  PlantParamsT<T> p = test::generic_plant().cast<T>();
  p.J_l = J_l;
  ControllerSpec spec;
  spec.type = ControllerType::fl;
  spec.gains = place_poles({-3.0, -3.0, -3.0, -3.0});
  ControllerParamsT<T> c = controller_params<T>(spec);
  c.rho = rho;
  const PlantModel pm{DeadzoneKind::smooth, 20.0};
  const T r(2.0);
  auto f = [&](double, const LoopState<T>& X, LoopState<T>& dX) {
    bool singular = false;
    dX = closed_loop_rhs(X, r, p, pm, spec, c, &singular);
  };
  LoopState<T> X;
  const double x0[6] = {0.3, -0.2, 1.2, 0.4, 0.4, 0.0};
  for (int i = 0; i < 6; ++i) X[i] = T(x0[i]);
  rk4_integrate<T, 6>(f, 0.0, X, h, n, [](long, double, const LoopState<T>&) {});
  return X;
}

}  // namespace

TEST_CASE("RK4 on Jets: d x(T)/d rho and d x(T)/d J_l equal central finite differences",
          "[rk4][jet]") {
  const double h = 1e-3;
  const long n = 2000;  // 2 s
  const double rho0 = 35.0, Jl0 = test::generic_plant().J_l;
  const LoopState<Jet2> XJ = final_state(Jet2(rho0, 0), Jet2(Jl0, 1), h, n);
  // Values through the Jet path equal the double path.
  const LoopState<double> X = final_state(rho0, Jl0, h, n);
  for (int i = 0; i < 4; ++i) CHECK(XJ[i].a == Approx(X[i]).epsilon(1e-13).margin(1e-15));

  // Central differences with relative steps 1e-5 (truncation ~1e-10, rounding ~1e-11).
  const double dr = 1e-5 * rho0, dj = 1e-5 * Jl0;
  const LoopState<double> rp = final_state(rho0 + dr, Jl0, h, n),
                          rm = final_state(rho0 - dr, Jl0, h, n);
  const LoopState<double> jp = final_state(rho0, Jl0 + dj, h, n),
                          jm = final_state(rho0, Jl0 - dj, h, n);
  for (int i = 0; i < 4; ++i) {
    const double fd_rho = (rp[i] - rm[i]) / (2 * dr), fd_jl = (jp[i] - jm[i]) / (2 * dj);
    INFO("state " << i << ": d/d rho Jet " << XJ[i].v[0] << " FD " << fd_rho << "; d/d J_l Jet "
                  << XJ[i].v[1] << " FD " << fd_jl);
    CHECK(XJ[i].v[0] == Approx(fd_rho).epsilon(1e-6).margin(1e-9));
    CHECK(XJ[i].v[1] == Approx(fd_jl).epsilon(1e-6).margin(1e-9));
  }
  // The sensitivities are not trivially zero (the test could not pass by accident).
  CHECK(std::abs(XJ[0].v[0]) + std::abs(XJ[2].v[0]) > 1e-6);
  CHECK(std::abs(XJ[0].v[1]) + std::abs(XJ[2].v[1]) > 1e-6);
}
