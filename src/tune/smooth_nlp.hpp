#pragma once
// The tuning problem as a smooth nonlinear program for gradient-based solvers (Ipopt):
// variables x = (u, s) — the free design variables in the unit box and one epigraph
// variable s_j per objective term — objective and constraints g(x) ≤ 0, with exact first
// derivatives by forward sensitivities (tune/sensitivity.hpp on ceres::Jet).
//
//   objective        Σ_j w_j ref_j s_j / Σ_j w_j ref_j  ref_j: the term's value at the baseline
//   objective term j (epigraph: m_j ≤ ref_j s_j)
//     steady_state_error_worst  ±e(θ_k)/ref - s ≤ 0 at every θ_k of each gap grid
//     torque_peak               (τ(t_i)/ref)² - s² ≤ 0 at every sample t_i
//     final_error               ((r - y(t_f))/ref)² - s² ≤ 0
//     overshoot                 100 sgn(Δ)(y(t_i) - r)/(|Δ| ref) - s ≤ 0 at every sample
//     iae                       Σ_i w_i √((r - y_i)² + ε²)/ref - s ≤ 0 (trapezoid, ε = 1e-9 rad)
//   constraints (limit L)
//     torque_peak ≤ L           (τ(t_i)/L)² - 1 ≤ 0 at every sample (the smooth epigraph of
//                               the peak: τ(t_i)² ≤ s with s = L²)
//     settling_time ≤ T_s       ((y(t_i) - r)/b)² - 1 ≤ 0 at every sample t_i ≥ T_s,
//                               b = band (1 - solver.band_margin): between samples the
//                               response passes a sampled peak by up to ≈ |ÿ| sample_dt²/8
//     tail_motion ≤ L           √(Δy_i² + (Δθ_i/N0)² + (1e-3 L)²)/L - 1 ≤ 0 at tail samples
//     rest_decay_rate ≥ σ       -(d - 2σ)/(1 + 2σ) ≤ 0, -(σ² - dσ + q)/(1 + σ²) ≤ 0 at every θ_k
//     contact_decay_rate ≥ σ_c  (σ_c - rate(θ_k))/max(σ_c, 1e-3) ≤ 0 at every θ_k
//                               (analysis/contact_stability.hpp: exact value, implicit derivative)
//     steady_state_error_worst, final_error, overshoot, iae ≤ L  as above with ref = L, s = 1
// all per scenario (robust: the worst case is the intersection of the constraints).
// impacts (an integer count) has no derivative and is rejected for this formulation.
#include <string>
#include <vector>

#include "tune/tune_problem.hpp"

namespace gts {

class SmoothNlp {
 public:
  // `refs`: the reference scale of each objective term (e.g. its value at the baseline).
  SmoothNlp(const TuneProblem& p, std::vector<double> refs);

  int n() const { return n_design_ + n_epi_; }
  int n_design() const { return n_design_; }
  int m() const { return m_; }
  std::vector<double> lower() const;
  std::vector<double> upper() const;

  // f and g (size m) at x. False when the law is singular or the state not finite.
  bool eval(const double* x, double& f, double* g) const;
  // Also the gradient (size n) and the dense Jacobian (m × n, row-major).
  bool eval_derivatives(const double* x, double& f, double* grad, double* g, double* jac) const;

  // A starting point: design `u` (unit box) and the epigraph variables 5 % above the values
  // of their terms there. False when the design cannot be evaluated.
  bool start_point(const std::vector<double>& u, std::vector<double>& x) const;

  // The core, for T = double or ceres::Jet. `term_values` (optional) receives each objective
  // term's worst value over its rows in units of its reference (what s_j must exceed).
  template <class T>
  bool assemble(const T* x, T& f, std::vector<T>& g,
                std::vector<double>* term_values = nullptr) const;

 private:
  const TuneProblem& p_;
  std::vector<double> refs_;
  int n_design_ = 0, n_epi_ = 0, m_ = 0;
  long sample_every_ = 1;
  std::vector<double> sample_t_;  // sample times of every run
};

// Reference scales of the objective terms: their values at the baseline design (1 where
// that is zero or not finite).
std::vector<double> objective_references(const TuneProblem& p);

}  // namespace gts
