#pragma once
// What every solver adapter shares: the evaluation of a point of the unit box with a cache,
// the record of the best feasible and of the least-violating design seen, progress lines
// and the interrupt flag (Ctrl-C keeps the best design so far).
#include <atomic>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tune/evaluate.hpp"

namespace gts {

struct Progress {
  std::string stage;       // "global", "local", "ipopt start 2/4", "pareto 3/15 ..."
  long iteration = 0;      // iteration of this stage
  long evaluations = 0;    // simulations so far (all stages)
  double objective = 0.0;  // best feasible objective so far (inf: none yet)
  double current = 0.0;    // objective of the latest iterate
  double violation = 0.0;  // constraint violation of the latest iterate (scaled)
  double elapsed = 0.0;    // wall time since the start [s]
};

struct SolverControl {
  std::function<void(const Progress&)> progress;  // one call per iteration (may be empty)
  const std::atomic<bool>* interrupt = nullptr;   // set (by SIGINT) to stop early
  bool interrupted() const { return interrupt && interrupt->load(); }
};

struct SolverOutcome {
  Status status = Status::ok;  // ok, not_converged, infeasible or interrupted
  std::string message;
  std::string solver;          // e.g. "nlopt GN_ISRES + LN_COBYLA"
  std::vector<double> values;  // best design (all variables, physical units)
  long iterations = 0;
  long evaluations = 0;           // double-precision evaluations (simulations of all scenarios)
  long gradient_evaluations = 0;  // sensitivity (Jet) evaluations
};

// Keeps the best feasible and the least-violating design of every evaluation.
class BestTracker {
 public:
  void offer(const DesignEvaluation& e) {
    if (e.feasible && (!feasible_ || e.objective < feasible_->objective)) feasible_ = e;
    if (!least_ || e.violation < least_->violation ||
        (e.violation == least_->violation && e.objective < least_->objective))
      least_ = e;
  }
  const std::optional<DesignEvaluation>& best_feasible() const { return feasible_; }
  const std::optional<DesignEvaluation>& least_violating() const { return least_; }
  // The best feasible design, or else the least-violating one.
  const DesignEvaluation* best() const {
    return feasible_ ? &*feasible_ : least_ ? &*least_ : nullptr;
  }
  double best_objective() const;
  // As if every evaluation offered to `later` had been offered here after the ones already
  // seen (the record keeps the first of equals, so merging in index order after a parallel
  // part is the serial record).
  void merge(const BestTracker& later) {
    if (later.feasible_ && (!feasible_ || later.feasible_->objective < feasible_->objective))
      feasible_ = later.feasible_;
    const auto& l = later.least_;
    if (l && (!least_ || l->violation < least_->violation ||
              (l->violation == least_->violation && l->objective < least_->objective)))
      least_ = l;
  }

 private:
  std::optional<DesignEvaluation> feasible_, least_;
};

// One evaluated point of the unit box, as kept by UnitEvaluator's archive.
struct ArchivedPoint {
  std::vector<double> u;
  double objective = 0.0;
  double violation = 0.0;
  bool feasible = false;
};

// Evaluates points of the unit box (cached on the last point), feeding the tracker; with
// the archive switched on, also keeps every evaluated point (for multistart selection).
class UnitEvaluator {
 public:
  UnitEvaluator(const TuneProblem& p, BestTracker& t) : p_(p), tracker_(t) {}
  const DesignEvaluation& operator()(const double* u, int n);
  long evaluations() const { return evals_; }
  const TuneProblem& problem() const { return p_; }
  void set_archive(bool on) { archive_on_ = on; }
  const std::vector<ArchivedPoint>& archive() const { return archive_; }
  // Takes over the evaluations of `later` (an evaluator of the same problem that ran after
  // this one, e.g. one multistart's): their count, archive and last point (the cache).
  void absorb(const UnitEvaluator& later) {
    if (later.evals_ == 0) return;
    evals_ += later.evals_;
    last_u_ = later.last_u_;
    last_ = later.last_;
    archive_.insert(archive_.end(), later.archive_.begin(), later.archive_.end());
  }

 private:
  const TuneProblem& p_;
  BestTracker& tracker_;
  std::vector<double> last_u_;
  DesignEvaluation last_;
  long evals_ = 0;
  bool archive_on_ = false;
  std::vector<ArchivedPoint> archive_;
};

// The best `k` points of `pts` as starting points of local solvers: feasible points by
// objective, then the others by violation, each at least `min_dist` (Euclidean, unit box)
// from those already chosen.
std::vector<std::vector<double>> best_distinct(const std::vector<ArchivedPoint>& pts, int k,
                                               double min_dist);

// Quasi-random screening of the unit box [0,1]^n: `count` points of the Halton sequence
// (bases 2, 3, 5, 7, ...) under a Cranley–Patterson rotation drawn from `seed` (so a seed
// gives the same points), each evaluated by `eval` (archive on) and offered to its tracker.
// Stops early (returns false) when `control` is interrupted.
bool screen_unit_box(UnitEvaluator& eval, int n, long count, unsigned long seed,
                     const SolverControl& control);

// Wall-clock seconds since construction.
class Stopwatch {
 public:
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

 private:
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace gts
