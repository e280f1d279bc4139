// Gradient-based local stages on the smooth program (tune/smooth_nlp.hpp): NLopt's LD_SLSQP
// (solver.local_algorithm) and Ipopt with the Hessian from central differences of the exact
// Lagrangian gradient (solver.hessian = exact_fd) in its trust region. On the smooth
// shortened paper tune both must reach the optimum of the independent derivative-free
// pipeline (GN_ISRES + LN_COBYLA on the adaptive DOPRI5 simulation) within 1 %
// (results/tuning/README.md, "NLopt and Ipopt").
#include <catch2/catch.hpp>

#include "model/errors.hpp"
#include "support/tune_support.hpp"
#include "tune/nlopt_solver.hpp"
#include "tune/tuner.hpp"

using namespace gts;

TEST_CASE("NLopt LD_SLSQP and Ipopt exact_fd reach COBYLA's optimum of the shortened paper tune",
          "[tune][solvers]") {
  const TuneResult rn = run_tune(test::short_paper({"solver.name=nlopt"}), {});
  const TuneResult rs =
      run_tune(test::short_paper({"solver.name=nlopt", "solver.local_algorithm=LD_SLSQP"}), {});
  const TuneResult rh =
      run_tune(test::short_paper({"solver.name=ipopt", "solver.hessian=exact_fd",
                                  "solver.trust_radius=0.05", "solver.max_iter=400"}),
               {});
  REQUIRE(rn.best.feasible);
  REQUIRE(rs.best.feasible);  // re-evaluated by the adaptive simulation
  REQUIRE(rh.best.feasible);
  INFO("cobyla " << rn.best.objective << "; slsqp " << rs.best.objective << " (" << rs.solver.solver
                 << "); ipopt exact_fd " << rh.best.objective << " (" << rh.solver.solver << ")");
  CHECK(rs.status == Status::ok);
  CHECK(rh.status == Status::ok);
  CHECK(rs.solver.gradient_evaluations > 0);  // the smooth path ran, not COBYLA
  CHECK(std::abs(rs.best.objective - rn.best.objective) <= 0.01 * rn.best.objective);
  CHECK(std::abs(rh.best.objective - rn.best.objective) <= 0.01 * rn.best.objective);
  CHECK(rs.best.design.poles[0].real() == Approx(rn.best.design.poles[0].real()).epsilon(1e-2));
  CHECK(rh.best.design.poles[0].real() == Approx(rn.best.design.poles[0].real()).epsilon(1e-2));
}

TEST_CASE("NLopt local algorithm without constraint support is rejected", "[tune][solvers]") {
  SolverOptions o;
  o.local.algorithm = "LD_LBFGS";
  CHECK_THROWS_AS(check_nlopt_algorithms(o), InputError);
  o.local.algorithm = "LD_SLSQP";
  CHECK_NOTHROW(check_nlopt_algorithms(o));
}
