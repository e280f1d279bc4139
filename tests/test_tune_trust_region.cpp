// Ipopt in a trust region (solver.trust_radius, tune/ipopt_solver.cpp): on the smooth
// shortened paper tune it reaches the optimum NLopt and the plain Ipopt solve reach; on the
// full tune_paper problem the two pipelines reach the same optimum within 1 %, 100x below the
// paper's design and at rest (the acceptance of issue 4; results/tuning/README.md).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "analysis/hunting_check.hpp"
#include "support/tune_support.hpp"
#include "tune/evaluate.hpp"
#include "tune/tuner.hpp"

using namespace gts;

TEST_CASE("Ipopt in a trust region reaches the optimum of the shortened paper tune",
          "[tune][solvers]") {
  const TuneResult rn = run_tune(test::short_paper({"solver.name=nlopt"}), {});
  const TuneResult rt = run_tune(
      test::short_paper({"solver.name=ipopt", "solver.trust_radius=0.05", "solver.max_iter=400"}),
      {});
  REQUIRE(rn.best.feasible);
  REQUIRE(rt.best.feasible);
  CHECK(rt.status == Status::ok);
  INFO("nlopt " << rn.best.objective << ", ipopt (trust region) " << rt.best.objective << "; "
                << rt.solver.solver);
  CHECK(std::abs(rn.best.objective - rt.best.objective) <= 0.01 * rn.best.objective);
  CHECK(rt.best.design.poles[0].real() == Approx(rn.best.design.poles[0].real()).epsilon(1e-3));
}

TEST_CASE("NLopt and Ipopt reach the same optimum of tune_paper within 1 %, 100x below the paper",
          "[tune][solvers]") {
  // The acceptance problem as shipped: NLopt (screening + ISRES + COBYLA on the adaptive
  // simulation, then SLSQP on the smooth program) and Ipopt (trust region, forward-sensitivity
  // gradients of the RK4 program, from the screening's two best designs).
  const TuneResult rn = run_tune(load_tune_problem("embedded:tune_paper_equilibrium").problem, {});
  const TuneResult ri = run_tune(
      load_tune_problem("embedded:tune_paper_equilibrium", {"solver.name=ipopt"}).problem, {});
  INFO("nlopt " << rn.best.objective << " (" << rn.solver.solver << "), ipopt " << ri.best.objective
                << " (" << ri.solver.solver << ")");
  REQUIRE(rn.best.feasible);
  REQUIRE(ri.best.feasible);  // both re-evaluated by the adaptive simulation
  CHECK(rn.status == Status::ok);
  CHECK(ri.status == Status::ok);
  CHECK(std::abs(rn.best.objective - ri.best.objective) <=
        0.01 * std::min(rn.best.objective, ri.best.objective));
  const TuneProblem p = load_tune_problem("embedded:tune_paper_equilibrium").problem;
  for (const TuneResult* r : {&rn, &ri}) {
    // The acceptance: at least 100x below the paper's design (poles -3, rho = 20).
    CHECK(r->best.objective * 100 <= r->baseline.objective);
    // Within the spec, checked on the adaptive simulation's metrics.
    CHECK(r->best.metric(TuneMetric::torque_peak) <= 0.15 * (1 + 1e-3));
    CHECK(r->best.metric(TuneMetric::settling_time) <= 4.0 * (1 + 1e-3));
    CHECK(r->best.metric(TuneMetric::rest_decay_rate) >= 0.005 * (1 - 1e-3));
    CHECK(r->best.metric(TuneMetric::contact_decay_rate) >= 1e-5 - 1e-6);  // strictly stable
    // ... and it comes to rest (no hunting) from the 11 starts of gts verify's claim 8.6,
    // 1000 s each, at a final error inside its equilibrium set.
    const SimulationProblem pb = scenario_problem(p, p.scenarios[0], r->best.design);
    const HuntingCheck hc = hunting_check(pb, hunting_starts(pb, 4, 1));
    CHECK(hc.runs.size() == 11);
    CHECK(hc.not_at_rest() == 0);
    for (const HuntingRun& run : hc.runs) {
      INFO(run.start.label);
      CHECK(std::abs(run.final_error) <= r->best.objective * (1 + 1e-3));
    }
  }
  // The same design: every pole's modulus (the two pole groups are interchangeable, so
  // sorted) and rho within 1 %.
  auto moduli = [](const Design& d) {
    std::vector<double> m;
    for (const auto& z : d.poles) m.push_back(std::abs(z));
    std::sort(m.begin(), m.end());
    return m;
  };
  const std::vector<double> mn = moduli(rn.best.design), mi = moduli(ri.best.design);
  REQUIRE(mn.size() == mi.size());
  for (size_t k = 0; k < mn.size(); ++k) CHECK(mn[k] == Approx(mi[k]).epsilon(0.01));
  CHECK(rn.best.design.rho == Approx(ri.best.design.rho).epsilon(0.01));
}
