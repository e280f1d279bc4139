#include "identify/input_interpolation.hpp"

#include <Eigen/Dense>

namespace gts {

const char* to_string(InputHold h) {
  switch (h) {
    case InputHold::zoh:
      return "zoh";
    case InputHold::linear:
      return "linear";
    case InputHold::cubic:
      return "cubic";
  }
  return "?";
}

TorquePiece torque_piece(const std::vector<double>& t, const std::vector<double>& tau,
                         std::size_t k, InputHold hold) {
  TorquePiece p;
  p.c[0] = tau[k];
  if (hold == InputHold::zoh) return p;
  const double h = t[k + 1] - t[k];
  if (hold == InputHold::linear || t.size() < 4) {
    p.c[1] = (tau[k + 1] - tau[k]) / h;
    return p;
  }
  // Four nodes around the interval; in the scaled time σ = s/h the Vandermonde system is well
  // conditioned (nodes near −1, 0, 1, 2), then c_j = a_j / h^j.
  std::size_t first = k == 0 ? 0 : k - 1;
  if (first + 3 >= t.size()) first = t.size() - 4;
  Eigen::Matrix4d V;
  Eigen::Vector4d y;
  for (int i = 0; i < 4; ++i) {
    const double sig = (t[first + i] - t[k]) / h;
    V(i, 0) = 1.0;
    V(i, 1) = sig;
    V(i, 2) = sig * sig;
    V(i, 3) = sig * sig * sig;
    y[i] = tau[first + i];
  }
  const Eigen::Vector4d a = V.partialPivLu().solve(y);
  double hj = 1.0;
  for (int j = 0; j < 4; ++j, hj *= h) p.c[j] = a[j] / hj;
  return p;
}

}  // namespace gts
