#pragma once
// Controllers of the derived FL law (17) with pole placement (21) for the tune tests.
#include <cmath>
#include <complex>
#include <vector>

#include "control/controller.hpp"
#include "control/pole_placement.hpp"

namespace gts::test {

// The law with soft degree ϱ and closed-loop poles `poles`.
inline ControllerSpec fl_design(double rho, std::vector<std::complex<double>> poles) {
  ControllerSpec spec;
  spec.type = ControllerType::fl;
  spec.rho = rho;
  spec.poles = poles;
  spec.gains = place_poles(poles);
  return spec;
}

// The roots of s² + 2ζω_n s + ω_n² (ζ ≥ 1: two real poles).
inline std::vector<std::complex<double>> pole_pair(double wn, double zeta) {
  if (zeta < 1) return {{-zeta * wn, wn * std::sqrt(1 - zeta * zeta)}, {-zeta * wn, -wn * std::sqrt(1 - zeta * zeta)}};
  const double s = std::sqrt(zeta * zeta - 1);
  return {-wn * (zeta - s), -wn * (zeta + s)};
}

}  // namespace gts::test
