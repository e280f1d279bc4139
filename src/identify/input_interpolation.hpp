#pragma once
// The logged torque between two samples, as the open-loop plant (14) sees it during
// identification. On the interval t_k ≤ t ≤ t_{k+1}, with local time s = t − t_k,
//   zoh:    τ(s) = τ_k                                  (a digital drive's held command)
//   linear: τ(s) = τ_k + (τ_{k+1} − τ_k) s / h_k           (a continuous signal, 2nd order)
//   cubic:  the cubic through the four samples k−1 … k+2 (shifted inwards at the log's ends;
//           linear when the log has fewer than four samples): a continuous signal, 4th order.
// For a sinusoid of angular frequency ω sampled every h, the largest interpolation error is
// (ωh)²/8 of the amplitude for linear and ≈ (3/128)(ωh)⁴ for cubic in the middle interval: at
// 270 Hz sampled at 2 kHz (ωh = 0.85) 9 % against 1.2 % — the drive-train ringing a stiff gear's
// torque carries (results/identification/README.md, the stiff gear).
#include <cstddef>
#include <vector>

namespace gts {

enum class InputHold { zoh, linear, cubic };

const char* to_string(InputHold h);

// τ(s) = c[0] + s (c[1] + s (c[2] + s c[3])) on one log interval.
struct TorquePiece {
  double c[4] = {0, 0, 0, 0};
  template <class S>
  S at(const S& s) const {
    return S(c[0]) + s * (c[1] + s * (c[2] + s * c[3]));
  }
};

// The piece on [t[k], t[k+1]] (k + 1 < t.size()).
TorquePiece torque_piece(const std::vector<double>& t, const std::vector<double>& tau,
                         std::size_t k, InputHold hold);

}  // namespace gts
