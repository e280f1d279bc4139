#pragma once
// Shared fixtures of the tests: the paper's plant (Table I), a "generic" plant with every
// parameter away from the special values (J_l ≠ 1, c_l ≠ 0, N0 ≠ 1, k_l ≠ k_r, α_l ≠ α_r),
// and the paper's Section IV problems, written out by value (the same numbers as
// problems/paper_*.yaml) so the model/control/sim tests do not depend on the io layer.
#include <cmath>
#include <limits>
#include <vector>

#include "control/controller.hpp"
#include "model/plant_params.hpp"
#include "sim/simulate.hpp"

namespace gts::test {

inline PlantParams paper_plant() { return PlantParams{}; }  // defaults are Table I

inline PlantParams generic_plant() {
  PlantParams p;
  p.J_m = 0.013;
  p.J_l = 0.73;
  p.c_m = 0.085;
  p.c_l = 0.155;
  p.N0 = 3.7;
  p.k_l = 0.27;
  p.k_r = 0.41;
  p.alpha_l = 0.0031;
  p.alpha_r = 0.0014;
  return p;
}

// Section IV: x0 = (2, 0.5, 10, 1), step r = 2.
inline SimulationProblem paper_problem(ControllerType type, double rho, double t_final) {
  SimulationProblem pb;
  pb.plant = paper_plant();
  pb.plant_model = PlantModel{DeadzoneKind::hard, rho};
  pb.controller.type = type;
  pb.controller.rho = rho;
  pb.controller.poles = {-3.0, -3.0, -3.0, -3.0};
  pb.controller.gains = place_poles(pb.controller.poles);
  pb.controller.kp = 0.5;
  pb.controller.kd = 0.05;
  pb.controller.ko = 1.0;
  pb.controller.ks = 0.6;
  pb.reference.type = Reference::Type::step;
  pb.reference.value = 2.0;
  pb.reference.initial = 0.0;
  pb.reference.time = 0.0;
  pb.x0 = PlantState<double>(2.0, 0.5, 10.0, 1.0);
  pb.t_final = t_final;
  pb.integrator.rtol = 1e-8;
  pb.integrator.atol = 1e-10;
  pb.integrator.output_dt = 1e-3;
  return pb;
}

inline bool all_finite(const Trajectory& tr) {
  for (size_t i = 0; i < tr.t.size(); ++i)
    if (!tr.x[i].allFinite() || !std::isfinite(tr.tau[i]) || !std::isfinite(tr.t[i]))
      return false;
  return true;
}

// n points log-spaced on [a, b] (a, b > 0), both ends included.
inline std::vector<double> logspace(double a, double b, int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i)
    v[i] = a * std::pow(b / a, n == 1 ? 0.0 : double(i) / double(n - 1));
  return v;
}

}  // namespace gts::test
