// Pareto sweep of gts tune (ε-constraint on the torque peak, levels from the payoff table:
// least torque peak .. torque peak of the optimum; the left end checked against an
// independent grid): the kept points are mutually
// non-dominated and monotone (a larger torque allowance never gives a larger error), and
// every point's written problem file reruns, through the simulate parser and simulator, to
// the metrics the sweep reported.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "analysis/metrics.hpp"
#include "io/problem.hpp"
#include "report/tune_report.hpp"
#include "support/file_formats.hpp"
#include "support/tune_support.hpp"
#include "tune/tuner.hpp"

using namespace gts;
namespace fs = std::filesystem;

namespace {
// Point i of a front written by write_pareto_outputs into `dir`, re-simulated through the
// simulate parser and simulator.
Metrics rerun_point(const fs::path& dir, size_t i) {
  std::ostringstream nm;
  nm << "point_" << std::setw(2) << std::setfill('0') << i << ".yaml";
  const ProblemFile pf = load_problem((dir / "pareto" / nm.str()).string());
  return compute_metrics(pf.sim, simulate(pf.sim), pf.metrics);
}
}  // namespace

TEST_CASE("Pareto front: non-dominated, monotone, every point reruns", "[tune][pareto]") {
  // The levels come from the payoff table (no torque_min/torque_max override).
  const TuneProblem p = test::short_paper({"pareto.enabled=true", "pareto.levels=15"});
  REQUIRE_FALSE(p.pareto.torque_min);
  const ParetoResult r = run_pareto(p, {});
  REQUIRE(r.points.size() == 15);
  CHECK(r.status == Status::ok);
  // Payoff table: the levels run from the least torque peak to the optimum's torque peak.
  REQUIRE(r.min_torque.best.feasible);
  REQUIRE(r.min_objective.best.feasible);
  CHECK(r.torque_lo == r.min_torque.best.metric(TuneMetric::torque_peak));
  CHECK(r.torque_hi == Approx(r.min_objective.best.metric(TuneMetric::torque_peak)).epsilon(1e-12));
  CHECK(r.points.front().torque_limit == Approx(r.torque_lo));
  CHECK(r.points.back().torque_limit == Approx(r.torque_hi));
  CHECK(r.torque_hi > r.torque_lo);
  // The left end is the least torque peak: no feasible design of an independent 30 × 30
  // grid over the two design variables has a smaller one (1 % slack for the grid).
  double grid_min = 1e300;
  for (int i = 0; i <= 30; ++i)
    for (int j = 0; j <= 30; ++j) {
      const DesignEvaluation e = evaluate_design(p, p.design.decode_unit({i / 30.0, j / 30.0}));
      if (e.feasible) grid_min = std::min(grid_min, e.metric(TuneMetric::torque_peak));
    }
  INFO("grid least torque " << grid_min << ", payoff " << r.torque_lo);
  CHECK(r.torque_lo <= grid_min * 1.01);
  std::vector<const ParetoPoint*> kept;
  for (const auto& q : r.points) {
    CHECK(q.result.best.metric(TuneMetric::torque_peak) <=
          q.torque_limit * (1 + p.solver.feasibility_tol));
    if (!q.dominated) kept.push_back(&q);
  }
  INFO(kept.size() << " of 15 points non-dominated");
  REQUIRE(kept.size() >= 15);  // every level is on the front (measured: 15 of 15)
  // Objective non-increasing in ε (each level keeps the best design feasible for it).
  for (size_t i = 1; i < r.points.size(); ++i)
    if (r.points[i].result.best.feasible && r.points[i - 1].result.best.feasible)
      CHECK(r.points[i].result.best.objective <= r.points[i - 1].result.best.objective);
  // Mutually non-dominated, and monotone once sorted by torque peak.
  for (const auto* a : kept)
    for (const auto* b : kept) {
      if (a == b) continue;
      const double ta = a->result.best.metric(TuneMetric::torque_peak),
                   tb = b->result.best.metric(TuneMetric::torque_peak);
      const bool dominates = tb <= ta && b->result.best.objective <= a->result.best.objective &&
                             (tb < ta || b->result.best.objective < a->result.best.objective);
      CHECK_FALSE(dominates);
      if (ta < tb) CHECK(a->result.best.objective > b->result.best.objective);
    }
  // The front spans a real trade-off.
  CHECK(kept.front()->result.best.objective > 1.5 * kept.back()->result.best.objective);

  // Files: every point as a gts simulate problem; rerun and compare.
  const fs::path dir =
      fs::temp_directory_path() / ("gts_tune_pareto_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  write_pareto_outputs(dir.string(), p, pareto_outcome(p, r), "test", false);
  CHECK(fs::exists(dir / "pareto.csv"));
  CHECK(fs::exists(dir / "report.json"));
  CHECK(test::check_file_formats(dir) == 2);  // pareto.csv, report.json
  for (size_t i = 0; i < r.points.size(); ++i) {
    std::ostringstream nm;
    nm << "point_" << std::setw(2) << std::setfill('0') << i << ".yaml";
    const ProblemFile pf = load_problem((dir / "pareto" / nm.str()).string());
    const SimulationResult res = simulate(pf.sim);
    const Metrics m = compute_metrics(pf.sim, res, pf.metrics);
    const DesignEvaluation& e = r.points[i].result.best;
    INFO(nm.str());
    CHECK(m.torque_peak == Approx(e.metric(TuneMetric::torque_peak)).epsilon(1e-9));
    CHECK(m.steady_state_error_worst.value() ==
          Approx(e.metric(TuneMetric::steady_state_error_worst)).epsilon(1e-9));
    CHECK(m.settling_time.value() == Approx(e.metric(TuneMetric::settling_time)).epsilon(1e-9));
  }
  fs::remove_all(dir);
}

TEST_CASE(
    "Pareto front over the rest time constant: accuracy at rest against the time to get there",
    "[tune][pareto]") {
  // pareto.metric rest_time_constant: each level is the rest rate >= 1/T; the objective
  // (equilibrium-set error) may only fall as the allowed time constant grows, every kept
  // point meets its level, and its written problem reruns to the reported rest rate.
  const TuneProblem p = test::short_paper({"pareto.enabled=true", "pareto.levels=5",
                                           "pareto.metric=rest_time_constant",
                                           "constraints.rest_decay_rate={min: 0.02}"});
  const ParetoResult r = run_pareto(p, {});
  REQUIRE(r.points.size() == 5);
  CHECK(r.status == Status::ok);
  CHECK(r.torque_hi ==
        Approx(r.min_objective.best.metric(TuneMetric::rest_time_constant)).epsilon(1e-12));
  CHECK(r.torque_hi <=
        1.0 / 0.02 * (1 + 1e-3));  // the problem's own rest limit bounds the right end
  for (size_t i = 0; i < r.points.size(); ++i) {
    const auto& q = r.points[i];
    INFO("level " << i << ": T <= " << q.torque_limit);
    CHECK(q.result.best.feasible);
    CHECK(q.result.best.metric(TuneMetric::rest_time_constant) <=
          q.torque_limit * (1 + p.solver.feasibility_tol));
    if (i > 0) CHECK(q.result.best.objective <= r.points[i - 1].result.best.objective);
  }
  CHECK(r.points.front().result.best.objective > 2.0 * r.points.back().result.best.objective);
  const fs::path dir =
      fs::temp_directory_path() / ("gts_tune_pareto_rest_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  write_pareto_outputs(dir.string(), p, pareto_outcome(p, r), "test", false);
  for (size_t i = 0; i < r.points.size(); ++i) {
    const Metrics m = rerun_point(dir, i);
    INFO("point " << i);
    CHECK(
        m.steady_state_error_worst.value() ==
        Approx(r.points[i].result.best.metric(TuneMetric::steady_state_error_worst)).epsilon(1e-9));
  }
  fs::remove_all(dir);
}

TEST_CASE(
    "Pareto front of the window error: every point reruns to its window error from every start",
    "[tune][pareto]") {
  // A small finite-time front: tune_paper with two starts and a 12 s horizon, 4 torque levels
  // (the torque of every start), short budgets. Each point's problem file (the paper's x0)
  // re-simulates to its window error and torque peak; the front is monotone.
  const TuneProblem p =
      load_tune_problem(
          "embedded:tune_paper",
          {"initial_states=[{name: paper, theta_l: 2.0, omega_l: 0.5, theta_m: 10.0, omega_m: "
           "1.0}, "
           "{name: move, theta_l: 1.5, omega_l: -0.3, theta_m: 7.5, omega_m: -1.0}]",
           "constraints.torque_peak=[{max: 0.15, starts: [paper]}, {vs_baseline: 1.1, at_least: "
           "0.15, starts: [move]}]",
           "simulation.t_final=12", "window=[4, 12]", "solver.screen_points=0",
           "solver.global_max_evals=0", "solver.local_starts=1", "solver.local_max_evals=150",
           "pareto.enabled=true", "pareto.levels=4", "pareto.local_max_evals=80"})
          .problem;
  const ParetoResult r = run_pareto(p, {});
  REQUIRE(r.points.size() == 4);
  std::vector<const ParetoPoint*> kept;
  for (size_t i = 0; i < r.points.size(); ++i) {
    const auto& q = r.points[i];
    if (!q.dominated) kept.push_back(&q);
    if (i > 0 && q.result.best.feasible && r.points[i - 1].result.best.feasible)
      CHECK(q.result.best.objective <= r.points[i - 1].result.best.objective);
  }
  REQUIRE(kept.size() >= 2);
  for (const auto* a : kept)
    for (const auto* b : kept)
      if (a != b) {
        const double ta = a->result.best.metric(TuneMetric::torque_peak),
                     tb = b->result.best.metric(TuneMetric::torque_peak);
        const bool dominates = tb <= ta && b->result.best.objective <= a->result.best.objective &&
                               (tb < ta || b->result.best.objective < a->result.best.objective);
        CHECK_FALSE(dominates);
      }
  const fs::path dir =
      fs::temp_directory_path() / ("gts_tune_pareto_window_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  write_pareto_outputs(dir.string(), p, pareto_outcome(p, r), "test", false);
  for (size_t i = 0; i < r.points.size(); ++i) {
    const Metrics m = rerun_point(dir, i);
    const ScenarioEvaluation& se = r.points[i].result.best.scenarios.front();
    INFO("point " << i);
    REQUIRE(m.window_error.size() == 1);
    CHECK(m.window_error[0].value == Approx(se.window_error).epsilon(1e-9));
    CHECK(m.torque_peak == Approx(se.metrics.torque_peak).epsilon(1e-9));
  }
  fs::remove_all(dir);
}
