#pragma once
// The interface of a solver stage. A tuning run is the pipeline screen → global → local →
// polish (tune/solver_pipeline.hpp); the solver adapters implement its stages as peers:
//   NLopt (tune/nlopt_solver.hpp)  the global stage, the local stage (derivative-free, or
//                                  gradient-based on the smooth program) and the polish;
//   Ipopt (tune/ipopt_solver.hpp)  the local stage (multistart on the smooth program).
// The screening is solver-neutral (screen_unit_box, tune/solver_common.hpp). Each stage runs
// on a StageContext and returns a StageResult; which evaluator and tracker a stage works on,
// and how the stages' results make the run's outcome, is the pipeline's business.
#include <string>

#include "tune/solver_common.hpp"

namespace gts {

// What a stage runs on.
struct StageContext {
  const TuneProblem& problem;
  const SolverControl& control;
  const Stopwatch& clock;  // since the start of the run (the progress lines' elapsed time)
  UnitEvaluator& eval;     // the stage's evaluations (adaptive simulation) go here
  BestTracker& tracker;    // eval's record (its best objective heads the progress lines)
};

// What a stage did.
struct StageResult {
  bool interrupted = false;       // stopped by the interrupt flag
  long iterations = 0;            // its iterations (progress lines)
  long evaluations = 0;           // its evaluations of its own program (see each stage)
  long gradient_evaluations = 0;  // sensitivity (Jet) evaluations
  std::string text;               // its part of the solver description
  // Its verdict on the run (the local stage's; the polish's when kept): ok, or not_converged
  // with the reason.
  Status status = Status::ok;
  std::string message;
  bool kept = false;  // polish: its design was feasible and not higher, so it is the run's
};

}  // namespace gts
