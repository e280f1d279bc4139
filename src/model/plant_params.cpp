#include "model/plant_params.hpp"

#include <cmath>
#include <sstream>

#include "model/errors.hpp"

namespace gts {

const std::array<std::string, kNumAllPlantParams>& plant_param_names() {
  static const std::array<std::string, kNumAllPlantParams> names = {
      "J_m",     "J_l",  "c_m",  "c_l",           "N0",    "k_l", "k_r",     "alpha_l",
      "alpha_r", "T_cm", "T_cl", "coulomb_speed", "delta", "K_t", "tau_bias"};
  return names;
}

static double* field(PlantParams& p, int i) {
  double* f[kNumAllPlantParams] = {&p.J_m,  &p.J_l,           &p.c_m,     &p.c_l,     &p.N0,
                                   &p.k_l,  &p.k_r,           &p.alpha_l, &p.alpha_r, &p.T_cm,
                                   &p.T_cl, &p.coulomb_speed, &p.delta,   &p.K_t,     &p.tau_bias};
  return (i >= 0 && i < kNumAllPlantParams) ? f[i] : nullptr;
}

bool plant_param_listed(const PlantParams& p, int index) {
  static const PlantParams defaults;
  return index < kNumPlantParams || plant_param(p, index) != plant_param(defaults, index);
}

double& plant_param(PlantParams& p, int index) { return *field(p, index); }
double plant_param(const PlantParams& p, int index) {
  return *field(const_cast<PlantParams&>(p), index);
}

int plant_param_index(const std::string& name) {
  const auto& n = plant_param_names();
  for (int i = 0; i < kNumAllPlantParams; ++i)
    if (n[i] == name) return i;
  return -1;
}

void validate(const PlantParams& p, const std::string& where) {
  auto fail = [&](const std::string& name, double v, const char* rule) {
    std::ostringstream os;
    os.precision(17);
    os << where << "." << name << " = " << v << ": " << rule;
    throw InputError(os.str());
  };
  for (int i = 0; i < kNumAllPlantParams; ++i) {
    const double v = plant_param(p, i);
    if (!std::isfinite(v)) fail(plant_param_names()[i], v, "must be finite");
  }
  if (p.J_m <= 0) fail("J_m", p.J_m, "inertia must be > 0 kg·m²");
  if (p.J_l <= 0) fail("J_l", p.J_l, "inertia must be > 0 kg·m²");
  if (p.c_m < 0) fail("c_m", p.c_m, "friction must be ≥ 0 N·m·s/rad");
  if (p.c_l < 0) fail("c_l", p.c_l, "friction must be ≥ 0 N·m·s/rad");
  if (p.N0 <= 0) fail("N0", p.N0, "reduction ratio must be > 0");
  if (p.k_l <= 0) fail("k_l", p.k_l, "rigidity must be > 0 N·m/rad");
  if (p.k_r <= 0) fail("k_r", p.k_r, "rigidity must be > 0 N·m/rad");
  if (p.alpha_l < 0) fail("alpha_l", p.alpha_l, "break point must be ≥ 0 rad");
  if (p.alpha_r < 0) fail("alpha_r", p.alpha_r, "break point must be ≥ 0 rad");
  if (p.T_cm < 0) fail("T_cm", p.T_cm, "Coulomb friction must be ≥ 0 N·m");
  if (p.T_cl < 0) fail("T_cl", p.T_cl, "Coulomb friction must be ≥ 0 N·m");
  if (p.coulomb_speed <= 0)
    fail("coulomb_speed", p.coulomb_speed, "regularisation speed must be > 0 rad/s");
  if (p.K_t <= 0) fail("K_t", p.K_t, "torque constant must be > 0");
}

const char* to_string(Status s) {
  switch (s) {
    case Status::ok:
      return "ok";
    case Status::step_size_underflow:
      return "step_size_underflow";
    case Status::max_steps_exceeded:
      return "max_steps_exceeded";
    case Status::non_finite_state:
      return "non_finite_state";
    case Status::controller_singular:
      return "controller_singular";
    case Status::not_converged:
      return "not_converged";
    case Status::infeasible:
      return "infeasible";
    case Status::not_identifiable:
      return "not_identifiable";
    case Status::interrupted:
      return "interrupted";
    case Status::diverged:
      return "diverged";
    case Status::failed:
      return "failed";
  }
  return "unknown";
}

}  // namespace gts
