#pragma once
// The paper's tune built in code, without the tail rows: two complex pole pairs
// (ω_n ∈ [0.5, 10], ζ ∈ [0.2, 3]) and log10 ϱ ∈ [−1, 4]; the worst steady-state error as the
// objective; torque, settling and rest-decay constraints (5 design variables + 1 epigraph
// variable). Shared by the gradient and Hessian tests.
#include "tune/tune_problem.hpp"

namespace gts::test {

inline PoleGroup paper_complex_group() {
  PoleGroup g;
  g.kind = PoleGroup::Kind::complex;
  g.omega_n = {0.5, 10};
  g.zeta = {0.2, 3};
  return g;
}

inline TuneProblem paper_like() {
  TuneProblem p;
  Scenario s;
  s.name = "nominal";
  s.plant = p.plant;
  p.scenarios = {s};
  p.design = DesignSpace({paper_complex_group(), paper_complex_group()}, {-1, 4});
  p.objective = {{TuneMetric::steady_state_error_worst, 1.0}};
  p.constraints = {Constraint::bound(TuneMetric::torque_peak, 0.15, true),
                   Constraint::bound(TuneMetric::settling_time, 4.0, true),
                   Constraint::bound(TuneMetric::rest_decay_rate, 0.01, false)};
  p.solver.smooth.sample_dt = 0.02;
  return p;
}

}  // namespace gts::test
