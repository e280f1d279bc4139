#pragma once
// The trust region shared by the two smooth-NLP adapters (ipopt_solver.cpp, and
// nlopt_solver.cpp with solver.trust_radius > 0): the box around the current design, the
// acceptance of a subproblem's end point, whether that point sits on the trust box, and the
// loop itself (run_trust_region), to which each adapter passes only its subproblem solve.
// Rows are relative to their limits; v is the largest row (≤ vtol: feasible).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace gts {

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
    if ((b.hi[i] < hi0[i] && x1[i] >= b.hi[i] - tol) ||
        (b.lo[i] > lo0[i] && x1[i] <= b.lo[i] + tol))
      return true;
  return false;
}

// The merit of a point of a smooth program: its objective f and its largest row v. False when
// the program cannot be evaluated there. (Nlp: SmoothNlp, with m() rows and eval(x, f, g).)
template <class Nlp>
bool smooth_merit(const Nlp& nlp, const std::vector<double>& x, double& f, double& v) {
  std::vector<double> g(std::size_t(nlp.m()));
  if (!nlp.eval(x.data(), f, g.data())) return false;
  v = -1e300;
  for (double gi : g) v = std::max(v, gi);
  return true;
}

// What one subproblem solve returns to the loop.
struct TrustSubproblem {
  std::vector<double> x;        // its end point (empty: none)
  bool met_tolerances = false;  // the solver stopped on its own convergence tests
  bool forced_stop = false;     // the solver was stopped (Ctrl-C): end the loop at once
  std::string status;           // the solver's status, for the progress line
};

struct TrustLoopOptions {
  double radius = 0.05;  // Δ₀ (unit-box units)
  double vtol = 1e-4;    // largest row that counts as feasible
  // A subproblem that met its tolerances from a feasible x_k without lowering the objective
  // certifies x_k (no lower feasible point near it, to 0.1 %): converged instead of shrinking
  // Δ until it underflows. (The NLopt adapter; Ipopt's subproblems end on KKT points.)
  bool certify_without_decrease = false;
  int print_level = 0;                 // > 0: one line per subproblem on stdout
  const char* label = "trust region";  // the line's prefix
};

enum class TrustRegionEnd { converged, forced_stop, interrupted, radius_underflow, budget };

struct TrustRegionResult {
  TrustRegionEnd end = TrustRegionEnd::budget;
  int subproblems = 0, accepted = 0;
  double radius = 0;  // the final Δ
  std::string note() const {
    std::ostringstream os;
    os << subproblems << " subproblems, " << accepted << " accepted, final radius " << radius;
    return os.str();
  }
};

// The trust-region loop from x (receives the last accepted point; its merit f, v is given).
// Each subproblem is the smooth program with the design boxed to x_k ± Δ (∩ the unit box),
// solved from x_k by solve(box, x_k, f_k, budget), budget = min(inner, remaining()). Its end
// point x⁺ is accepted when it is feasible and lowers the objective, or, from an infeasible
// x_k, lowers the violation (trust_step_accepted); then Δ doubles if x⁺ lies on the trust box
// (up to 0.5), else stays. A rejected x⁺ quarters Δ. Converged: the solver met its tolerances
// with x⁺ off the trust box (a KKT point of the program on the unit box: the box's
// multipliers are zero) and the objective fell by at most 0.1 % in that subproblem — more,
// and the next subproblem re-solves at the new point. Also ends when Δ falls below 1e-6,
// when remaining() reaches 0, when interrupted() holds, or on a forced stop.
// Why a trust region: quasi-Newton steps on this program are far longer than the region
// where its per-sample rows are near-linear (the late trajectory's sensitivity is large); a
// line search then accepts a jump into the hunting region and cannot return
// (results/tuning/README.md).
template <class Nlp, class Solve, class Remaining, class Interrupted>
TrustRegionResult run_trust_region(const Nlp& nlp, std::vector<double>& x, double f, double v,
                                   const TrustLoopOptions& o, long inner, Solve&& solve,
                                   Remaining&& remaining, Interrupted&& interrupted) {
  const int nd = nlp.n_design();
  const std::vector<double> lo0 = nlp.lower(), hi0 = nlp.upper();
  TrustRegionResult r;
  double radius = o.radius;
  bool done = false, forced = false;
  while (remaining() > 0 && radius >= 1e-6 && !interrupted()) {
    const TrustBox box = trust_box(x, lo0, hi0, nd, radius);
    const TrustSubproblem s = solve(box, x, f, std::min<long>(inner, remaining()));
    ++r.subproblems;
    if (s.forced_stop) {
      forced = true;
      break;
    }
    double f1 = 0, v1 = 0;
    const bool ok = !s.x.empty() && smooth_merit(nlp, s.x, f1, v1);
    const bool better = ok && trust_step_accepted(f, v, f1, v1, o.vtol);
    if (o.print_level > 0)
      std::printf("%s: radius %g, %s, objective %.6e -> %.6e, largest row %.3e -> %.3e: %s\n",
                  o.label, radius, s.status.c_str(), f, f1, v, v1,
                  better ? "accepted" : "rejected");
    if (!better) {
      if (o.certify_without_decrease && s.met_tolerances && ok && v <= o.vtol && f1 >= f &&
          f1 - f <= 1e-3 * std::abs(f)) {
        done = true;
        break;
      }
      radius *= 0.25;
      continue;
    }
    const bool on_box = on_trust_box_face(s.x, box, lo0, hi0, nd, radius);
    // Converged off the trust box is a KKT point, but only to the solver's tolerances at the
    // objective scale of the subproblem's start: when the objective fell by more than 0.1 %,
    // re-solve from the new point (else a variable held by a weak gradient at its bound sits
    // ~μ/z inside it, e.g. 8 % of the objective on the shortened paper tune).
    const bool settled = f - f1 <= 1e-3 * std::abs(f);
    x = s.x;
    f = f1;
    v = v1;
    ++r.accepted;
    if (s.met_tolerances && !on_box && settled) {
      done = true;
      break;
    }
    if (on_box) radius = std::min(2.0 * radius, 0.5);
  }
  r.radius = radius;
  r.end = done            ? TrustRegionEnd::converged
          : forced        ? TrustRegionEnd::forced_stop
          : interrupted() ? TrustRegionEnd::interrupted
          : radius < 1e-6 ? TrustRegionEnd::radius_underflow
                          : TrustRegionEnd::budget;
  return r;
}

}  // namespace gts
