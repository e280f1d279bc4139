// Ipopt in a trust region (solver.trust_radius, tune/ipopt_solver.cpp): on the smooth
// shortened paper tune it reaches the optimum NLopt and the plain Ipopt solve reach; on the
// full tune_paper problem the two pipelines reach the same optimum within 1 % (the
// acceptance of issue 4; results/tuning/README.md, "NLopt and Ipopt").
#include <catch2/catch.hpp>

#include "support/tune_support.hpp"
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
  // The same design: ω_n of the fast pair within 1 %.
  CHECK(std::abs(rn.best.design.poles[0]) == Approx(std::abs(ri.best.design.poles[0])).epsilon(0.01));
}
