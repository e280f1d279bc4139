// Metrics without an output grid (issue 15, goal 3): the torque peak is located inside each
// step on the dense output (sim/torque_peak.hpp), and a tune's evaluations record no grid when
// no metric in use needs one (tune/evaluate.hpp, EvaluationGrid).
#include <catch2/catch.hpp>
#include <cmath>

#include "io/tune_problem_file.hpp"
#include "sim/simulate.hpp"
#include "sim/torque_peak.hpp"
#include "tune/evaluate.hpp"

using namespace gts;

TEST_CASE("step_torque_peak: the interior extremum of a known function", "[torque_peak]") {
  // τ(u) = ±2 cos(1.5 (u - 0.37)): |τ| peaks at u = 0.37 with exactly 2.
  for (const double sgn : {1.0, -1.0}) {
    auto tau = [&](double u) { return sgn * 2.0 * std::cos(1.5 * (u - 0.37)); };
    int calls = 0;
    auto counted = [&](double u) {
      ++calls;
      return tau(u);
    };
    const double p = step_torque_peak(tau(0.0), tau(0.5), tau(1.0), 0.0, counted);
    CHECK(p == Approx(2.0).epsilon(1e-13));
    CHECK(calls <= 40);
    // A running peak above the parabola's vertex: the step cannot raise it, no evaluation.
    calls = 0;
    const double q = step_torque_peak(tau(0.0), tau(0.5), tau(1.0), 2.5, counted);
    CHECK(calls == 0);
    CHECK(q == Approx(std::abs(tau(0.5))).epsilon(1e-15));
  }
  // Monotone over the step: the larger end, no evaluation.
  int calls = 0;
  const double m = step_torque_peak(0.1, 0.2, 0.3, 0.0, [&](double) {
    ++calls;
    return 0.0;
  });
  CHECK(m == 0.3);
  CHECK(calls == 0);
}

namespace {
SimulationProblem fl_step(double rho, std::vector<std::complex<double>> poles, double output_dt) {
  SimulationProblem pb;  // Table I plant, hard deadzone, x0 of Sec. IV, step r = 2 at t = 0
  pb.plant_model.kind = DeadzoneKind::hard;
  pb.controller.type = ControllerType::fl;
  pb.controller.rho = rho;
  pb.controller.poles = poles;
  pb.controller.gains = place_poles(poles);
  pb.reference.type = Reference::Type::step;
  pb.reference.value = 2.0;
  pb.t_final = 10.0;
  pb.integrator.output_dt = output_dt;
  return pb;
}
}  // namespace

TEST_CASE("torque peak: the same with no grid and with a 1 ms grid, above a 10 us grid's",
          "[torque_peak]") {
  struct Case {
    double rho;
    std::vector<std::complex<double>> poles;
  };
  const std::vector<Case> cases = {
      {20.0, {-3.0, -3.0, -3.0, -3.0}},  // the paper's design
      {2.0, {-3.0, -3.0, -3.0, -3.0}},
      {200.0, {-5.0, -5.0, -2.0, -2.0}},
      {24.08, {{-2.617, 1.542}, {-2.617, -1.542}, -2.119, -4.184}},  // near the tuned design
  };
  for (const Case& c : cases) {
    const SimulationResult none = simulate(fl_step(c.rho, c.poles, 10.0));
    const SimulationResult grid = simulate(fl_step(c.rho, c.poles, 1e-3));
    const SimulationResult fine = simulate(fl_step(c.rho, c.poles, 1e-5));
    REQUIRE(none.stats.status == Status::ok);
    REQUIRE(grid.stats.status == Status::ok);
    REQUIRE(fine.stats.status == Status::ok);
    REQUIRE(none.traj.t.size() == 2);
    // The independent expectation: max |τ| on a 10 µs grid of the same run (the grid does not
    // change the steps). The located peak lies at or above it, and above it by at most
    // |τ''|dt²/8, |τ''|dt² from the grid's second differences around its max (×2 margin).
    double fine_max = 0.0;
    size_t at = 0;
    for (size_t i = 0; i < fine.traj.tau.size(); ++i)
      if (std::abs(fine.traj.tau[i]) > fine_max) {
        fine_max = std::abs(fine.traj.tau[i]);
        at = i;
      }
    const auto& ft = fine.traj.tau;
    double d2 = 0.0;
    for (size_t i = std::max<size_t>(at, 2) - 1; i <= std::min(at + 1, ft.size() - 2); ++i)
      d2 = std::max(d2, std::abs(ft[i - 1] - 2.0 * ft[i] + ft[i + 1]));
    const double p_none = none.traj.torque_peak_all_steps;
    INFO("rho " << c.rho << ": peak " << p_none << " (1 ms grid run "
                << grid.traj.torque_peak_all_steps << ", 10 us grid max " << fine_max
                << " at t = " << fine.traj.t[at] << " s)");
    CHECK(p_none == Approx(grid.traj.torque_peak_all_steps).epsilon(1e-12));
    CHECK(p_none >= fine_max * (1.0 - 1e-12));
    CHECK(p_none <= fine_max + 2.0 * d2 / 8.0 + 1e-15);
  }
}

