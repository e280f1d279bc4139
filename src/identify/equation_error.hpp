#pragma once
// Equation-error fit: the default initial guesses of the output-error fit.
//
// Speeds and accelerations come from local quadratic regression of the encoders
// (signal_estimates.hpp) over the window of ±5 … ±160 samples that gives the smallest RMS
// residual of the summed equation below (its free parameters fitted for each window; at the
// given values a wrong guess would dominate the residual). Adding the two equations of (1)
// eliminates the transmission torque:
//   τ = J_m ω̇_m + c_m ω_m + (J_l ω̇_l + c_l ω_l)/N0,
// linear in the free ones among J_m, c_m, J_l, c_l (N0 at its given value): least squares.
// The transmission torque is then estimated from both sides,
//   D̂ = ½[(τ − J_m ω̇_m − c_m ω_m) + (J_l ω̇_l + c_l ω_l)/N0],
// and each flank of (2) is a straight line in θ = θ_m − N0 θ_l: on samples with
// D̂ > δ (δ = 10 % of the 99th percentile of |D̂|), D̂ = k_r θ − k_r α_r; on D̂ < −δ, D̂ = k_l θ + k_l
// α_l (least squares for slope and intercept). A flank with fewer than 20 such samples is left
// unestimated (its parameters keep their given values). The extension of issue 16 (Coulomb
// friction, offset δ, K_t, tau_bias) enters at its given values and is not estimated here:
// τ is K_t·u + tau_bias, θ_l the logged one − δ, and the Coulomb torques are subtracted.
#include <array>
#include <string>
#include <vector>

#include "identify/experiment.hpp"
#include "model/plant_params.hpp"

namespace gts {

struct EquationErrorFit {
  PlantParams plant;                                 // given values, free ones replaced
  std::array<bool, kNumAllPlantParams> estimated{};  // which parameters the fit produced
  std::string note;                                  // what could not be estimated and why
};

EquationErrorFit equation_error_fit(const std::vector<ExperimentLog>& logs,
                                    const PlantParams& given,
                                    const std::array<bool, kNumAllPlantParams>& free);

}  // namespace gts
