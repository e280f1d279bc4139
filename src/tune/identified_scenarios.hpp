#pragma once
// Robust scenarios from an identification (gts identify's report.json): plants drawn on the
// boundary of the 95 % confidence region of the estimate,
//   {θ : (θ - θ̂)ᵀ Σ⁻¹ (θ - θ̂) = χ²_{n, 0.95}},
// where the worst cases of a robust design lie (θ = θ̂ + L u √χ², Σ = L Lᵀ, u uniform on the unit
// sphere, from a seeded generator). Σ = D C D from the report's standard deviations D and
// correlation matrix C of the free parameters; the other parameters stay at the identified plant.
#include <string>
#include <vector>

#include "model/plant_params.hpp"

namespace gts {

struct IdentifiedUncertainty {
  PlantParams plant;                      // the identified plant (θ̂ and the fixed parameters)
  std::vector<std::string> names;         // free parameters, plant_param_names() spelling
  std::vector<double> std;                // their standard deviations
  std::vector<std::vector<double>> corr;  // their correlation matrix (n × n)
};

// χ²_{n, 0.95}, the 95 % quantile of the chi-square distribution with n = 1..9 degrees of freedom.
double chi2_95(int n);

// `count` plants on the 95 % boundary (seeded). Throws InputError (naming `where`) when the
// covariance is not positive definite or a drawn plant is not physical (a gap below zero).
std::vector<PlantParams> identified_plants(const IdentifiedUncertainty& u, int count,
                                           unsigned long seed, const std::string& where);

}  // namespace gts
