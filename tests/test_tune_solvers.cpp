// gts tune solvers end to end on short problems: NLopt (derivative-free, DOPRI5) and Ipopt
// (forward-sensitivity gradients, RK4) agree; a seed reproduces a design; an infeasible spec
// gives the least-violating design with status infeasible; an interrupt keeps a design;
// robust metrics are the worst case of the scenarios.
#include <atomic>
#include <catch2/catch.hpp>

#include "analysis/equilibrium.hpp"
#include "support/tune_support.hpp"
#include "tune/tuner.hpp"

using namespace gts;

TEST_CASE("NLopt and Ipopt reach the same optimum of the shortened paper tune", "[tune][solvers]") {
  TuneProblem pn = test::short_paper({"solver.name=nlopt"});
  TuneProblem pi = test::short_paper({"solver.name=ipopt"});
  const TuneResult rn = run_tune(pn, {});
  const TuneResult ri = run_tune(pi, {});
  REQUIRE(rn.best.feasible);
  REQUIRE(ri.best.feasible);
  CHECK(rn.status == Status::ok);
  CHECK(ri.status == Status::ok);
  const double fn = rn.best.objective, fi = ri.best.objective;
  INFO("nlopt " << fn << ", ipopt " << fi);
  CHECK(std::abs(fn - fi) <= 0.01 * std::min(fn, fi));
  // Both beat the paper's design on its own spec (the pole placement cancels part of the rest
  // stiffness, rest_analysis.hpp; with one repeated pole the no-hunting condition
  // contact_decay_rate ≥ 0.01 leaves a factor 3.2).
  CHECK(fn < 0.5 * rn.baseline.objective);
  // The same design: the pole -a agrees to 1e-3.
  CHECK(rn.best.design.poles[0].real() == Approx(ri.best.design.poles[0].real()).epsilon(1e-3));
}

TEST_CASE("a fixed seed gives the same design", "[tune][solvers]") {
  for (const char* solver : {"nlopt", "ipopt"}) {
    INFO(solver);
    const TuneProblem p = test::short_paper(
        {std::string("solver.name=") + solver, "solver.seed=7", "solver.multistart=2"});
    const TuneResult a = run_tune(p, {}), b = run_tune(p, {});
    REQUIRE(a.best.design.values.size() == b.best.design.values.size());
    for (size_t i = 0; i < a.best.design.values.size(); ++i)
      CHECK(a.best.design.values[i] == b.best.design.values[i]);  // bitwise
    CHECK(a.best.objective == b.best.objective);
    CHECK(a.solver.evaluations == b.solver.evaluations);
  }
}

TEST_CASE("an infeasible spec returns the least-violating design", "[tune][solvers]") {
  // One variable (ϱ fixed at 20): no pole a ∈ [1, 5] keeps the torque peak under 0.02 N·m
  // for this initial state, so the least-violating design is the one of smallest peak.
  const TuneProblem p =
      test::short_paper({"design.log10_rho=1.30103", "constraints.torque_peak={max: 0.02}",
                         "constraints.rest_decay_rate=~", "constraints.settling_time=~"});
  REQUIRE(p.design.num_free() == 1);
  const TuneResult r = run_tune(p, {});
  CHECK(r.status == Status::infeasible);
  CHECK_FALSE(r.best.feasible);
  CHECK(r.best.violation > 0);
  // Independent scan of the single variable.
  double scan_min = 1e9;
  for (int i = 0; i <= 400; ++i) {
    const DesignEvaluation e = evaluate_design(p, p.design.decode_unit({i / 400.0}));
    scan_min = std::min(scan_min, e.metric(TuneMetric::torque_peak));
  }
  CHECK(scan_min > 0.02);
  CHECK(r.best.metric(TuneMetric::torque_peak) <= scan_min * (1 + 1e-3));
  CHECK(r.best.metric(TuneMetric::torque_peak) >= scan_min * (1 - 0.05));  // a min, not a fluke
  CHECK(r.best.violation == Approx(r.best.metric(TuneMetric::torque_peak) / 0.02 - 1.0));
}

TEST_CASE("an interrupt stops at once and keeps a design", "[tune][solvers]") {
  for (const char* solver : {"nlopt", "ipopt"}) {
    INFO(solver);
    const TuneProblem p = test::short_paper({std::string("solver.name=") + solver});
    std::atomic<bool> stop{true};
    SolverControl c;
    c.interrupt = &stop;
    const TuneResult r = run_tune(p, c);
    CHECK(r.status == Status::interrupted);
    CHECK(r.best.design.poles.size() == 4);
    CHECK(r.solver.evaluations <= 2);
  }
}

