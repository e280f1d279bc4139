#pragma once
// The solver of one tuning run: the pipeline of named stages
//   screen → global → local → polish
// composed from the stages of the adapters (tune/solver_stage.hpp). With solver nlopt every
// stage works on the run's record: the screening (with local_starts > 1) and NLopt's global
// stage find the local stage's starts, NLopt's local runs follow, and NLopt's polish runs last.
// With solver ipopt the screening and the global stage (ipopt_global) keep their own records
// and only supply starts: the result is the best of Ipopt's final points (its local stage);
// there is no polish.
#include <vector>

#include "tune/solver_common.hpp"

namespace gts {

// Throws InputError for options the run's stages cannot take: with solver nlopt, an unknown
// or unsuitable global, local or polish algorithm.
void check_solver_options(const SolverOptions& o);

// One run of the pipeline on `p`, its evaluations offered to `tracker`. `start`: optional
// starting values (all variables), e.g. warm starts along a Pareto front (then the global
// stage is normally skipped: solver.global_max_evals = 0).
SolverOutcome run_solver_pipeline(const TuneProblem& p, const SolverControl& control,
                                  BestTracker& tracker, const std::vector<double>* start = nullptr);

}  // namespace gts
