#pragma once
// The ideal linear response of Theorem 4: y_lin = cᵀz_lin with
//   ż_lin = A_c z_lin + b k_g r(t),  z_lin(0) = z0,
// computed exactly (matrix exponential) for piecewise-constant references (step, square,
// piecewise-constant pwl): between the reference's jumps
//   z(t) = e^{A_c (t - t_a)} (z(t_a) - z_eq) + z_eq,   z_eq = -A_c⁻¹ b k_g r.
// Other references (sine, ramp, sloped pwl) are rejected (InputError): the deviation
// y - y_lin is then measured against a numerical solution instead (not provided here).
#include <Eigen/Core>
#include <vector>

#include "sim/reference.hpp"

namespace gts {

// y_lin at the (non-decreasing) times `t`; `k` the gains, `k_g` the feedforward gain.
std::vector<double> linear_response(const Eigen::Vector4d& k, double k_g, const Eigen::Vector4d& z0,
                                    const Reference& r, const std::vector<double>& t);

// True when r is piecewise constant (linear_response applies).
bool piecewise_constant(const Reference& r);

}  // namespace gts
