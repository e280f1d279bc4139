#pragma once
// Ipopt adapter: the local stage of the pipeline (tune/solver_pipeline.hpp) with solver ipopt
// (the only file that includes Ipopt headers is ipopt_solver.cpp).
//
// Interior-point solution of the smooth program of tune/smooth_nlp.hpp with exact first
// derivatives from forward sensitivities (RK4 on ceres::Jet over the closed-loop right-hand
// side) and a limited-memory quasi-Newton Hessian (or solver.hessian exact_fd), from each of
// the starts the pipeline gathers (the problem's initial design or the box centre, the global
// stage's best point, the screening's best distinct points), completed by points drawn
// uniformly in the box by std::mt19937_64 seeded with `solver.seed` up to solver.multistart.
// Each start's result is re-evaluated with the adaptive simulator (tune/evaluate.hpp), and
// the best feasible one is kept. With solver.trust_radius > 0 each start is a sequence of
// Ipopt solves in a trust box around the current point (trust_region_start in
// ipopt_solver.cpp, the loop of tune/trust_region.hpp).
#include <memory>
#include <string>
#include <vector>

#include "tune/solver_stage.hpp"

namespace gts {

class IpoptLocalStage {
 public:
  // Sets Ipopt up with the problem's options (solver.ipopt.*); `p` must outlive the stage.
  explicit IpoptLocalStage(const TuneProblem& p);
  ~IpoptLocalStage();
  IpoptLocalStage(const IpoptLocalStage&) = delete;
  IpoptLocalStage& operator=(const IpoptLocalStage&) = delete;

  // False when Ipopt could not be initialised: the stage cannot run.
  bool initialised() const;
  // For the solver description: "ipopt (limited-memory Hessian, mu_strategy monotone,
  // forward-sensitivity gradients, RK4 dt = 0.001 s[, trust region ...])".
  std::string settings() const;
  // Completes `starts` (unit box) with seeded random points up to solver.multistart, then
  // runs Ipopt from each (stage "ipopt start k/K") until c.control is interrupted, the starts
  // side by side on the default worker count (model/parallel.hpp; the result does not
  // depend on it; one after another with solver.print_level > 0). Text: the
  // status per start, " success (12 it, feasible 0.5), ..."; evaluations: the smooth
  // program's value evaluations; verdict: not_converged when no start converged.
  StageResult run(const StageContext& c, std::vector<std::vector<double>>& starts);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gts
