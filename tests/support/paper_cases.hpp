#pragma once
// Shared fixtures of the tests: the paper's plant (Table I), a "generic" plant with every
// parameter away from the special values (J_l ≠ 1, c_l ≠ 0, N0 ≠ 1, k_l ≠ k_r, α_l ≠ α_r),
// a stiff gear, and the paper's Section IV problems, written out by value (the same numbers
// as problems/paper_*.yaml) so the model/control/sim tests do not depend on the io layer.
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "control/controller.hpp"
#include "model/plant_params.hpp"
#include "sim/simulate.hpp"

namespace gts::test {

inline PlantParams paper_plant() { return PlantParams{}; }  // defaults are Table I

// {J_m, J_l, c_m, c_l, N0, k_l, k_r, alpha_l, alpha_r} in SI units (PlantParams' order).
inline PlantParams generic_plant() {
  return PlantParams{0.013, 0.73, 0.085, 0.155, 3.7, 0.27, 0.41, 0.0031, 0.0014};
}

// A stiff, realistic gear (identification tests: k ≈ 300–400 N·m/rad, logged at kHz rates).
inline PlantParams stiff_gear() {
  return PlantParams{2e-4, 0.05, 0.01, 0.2, 10.0, 300.0, 400.0, 0.005, 0.003};
}

// A plant as a one-line YAML block "<key>: {J_m: 0.01, ...}\n" (problem files of the CLI
// tests; %.17g reads back to the same doubles).
inline std::string plant_block_yaml(const PlantParams& p, const std::string& key = "plant") {
  const double v[9] = {p.J_m, p.J_l, p.c_m, p.c_l, p.N0, p.k_l, p.k_r, p.alpha_l, p.alpha_r};
  const char* names[9] = {"J_m", "J_l", "c_m", "c_l", "N0", "k_l", "k_r", "alpha_l", "alpha_r"};
  std::string s = key + ": {";
  for (int i = 0; i < 9; ++i) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v[i]);
    s += std::string(i ? ", " : "") + names[i] + ": " + buf;
  }
  return s + "}\n";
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

// One problem run by both integrators: DOPRI5 with the problem's options, then RK4 with
// step `rk4_dt`.
struct BothIntegrators {
  SimulationResult dopri5, rk4;
};
inline BothIntegrators simulate_both(SimulationProblem pb, double rk4_dt) {
  BothIntegrators r;
  pb.method = IntegrationMethod::dopri5;
  r.dopri5 = simulate(pb);
  pb.method = IntegrationMethod::rk4;
  pb.rk4_dt = rk4_dt;
  r.rk4 = simulate(pb);
  return r;
}

inline bool all_finite(const Trajectory& tr) {
  for (size_t i = 0; i < tr.t.size(); ++i)
    if (!tr.x[i].allFinite() || !std::isfinite(tr.tau[i]) || !std::isfinite(tr.t[i])) return false;
  return true;
}

// n points log-spaced on [a, b] (a, b > 0), both ends included.
inline std::vector<double> logspace(double a, double b, int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = a * std::pow(b / a, n == 1 ? 0.0 : double(i) / double(n - 1));
  return v;
}

}  // namespace gts::test
