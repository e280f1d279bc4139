// Ipopt in a trust region (solver.trust_radius, tune/ipopt_solver.cpp): on the smooth
// shortened paper tune it reaches the optimum NLopt and the plain Ipopt solve reach; on the
// full tune_paper problem the two pipelines reach the same optimum within 1 % (the
// acceptance of issue 4; results/tuning/README.md, "NLopt and Ipopt").
#include <catch2/catch.hpp>

#include "support/tune_support.hpp"
#include "tune/evaluate.hpp"
#include "tune/tuner.hpp"

using namespace gts;
using namespace gts::tune;

TEST_CASE("Ipopt in a trust region reaches the optimum of the shortened paper tune", "[tune][solvers]") {
  const TuneResult rn = run_tune(test::short_paper({"solver.name=nlopt"}), {});
  const TuneResult rt =
      run_tune(test::short_paper({"solver.name=ipopt", "solver.trust_radius=0.05", "solver.max_iter=400"}), {});
  REQUIRE(rn.best.feasible);
  REQUIRE(rt.best.feasible);
  CHECK(rt.status == Status::ok);
  INFO("nlopt " << rn.best.objective << ", ipopt (trust region) " << rt.best.objective << "; "
                << rt.solver.solver);
  CHECK(std::abs(rn.best.objective - rt.best.objective) <= 0.01 * rn.best.objective);
  CHECK(rt.best.design.poles[0].real() == Approx(rn.best.design.poles[0].real()).epsilon(1e-3));
}

TEST_CASE("NLopt and Ipopt reach the same optimum of tune_paper within 1 %", "[tune][solvers]") {
  // The acceptance problem as shipped: NLopt (screening + ISRES + COBYLA on the adaptive
  // simulation, no derivatives) and Ipopt (trust region, forward-sensitivity gradients of
  // the RK4 program, from ISRES's best point) — two independent pipelines.
  const TuneResult rn = run_tune(load_tune_problem("embedded:tune_paper").problem, {});
  const TuneResult ri =
      run_tune(load_tune_problem("embedded:tune_paper", {"solver.name=ipopt"}).problem, {});
  INFO("nlopt " << rn.best.objective << ", ipopt " << ri.best.objective << "; " << ri.solver.solver);
  REQUIRE(rn.best.feasible);
  REQUIRE(ri.best.feasible);  // both re-evaluated by the adaptive simulation
  CHECK(rn.status == Status::ok);
  CHECK(ri.status == Status::ok);
  CHECK(std::abs(rn.best.objective - ri.best.objective) <= 0.01 * std::min(rn.best.objective, ri.best.objective));
  // Both hunting-free designs (the constraint of tune_paper) and far below the paper's design.
  for (const TuneResult* r : {&rn, &ri}) {
    CHECK(r->best.metric(TuneMetric::contact_decay_rate) >= 0.01 * (1 - 1e-3));
    CHECK(r->best.objective < r->baseline.objective / 20);
  }
  // ... and they come to rest from other initial states too (no hunting; 300 s runs).
  for (const TuneResult* r : {&rn, &ri}) {
    const TuneProblem p = load_tune_problem("embedded:tune_paper").problem;
    for (const PlantState<double>& x0 : {PlantState<double>{1.9, 0.0, 9.5, 0.0}, PlantState<double>{2.1, -0.5, 10.5, -1.0},
                                         PlantState<double>{1.99, 0.0, 9.95, 0.0}}) {
      Scenario sc = p.scenarios[0];
      sc.x0 = x0;
      SimulationProblem pb = scenario_problem(p, sc, r->best.design);
      pb.t_final = 300.0;
      pb.integrator.output_dt = 0.1;
      const SimulationResult res = simulate(pb);
      REQUIRE(res.stats.status == Status::ok);
      double lo = 1e300, hi = -1e300;
      for (size_t i = 0; i < res.traj.t.size(); ++i)
        if (res.traj.t[i] >= 250.0) lo = std::min(lo, res.traj.x[i][0]), hi = std::max(hi, res.traj.x[i][0]);
      CHECK(hi - lo < 1e-9);
      CHECK(std::abs(2.0 - res.traj.x.back()[0]) <= r->best.objective * (1 + 1e-3));  // inside its set
    }
  }
  // The same design: ω_n of the fast pair within 1 %.
  CHECK(std::abs(rn.best.design.poles[0]) == Approx(std::abs(ri.best.design.poles[0])).epsilon(0.01));
}