TEST_CASE("robust metrics are the worst case over scenarios with the law on the nominal plant",
          "[tune][solvers]") {
  TuneProblem p = test::short_paper(
      {"scenarios=[{name: nominal}, {name: worn, plant_scale: {alpha_l: 2, alpha_r: 2}}, "
       "{name: soft, plant_scale: {k_l: 0.8, k_r: 0.8}, initial_state: {theta_l: 1.8, omega_l: 0, "
       "theta_m: 9, omega_m: 0}}]"});
  REQUIRE(p.scenarios.size() == 3);
  CHECK(p.scenarios[1].plant.alpha_l == Approx(2 * p.plant.alpha_l));
  const Design d = p.design.decode({2.9, 0.5});
  const DesignEvaluation all = evaluate_design(p, d);
  for (int m = 0; m < kNumTuneMetrics; ++m) {
    double worst = larger_is_better(TuneMetric(m)) ? 1e300 : -1e300;
    for (const Scenario& s : p.scenarios) {
      TuneProblem one = p;
      one.scenarios = {s};
      const double v = evaluate_design(one, d).metric(TuneMetric(m));
      worst = larger_is_better(TuneMetric(m)) ? std::min(worst, v) : std::max(worst, v);
    }
    INFO(to_string(TuneMetric(m)));
    CHECK(all.metric(TuneMetric(m)) == worst);
  }
  // The worn scenario's steady-state error: the gap is the worn plant's, the law the nominal.
  const SimulationProblem worn = scenario_problem(p, p.scenarios[1], d);
  REQUIRE(worn.law_plant);
  const EquilibriumSet es = equilibrium_set(p.reference, worn.plant, p.plant, worn.controller);
  CHECK(all.scenarios[1].metrics.steady_state_error_worst.value() ==
        Approx(es.worst).epsilon(1e-12));
  // ... which differs from a law that knew the wear.
  const EquilibriumSet knew = equilibrium_set(p.reference, worn.plant, worn.controller);
  CHECK(std::abs(knew.worst - es.worst) > 1e-3 * es.worst);
}

TEST_CASE("multistart selection: Halton screening and best distinct starts", "[tune][solvers]") {
  const TuneProblem p = test::short_paper();
  REQUIRE(p.design.num_free() == 2);
  // Screening: 64 points; under the Cranley–Patterson rotation the first coordinate (van der
  // Corput, base 2) of the first 2^6 points is a shifted grid of spacing 1/64 (mod 1).
  BestTracker t1, t2, t3;
  UnitEvaluator e1(p, t1), e2(p, t2), e3(p, t3);
  REQUIRE(screen_unit_box(e1, 2, 63, 5, {}));
  REQUIRE(screen_unit_box(e2, 2, 63, 5, {}));
  REQUIRE(screen_unit_box(e3, 2, 63, 6, {}));
  REQUIRE(e1.archive().size() == 63);
  std::vector<double> xs;
  for (size_t i = 0; i < e1.archive().size(); ++i) {
    const auto& a = e1.archive()[i];
    CHECK(a.u == e2.archive()[i].u);  // a seed gives the same points
    for (double v : a.u) CHECK((v >= 0.0 && v < 1.0));
    xs.push_back(a.u[0]);
  }
  CHECK(e1.archive()[0].u != e3.archive()[0].u);  // another seed, another rotation
  // Index 0 of the sequence (the shift itself) completes the grid.
  xs.push_back(xs[0] - 0.5 - std::floor(xs[0] - 0.5));
  std::sort(xs.begin(), xs.end());
  for (size_t i = 1; i < xs.size(); ++i) CHECK(xs[i] - xs[i - 1] == Approx(1.0 / 64).margin(1e-12));
  // best_distinct: feasible points by objective first, then the others by violation, each at
  // least min_dist from those chosen.
  const std::vector<ArchivedPoint> pts = {{{0.10, 0.10}, 5.0, 0.0, true},
                                          {{0.12, 0.10}, 4.0, 0.0, true},  // best, next to #0
                                          {{0.80, 0.80}, 6.0, 0.0, true},
                                          {{0.50, 0.50}, 1.0, 0.3, false},
                                          {{0.50, 0.90}, 1.0, 0.1, false}};
  const auto s = best_distinct(pts, 4, 0.1);
  REQUIRE(s.size() == 4);
  CHECK(s[0] == pts[1].u);  // the best feasible
  CHECK(s[1] == pts[2].u);  // #0 is within 0.1 of #1: skipped
  CHECK(s[2] == pts[4].u);  // then the least violating
  CHECK(s[3] == pts[3].u);
}
