#pragma once
// NLopt adapter: the stages of the pipeline (tune/solver_pipeline.hpp) that NLopt runs (the
// only file that includes nlopt.hpp is nlopt_solver.cpp).
//
//   global  on the unit box: GN_ISRES with the inequality constraints, or GN_DIRECT_L /
//           GN_CRS2_LM (which take no constraints) inside AUGLAG;
//   local   from each start: LN_COBYLA with the constraints, or LN_BOBYQA inside AUGLAG; or a
//           gradient-based algorithm (LD_SLSQP, LD_MMA, LD_CCSAQ) on the smooth program
//           (tune/smooth_nlp.hpp: epigraph variables, per-sample rows as one vector
//           constraint, forward-sensitivity derivatives), one run per start, its final design
//           re-evaluated by the adaptive simulation;
//   polish  one gradient-based run on the smooth program from the best feasible design.
// The derivative-free stages run on the adaptive simulation of every scenario
// (tune/evaluate.hpp). The objective handed to NLopt is log(Σ w_j m_j) (same minimiser, better
// scaled); the constraints are the scaled g ≤ 0 of DesignEvaluation. The seed fixes NLopt's
// random generator, so a seed gives the same design.
#include <vector>

#include "tune/solver_stage.hpp"

namespace gts {

// Throws InputError for an unknown or unsuitable algorithm name (solver.global_algorithm,
// local_algorithm, polish_algorithm).
void check_nlopt_algorithms(const SolverOptions& o);

// Seeds NLopt's random generator (the global stage's, and a local algorithm's that draws).
void seed_nlopt(unsigned long seed);

// The global stage (solver.global.*) from u (unit box) on c.eval; the stage seeds NLopt's
// generator with solver.seed. Text: "GN_ISRES (1500 evaluations)"; evaluations: its own.
StageResult nlopt_global_stage(const StageContext& c, std::vector<double> u);

// The local stage (solver.local.*) from each of `starts` (unit box; the first: the best point
// so far, whose runs feed c.tracker; the others' runs keep their own record until their final
// designs are evaluated on c.eval). Each start is restarted from its best point while a run
// still improves the objective by more than 1e-4 (relative) and its budget remains.
// `interrupted_before`: the run was stopped before this stage, which then runs nothing but
// still names its starts in its text. Verdict: not_converged when the start holding the best
// design used up its budget, or when the last run failed.
StageResult nlopt_local_stage(const StageContext& c, const std::vector<std::vector<double>>& starts,
                              bool interrupted_before);

// The polish (solver.polish.algorithm) from c.tracker's best feasible design (none: nothing
// done, empty text). Its design is evaluated on c.eval and kept when feasible and not higher;
// then its verdict is the run's: not_converged unless NLopt met its tolerances.
StageResult nlopt_polish_stage(const StageContext& c);

}  // namespace gts
