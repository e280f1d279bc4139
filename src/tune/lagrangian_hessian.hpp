#pragma once
// Hessian of the Lagrangian of the smooth NLP (tune/smooth_nlp.hpp) for Ipopt's exact-Hessian
// mode (solver.hessian = exact_fd):
//
//   L(x) = σ f(x) + Σ_i λ_i g_i(x),   ∇L(x) = σ ∇f(x) + J(x)ᵀ λ
//
// ∇L comes from the exact forward-sensitivity derivatives (SmoothNlp::eval_derivatives);
// the Hessian is its central difference, column by column, symmetrised:
//
//   H_·j ≈ (∇L(x + h_j e_j) - ∇L(x - h_j e_j)) / (2 h_j),   H ← (H + Hᵀ)/2
//
// 2n derivative evaluations (n ≤ 7 here: design variables and epigraph variables), side by
// side on the cores (model/parallel.hpp; bit-identical on any thread count).
// Step h_j = rel_step · max(1, |x_j|) (rel_step = 1e-4 by default), rounded to a
// representable difference. Why 1e-4: the error of the quotient is h²/6 ∇⁴L (truncation) plus
// δ/h with δ the absolute noise of ∇L. In exact arithmetic ∇L is exact to ~1e-16, but the
// closed-form rest rows carry an inner difference quotient in θ whose rounding leaves ~1e-9
// (relative) noise in their derivatives (tests [gradient]); with δ ≈ 1e-9 |∇L| the optimum h
// is (3δ/|∇⁴L|)^(1/3) ≈ 1e-3 to 1e-4 for the unit-box variables, and h = 1e-4 keeps the
// truncation of the strongly curved tail rows (curvature resolved over ~1e-3 of the box)
// at a few percent at most. The test [hessian] measures the agreement with an independent
// second difference of the Lagrangian value.
#include <vector>

#include "tune/smooth_nlp.hpp"

namespace gts {

// Lagrangian value σ f(x) + λᵀ g(x). False when the NLP cannot be evaluated at x.
bool lagrangian_value(const SmoothNlp& nlp, const double* x, double sigma, const double* lambda,
                      double& value);

// ∇L(x) (size n). False when the NLP cannot be evaluated at x.
bool lagrangian_gradient(const SmoothNlp& nlp, const double* x, double sigma, const double* lambda,
                         double* grad);

// The dense lower triangle of ∇²L(x), packed by rows: entry (i, j), j ≤ i, at i(i+1)/2 + j
// (the order of Ipopt's sparsity pattern in the adapter). False when any evaluation fails.
bool lagrangian_hessian_fd(const SmoothNlp& nlp, const double* x, double sigma,
                           const double* lambda, double* hessian_lower, double rel_step = 1e-4);

}  // namespace gts
