#pragma once
// Plant parameters of the GTS system (1)-(2) and Table I of the paper.
// The same names are used in problem files (`plant:` block), logs' metadata and reports.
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

  template <class U>
  PlantParamsT<U> cast() const {
    return {U(J_m), U(J_l), U(c_m), U(c_l), U(N0), U(k_l), U(k_r), U(alpha_l), U(alpha_r)};
  }
};

using PlantParams = PlantParamsT<double>;

// The nine parameter names in a fixed order (problem files, identification, reports).
constexpr int kNumPlantParams = 9;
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
};
// Whether validate() requires the parameter > 0 (inertias, ratio, rigidities) rather than
// ≥ 0 (frictions, break points).
constexpr bool plant_param_must_be_positive(int index) {
  return index == kJm || index == kJl || index == kN0 || index == kKl || index == kKr;
}
const std::array<std::string, kNumPlantParams>& plant_param_names();
double& plant_param(PlantParams& p, int index);
double plant_param(const PlantParams& p, int index);
// Index of a name in plant_param_names(), or -1.
int plant_param_index(const std::string& name);

// Throws gts::InputError naming the field and value when a parameter is non-physical:
// inertias and rigidities > 0, frictions ≥ 0, N0 > 0, break points ≥ 0, all finite.
// `where` prefixes the message (e.g. "problem.yaml: plant").
void validate(const PlantParams& p, const std::string& where = "plant");

}  // namespace gts
