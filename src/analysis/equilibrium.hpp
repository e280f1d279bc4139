#pragma once
// Equilibrium-set analysis for a constant reference r on the hard plant (2).
//
// At rest (ω_l = ω_m = 0) the load equation gives N0 Dead[θ] = 0, so θ ∈ [-α_l, α_r],
// and the motor equation gives τ = Dead[θ] = 0. Every θ in the gap is an equilibrium:
// for each θ the output y*(θ) solves τ(y; θ, r) = 0. For the FL laws (derived and
// printed) and PD, τ is affine in y = z1 at fixed θ and zero velocities, so y* follows
// from two evaluations of the law; the steady-state error is e(θ) = r - y*(θ).
// (For PD + observer, T̂ = τ = 0 at rest, so e ≡ 0 as for PD.)
#include <vector>

#include "sim/simulate.hpp"

namespace gts {

// r - y*(θ) for one θ in [-α_l, α_r]. Returns NaN when the law is singular there.
double equilibrium_error(double theta, double r, const PlantParams& p, const ControllerSpec& c);

struct EquilibriumSet {
  std::vector<double> theta;  // grid over [-α_l, α_r]
  std::vector<double> error;  // e(θ) = r - y*(θ) on the grid          [rad]
  double worst = 0.0;         // max |e| over the whole interval (grid + refinement) [rad]
  double theta_worst = 0.0;   // where the worst case occurs           [rad]
  bool singular = false;      // the law is singular somewhere in the gap
};

// e(θ) on `n` points and its worst case, refined by golden-section search around the
// best grid point (e is smooth in θ).
EquilibriumSet equilibrium_set(double r, const PlantParams& p, const ControllerSpec& c,
                               int n = 401);
// Model mismatch: the gap [-α_l, α_r] is the plant's (`p`), the law is evaluated with the
// controller's model `law_p` (SimulationProblem::law_plant).
EquilibriumSet equilibrium_set(double r, const PlantParams& p, const PlantParams& law_p,
                               const ControllerSpec& c, int n = 401);

}  // namespace gts
