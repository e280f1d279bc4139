#include "control/pole_placement.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "model/errors.hpp"

namespace gts {

Eigen::Matrix4d chain_A() {
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, 1) = A(1, 2) = A(2, 3) = 1.0;
  return A;
}
Eigen::Vector4d chain_b() { return Eigen::Vector4d(0, 0, 0, 1); }
Eigen::Vector4d chain_c() { return Eigen::Vector4d(1, 0, 0, 0); }

Eigen::Matrix4d closed_loop_matrix(const Eigen::Vector4d& k) {
  return chain_A() - chain_b() * k.transpose();
}

std::vector<std::complex<double>> closed_loop_poles(const Eigen::Vector4d& k) {
  Eigen::EigenSolver<Eigen::Matrix4d> es(closed_loop_matrix(k));
  std::vector<std::complex<double>> p(4);
  for (int i = 0; i < 4; ++i) p[i] = es.eigenvalues()[i];
  return p;
}

double feedforward_gain(const Eigen::Vector4d& k) {
  if (k[0] == 0.0) throw InputError("controller.k: k1 = 0 makes k_g = -1/(cᵀA_c⁻¹b) undefined");
  const Eigen::Matrix4d Ac = closed_loop_matrix(k);
  return -1.0 / (chain_c().dot(Ac.fullPivLu().solve(chain_b())));
}

StateFeedbackGains place_poles(const std::vector<std::complex<double>>& poles,
                               const std::string& where) {
  auto fail = [&](const std::string& msg) { throw InputError(where + ": " + msg); };
  if (poles.size() != 4) {
    std::ostringstream os;
    os << "need exactly 4 closed-loop poles (relative degree 4), got " << poles.size();
    fail(os.str());
  }
  for (const auto& p : poles) {
    if (!std::isfinite(p.real()) || !std::isfinite(p.imag())) fail("pole is not finite");
    if (p.real() >= 0.0) {
      std::ostringstream os;
      os << "pole " << p.real() << (p.imag() >= 0 ? "+" : "") << p.imag()
         << "i is not in the open left half-plane (A_c must be Hurwitz)";
      fail(os.str());
    }
  }
  // Conjugate pairing: every complex pole needs its conjugate among the others.
  std::vector<bool> used(4, false);
  for (int i = 0; i < 4; ++i) {
    if (used[i] || poles[i].imag() == 0.0) continue;
    bool found = false;
    for (int j = 0; j < 4 && !found; ++j) {
      if (j == i || used[j]) continue;
      const double tol = 1e-12 * std::max(1.0, std::abs(poles[i]));
      if (std::abs(poles[j] - std::conj(poles[i])) <= tol) {
        used[i] = used[j] = found = true;
      }
    }
    if (!found) fail("complex pole without its conjugate");
  }
  // Expand Π(s - p_i) with complex arithmetic; imaginary parts cancel for conjugate pairs.
  std::vector<std::complex<double>> c{1.0};  // highest power first
  for (const auto& p : poles) {
    std::vector<std::complex<double>> n(c.size() + 1, 0.0);
    for (size_t i = 0; i < c.size(); ++i) {
      n[i] += c[i];
      n[i + 1] -= p * c[i];
    }
    c = n;
  }
  StateFeedbackGains g;
  // c = [1, a3, a2, a1, a0] → k = [a0, a1, a2, a3].
  for (int i = 0; i < 4; ++i) g.k[i] = c[4 - i].real();
  g.k_g = feedforward_gain(g.k);
  return g;
}

}  // namespace gts
