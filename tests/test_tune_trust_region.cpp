// Ipopt in a trust region (solver.trust_radius, tune/ipopt_solver.cpp): on the smooth
// shortened paper tune it reaches the optimum NLopt and the plain Ipopt solve reach; on the
// full tune_paper problem, started at NLopt's design, it keeps every iterate feasible and
// does not worsen that design, where the plain solve leaves it for an infeasible point
// (results/tuning/README.md, "NLopt and Ipopt").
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

TEST_CASE("Ipopt in a trust region from NLopt's design of tune_paper stays feasible, no worse",
          "[tune][solvers]") {
  const TuneProblem pn = load_tune_problem("embedded:tune_paper").problem;
  const TuneResult rn = run_tune(pn, {});
  REQUIRE(rn.best.feasible);
  const TuneProblem pt = load_tune_problem("embedded:tune_paper",
                                           {"solver.name=ipopt", "solver.screen_points=0",
                                            "solver.multistart=1", "solver.trust_radius=0.05",
                                            "solver.mu_init=1e-6", "solver.max_iter=150"})
                             .problem;
  const TuneResult rt = run_tune(pt, {}, &rn.best.design.values);
  INFO("nlopt " << rn.best.objective << ", ipopt from it " << rt.best.objective << "; "
                << rt.solver.solver);
  REQUIRE(rt.best.feasible);  // re-evaluated by the adaptive simulation
  CHECK(rt.best.objective <= rn.best.objective * (1.0 + 1e-3));
}
