#pragma once
// Ipopt adapter (the only file that includes Ipopt headers is ipopt_solver.cpp).
//
// Interior-point solution of the smooth program of tune/smooth_nlp.hpp with exact first
// derivatives from forward sensitivities (RK4 on ceres::Jet over the closed-loop right-hand
// side) and a limited-memory quasi-Newton Hessian, from `solver.multistart` starting points:
// the problem's initial design (or the centre of the box), then points drawn uniformly in
// the box by std::mt19937_64 seeded with `solver.seed`. Each start's result is re-evaluated
// with the adaptive simulator (tune/evaluate.hpp), and the best feasible one is kept.
// With solver.screen_points > 0 the starts after the first are the best distinct points of a
// Halton screening of the box; with solver.ipopt_global the first start is the best point of
// NLopt's global stage (the hybrid: the same global stage as the NLopt pipeline, Ipopt as
// its local stage). With solver.trust_radius > 0 each start is a sequence of Ipopt solves in
// a trust box around the current point (trust_region_start in ipopt_solver.cpp).
#include "tune/solver_common.hpp"

namespace gts::tune {

SolverOutcome solve_ipopt(const TuneProblem& p, const SolverControl& control, BestTracker& tracker,
                          const std::vector<double>* start = nullptr);

}  // namespace gts::tune
