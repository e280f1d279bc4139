#include "tune/solver_common.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace gts {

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
  if (archive_on_) archive_.push_back({last_u_, last_.objective, last_.violation, last_.feasible});
  return last_;
}

std::vector<std::vector<double>> best_distinct(const std::vector<ArchivedPoint>& pts, int k,
                                               double min_dist) {
  std::vector<size_t> order(pts.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto key_less = [&](size_t a, size_t b) {
    const ArchivedPoint &x = pts[a], &y = pts[b];
    if (x.feasible != y.feasible) return x.feasible;
    if (x.feasible) return x.objective < y.objective || (x.objective == y.objective && a < b);
    return x.violation < y.violation || (x.violation == y.violation && a < b);
  };
  std::stable_sort(order.begin(), order.end(), key_less);
  std::vector<std::vector<double>> out;
  for (size_t i : order) {
    if (int(out.size()) >= k) break;
    if (!std::isfinite(pts[i].violation)) continue;
    bool far = true;
    for (const auto& c : out) {
      double d2 = 0;
      for (size_t j = 0; j < c.size(); ++j) d2 += (c[j] - pts[i].u[j]) * (c[j] - pts[i].u[j]);
      far &= std::sqrt(d2) >= min_dist;
    }
    if (far) out.push_back(pts[i].u);
  }
  return out;
}

namespace {
double radical_inverse(unsigned long i, unsigned base) {
  double f = 1.0, r = 0.0;
  while (i > 0) {
    f /= base;
    r += f * double(i % base);
    i /= base;
  }
  return r;
}
}  // namespace

bool screen_unit_box(UnitEvaluator& eval, int n, long count, unsigned long seed,
                     const SolverControl& control) {
  static const unsigned primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<double> shift(static_cast<size_t>(n)), u(static_cast<size_t>(n));
  for (auto& s : shift) s = uni(rng);
  eval.set_archive(true);
  for (long i = 1; i <= count; ++i) {
    if (control.interrupted()) return false;
    for (int j = 0; j < n; ++j) {
      const double v = radical_inverse((unsigned long)i, primes[j % 16]) + shift[size_t(j)];
      u[size_t(j)] = v - std::floor(v);
    }
    eval(u.data(), n);
  }
  return true;
}

}  // namespace gts
