#pragma once
// Ipopt adapter (the only file that includes Ipopt headers is ipopt_solver.cpp).
//
// Interior-point solution of the smooth program of tune/smooth_nlp.hpp with exact first
// derivatives from forward sensitivities (RK4 on ceres::Jet over the closed-loop right-hand
// side) and a limited-memory quasi-Newton Hessian, from `solver.multistart` starting points:
// the problem's initial design (or the centre of the box), then points drawn uniformly in
// the box by std::mt19937_64 seeded with `solver.seed`. Each start's result is re-evaluated
// with the adaptive simulator (tune/evaluate.hpp), and the best feasible one is kept.
#include "tune/solver_common.hpp"

namespace gts::tune {

SolverOutcome solve_ipopt(const TuneProblem& p, const SolverControl& control, BestTracker& tracker,
                          const std::vector<double>* start = nullptr);

}  // namespace gts::tune