TEST_CASE("tune evaluation on no grid: the same rows as on the 1 ms output grid",
          "[torque_peak][tune]") {
  TuneProblem p = load_tune_problem("embedded:tune_paper").problem;
  resolve_baseline_limits(p);
  REQUIRE_FALSE(uses_grid_metric(p));
  REQUIRE(p.solver.eval_output_dt > 0);  // the file's 0.5 s grid; the default records none
  p.solver.eval_output_dt = 0.0;
  CHECK(solver_output_dt(p) == p.t_final);
  // Three designs: the paper's, a slower and a faster one (poles ω_n, ζ; log10 ϱ).
  const std::vector<std::vector<double>> designs = {
      {3.0, 1.0, 3.0, 1.0, std::log10(20.0)},
      {2.0, 0.8, 2.5, 1.2, 1.0},
      {4.0, 1.0, 3.5, 0.9, 2.0},
  };
  for (const auto& v : designs) {
    const Design d = p.design.decode(v);
    const DesignEvaluation a = evaluate_design(p, d, EvaluationGrid::solver);
    const DesignEvaluation b = evaluate_design(p, d, EvaluationGrid::output);
    REQUIRE(a.status == b.status);
    REQUIRE(a.scenarios.size() == b.scenarios.size());
    REQUIRE(a.scenarios.front().metrics.window_error.size() == 1);
    for (size_t i = 0; i < a.scenarios.size(); ++i) {
      const ScenarioEvaluation &x = a.scenarios[i], &y = b.scenarios[i];
      INFO("design " << v[0] << " " << v[4] << ", start " << x.name);
      // Exact on the per-step polynomials either way: the same numbers (the steps do not
      // depend on the grid; 1e-12 leaves room for nothing but the order of a max).
      CHECK(x.window_error == Approx(y.window_error).epsilon(1e-12));
      CHECK(x.settle_excess == Approx(y.settle_excess).epsilon(1e-12));
      CHECK(x.error_at == Approx(y.error_at).epsilon(1e-12));
      CHECK(x.time_to_rest == Approx(y.time_to_rest).epsilon(1e-12));
      CHECK(x.metrics.torque_peak == Approx(y.metrics.torque_peak).epsilon(1e-12));
      CHECK(x.metrics.contact_switches == y.metrics.contact_switches);
      CHECK(x.metrics.final_error == y.metrics.final_error);
      CHECK(x.metrics.settling_time.has_value() == y.metrics.settling_time.has_value());
      if (x.metrics.settling_time && y.metrics.settling_time)
        CHECK(*x.metrics.settling_time == Approx(*y.metrics.settling_time).epsilon(1e-12));
    }
    CHECK(a.objective == Approx(b.objective).epsilon(1e-12));
    REQUIRE(a.g.size() == b.g.size());
    for (size_t j = 0; j < a.g.size(); ++j) CHECK(a.g[j] == Approx(b.g[j]).margin(1e-12));
  }
  // A grid metric in use: the output grid.
  p.objective = {{TuneMetric::iae, 1.0}};
  CHECK(uses_grid_metric(p));
  CHECK(solver_output_dt(p) == p.integrator.output_dt);
}
