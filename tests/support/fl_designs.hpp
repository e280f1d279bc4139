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
  if (zeta < 1)
    return {{-zeta * wn, wn * std::sqrt(1 - zeta * zeta)},
            {-zeta * wn, -wn * std::sqrt(1 - zeta * zeta)}};
  const double s = std::sqrt(zeta * zeta - 1);
  return {-wn * (zeta - s), -wn * (zeta + s)};
}

// The NLopt design of tune_paper in the tail_motion formulation (results/tuning/tail_motion,
// 6.07e-6 rad, 126× below the paper): it comes to rest from the paper's x0 but hunts, a limit
// cycle, from other initial states (contact_decay_rate < 0).
inline ControllerSpec tail_design() {
  return fl_design(2.2211858049604354, {{-2.0086276144134385, 3.3017168880480052},
                                        {-2.0086276144134385, -3.3017168880480052},
                                        -1.5493221332831724,
                                        -3.322913978886338});
}

// A design of similar error stable against every contact stiffness (contact_decay_rate > 0).
inline ControllerSpec contact_stable_design() {
  std::vector<std::complex<double>> p = pole_pair(4.685, 0.365), q = pole_pair(1.121, 2.126);
  p.insert(p.end(), q.begin(), q.end());
  return fl_design(0.442, p);
}

}  // namespace gts::test
