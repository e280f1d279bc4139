#include "tune/solver_common.hpp"

#include <limits>

namespace gts::tune {

double BestTracker::best_objective() const {
  return feasible_ ? feasible_->objective : std::numeric_limits<double>::infinity();
}

const DesignEvaluation& UnitEvaluator::operator()(const double* u, int n) {
  if (int(last_u_.size()) == n && evals_ > 0) {
    bool same = true;
    for (int i = 0; i < n && same; ++i) same = last_u_[size_t(i)] == u[i];
    if (same) return last_;
  }
  last_u_.assign(u, u + n);
  last_ = evaluate_design(p_, p_.design.decode_unit(last_u_));
  ++evals_;
  tracker_.offer(last_);
  return last_;
}

}  // namespace gts::tune
