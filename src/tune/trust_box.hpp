#pragma once
// The trust-region steps shared by the two smooth-NLP adapters (ipopt_solver.cpp,
// nlopt_solver.cpp with solver.trust_radius > 0): the box around the current design, the
// acceptance of a subproblem's end point, and whether that point sits on the trust box.
// Rows are relative to their limits; v is the largest row (≤ vtol: feasible).
#include <algorithm>
#include <cstddef>
#include <vector>

namespace gts::tune {

struct TrustBox {
  std::vector<double> lo, hi;
};

// The design box [lo0, hi0] cut to ±radius around x on the first nd (design) variables; the
// others (the epigraph variable) keep their bounds.
inline TrustBox trust_box(const std::vector<double>& x, const std::vector<double>& lo0,
                          const std::vector<double>& hi0, int nd, double radius) {
  TrustBox b{lo0, hi0};
  for (std::size_t i = 0; i < std::size_t(nd); ++i) {
    b.lo[i] = std::max(lo0[i], x[i] - radius);
    b.hi[i] = std::min(hi0[i], x[i] + radius);
  }
  return b;
}

// From a feasible point a step must stay feasible and lower the objective; from an
// infeasible one, reaching feasibility or lowering the largest row is progress.
inline bool trust_step_accepted(double f, double v, double f1, double v1, double vtol) {
  return v1 <= vtol ? (v > vtol || f1 < f) : (v > vtol && v1 < v);
}

// x1 on a face of the trust box that is not a face of the design box: the subproblem's
// solution is held by the trust region, not a KKT point of the whole problem.
inline bool on_trust_box_face(const std::vector<double>& x1, const TrustBox& b,
                              const std::vector<double>& lo0, const std::vector<double>& hi0,
                              int nd, double radius) {
  const double tol = 1e-6 * radius;
  for (std::size_t i = 0; i < std::size_t(nd); ++i)
    if ((b.hi[i] < hi0[i] && x1[i] >= b.hi[i] - tol) || (b.lo[i] > lo0[i] && x1[i] <= b.lo[i] + tol))
      return true;
  return false;
}

}  // namespace gts::tune
