#pragma once
// Pole placement for the linearised chain of integrators (18),(21):
//   A_c = A - b kᵀ is the companion matrix with characteristic polynomial
//   s⁴ + k4 s³ + k3 s² + k2 s + k1,  so k = coefficients of Π(s - p_i) (lowest first),
//   and the feedforward gain k_g = -1/(cᵀ A_c⁻¹ b) = k1 (unit DC gain from r to y).
#include <Eigen/Core>
#include <complex>
#include <vector>

namespace gts {

struct StateFeedbackGains {
  Eigen::Vector4d k = Eigen::Vector4d::Zero();  // u = -kᵀz + k_g r
  double k_g = 0.0;
};

// Throws InputError (naming `where`) unless there are exactly 4 poles, every pole has a
// negative real part, and complex poles come in conjugate pairs.
StateFeedbackGains place_poles(const std::vector<std::complex<double>>& poles,
                               const std::string& where = "controller.poles");

// k_g = -1/(cᵀ(A - b kᵀ)⁻¹ b) for arbitrary k (throws InputError when k1 = 0).
double feedforward_gain(const Eigen::Vector4d& k);

// The chain-of-integrators A, b, c of (18) and A_c = A - b kᵀ.
Eigen::Matrix4d chain_A();
Eigen::Vector4d chain_b();
Eigen::Vector4d chain_c();
Eigen::Matrix4d closed_loop_matrix(const Eigen::Vector4d& k);

// Eigenvalues of A_c (for checks and reports).
std::vector<std::complex<double>> closed_loop_poles(const Eigen::Vector4d& k);

}  // namespace gts
