#pragma once
// Plant parameters of the GTS system (1)-(2) and Table I of the paper, and the optional
// extension of issue 16 (Coulomb friction, load-encoder offset, torque constant and bias).
// The same names are used in problem files (`plant:` block), logs' metadata and reports.
//
// The extension is a tail of the same named list, so identification frees any of them by name
// like the nine: indices kNumPlantParams … kNumAllPlantParams−1. Its defaults are today's model
// (no Coulomb friction, no offset, the logged torque in N·m), and wherever a file or report
// lists the plant, the extension appears only when it differs from its default
// (plant_param_listed()), so every existing problem and result is unchanged.
//   - Coulomb friction (plant.hpp): the regularisation T_c·tanh(ω/ω_c), ω_c = coulomb_speed;
//   - delta: the logged load angle is θ_l + δ (the output equation, not the dynamics);
//   - K_t, tau_bias: the logged torque column u drives the model with K_t·u + tau_bias
//     (identify's input equation, open_loop.hpp; the sensor of `gts simulate --log` writes
//     u = (τ − tau_bias)/K_t). The simulated plant itself is driven by τ and ignores them.
#include <array>
#include <string>

namespace gts {

template <class T>
struct PlantParamsT {
  T J_m{0.01};       // motor-side moment of inertia            [kg·m²]
  T J_l{0.5};        // load-side moment of inertia             [kg·m²]
  T c_m{0.1};        // motor-side viscous friction             [N·m·s/rad]
  T c_l{0.12};       // load-side viscous friction              [N·m·s/rad]
  T N0{5.0};         // reduction ratio                          [-]
  T k_l{0.2};        // left-flank rigidity (θ ≤ -α_l)           [N·m/rad]
  T k_r{0.3};        // right-flank rigidity (θ ≥ α_r)           [N·m/rad]
  T alpha_l{0.002};  // left break point (gap half-width)      [rad]
  T alpha_r{0.001};  // right break point                      [rad]
  // --- extension (issue 16); defaults = the model above ---
  T T_cm{0.0};            // motor-side Coulomb friction torque        [N·m]
  T T_cl{0.0};            // load-side Coulomb friction torque         [N·m]
  T coulomb_speed{0.01};  // ω_c of the regularisation tanh(ω/ω_c)     [rad/s]
  T delta{0.0};           // load-encoder offset: logged θ_l + δ        [rad]
  T K_t{1.0};             // torque per unit of the logged torque u    [N·m/unit]
  T tau_bias{0.0};        // torque bias: applied τ = K_t·u + tau_bias [N·m]

  template <class U>
  PlantParamsT<U> cast() const {
    return {U(J_m),  U(J_l),           U(c_m),     U(c_l),     U(N0),
            U(k_l),  U(k_r),           U(alpha_l), U(alpha_r), U(T_cm),
            U(T_cl), U(coulomb_speed), U(delta),   U(K_t),     U(tau_bias)};
  }
};

using PlantParams = PlantParamsT<double>;

// The parameter names in a fixed order (problem files, identification, reports): the nine of
// Table I (always listed, required in a `plant:` block), then the optional extension.
constexpr int kNumPlantParams = 9;
constexpr int kNumAllPlantParams = 15;
// Index of each parameter in that order (plant_param(), plant_param_names()).
enum PlantParamIndex : int {
  kJm = 0,
  kJl = 1,
  kCm = 2,
  kCl = 3,
  kN0 = 4,
  kKl = 5,
  kKr = 6,
  kAlphaL = 7,
  kAlphaR = 8,
  kTcm = 9,
  kTcl = 10,
  kCoulombSpeed = 11,
  kDelta = 12,
  kKt = 13,
  kTauBias = 14,
};
// Whether validate() requires the parameter > 0 (inertias, ratio, rigidities, ω_c, K_t) rather
// than ≥ 0 (frictions, break points) or any sign (delta, tau_bias).
constexpr bool plant_param_must_be_positive(int index) {
  return index == kJm || index == kJl || index == kN0 || index == kKl || index == kKr ||
         index == kCoulombSpeed || index == kKt;
}
// Whether the parameter may be negative (offset and bias).
constexpr bool plant_param_is_signed(int index) { return index == kDelta || index == kTauBias; }
const std::array<std::string, kNumAllPlantParams>& plant_param_names();
// Whether a listing of the plant (files, reports, log metadata) shows parameter `index`: the
// nine always, an extension parameter when it differs from its default.
bool plant_param_listed(const PlantParams& p, int index);
double& plant_param(PlantParams& p, int index);
double plant_param(const PlantParams& p, int index);
// Index of a name in plant_param_names(), or -1.
int plant_param_index(const std::string& name);

// Throws gts::InputError naming the field and value when a parameter is non-physical:
// inertias and rigidities > 0, frictions ≥ 0, N0 > 0, break points ≥ 0, coulomb_speed > 0,
// K_t > 0, delta and tau_bias any sign, all finite.
// `where` prefixes the message (e.g. "problem.yaml: plant").
void validate(const PlantParams& p, const std::string& where = "plant");

}  // namespace gts
