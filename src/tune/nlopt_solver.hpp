#pragma once
// NLopt adapter (the only file that includes nlopt.hpp is nlopt_solver.cpp).
//
// Derivative-free, on the adaptive simulation of every scenario (tune/evaluate.hpp):
//   1. global stage on the unit box: GN_ISRES with the inequality constraints, or
//      GN_DIRECT_L / GN_CRS2_LM (which take no constraints) inside AUGLAG;
//   2. local stage from the best point of stage 1 (best feasible, else least violating):
//      LN_COBYLA with the constraints, or LN_BOBYQA inside AUGLAG; or a gradient-based
//      algorithm (LD_SLSQP, LD_MMA, LD_CCSAQ) on the smooth program of the Ipopt adapter
//      (tune/smooth_nlp.hpp: epigraph variables, per-sample rows as one vector constraint,
//      forward-sensitivity derivatives), one run per start, its final design re-evaluated
//      by the adaptive simulation.
// The objective handed to NLopt is log(Σ w_j m_j) (same minimiser, better scaled); the
// constraints are the scaled g ≤ 0 of DesignEvaluation. The seed fixes NLopt's random
// generator, so a seed gives the same design.
#include "tune/solver_common.hpp"

namespace gts::tune {

// Throws InputError for an unknown or unsuitable algorithm name.
void check_nlopt_algorithms(const SolverOptions& o);

// The global stage alone (solver.global_algorithm, global_max_evals, seed: the same run as
// the first stage of solve_nlopt), on `eval`, whose tracker then holds its best point; for
// Ipopt's hybrid mode (solver.ipopt_global). False when interrupted.
bool nlopt_global_stage(const TuneProblem& p, const SolverControl& control, UnitEvaluator& eval,
                        BestTracker& tracker, long& iterations, std::string& description);

// `start`: optional starting values (all variables) for the local stage when the global
// stage is skipped (global_max_evals = 0), e.g. warm starts along a Pareto front.
SolverOutcome solve_nlopt(const TuneProblem& p, const SolverControl& control, BestTracker& tracker,
                          const std::vector<double>* start = nullptr);

}  // namespace gts::tune
