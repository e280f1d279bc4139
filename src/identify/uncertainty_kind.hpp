#pragma once
// Which covariance of the estimates is reported as their standard errors (uncertainty.hpp).
namespace gts {
// bootstrap: the linearised parametric bootstrap of bootstrap.hpp (encoder quantisation).
// max: per parameter the larger of the robust and the model standard error, with the robust
// correlation (C = D R_robust D, D = diag max(σ_robust, σ_model)): the hedge against the
// sandwich's small-sample downward bias recommended by Angrist & Pischke, Mostly Harmless
// Econometrics (2009), §8.1 (results/identification/realistic: the Coulomb frictions' robust
// std is 1.35× too small over 30 seeds, their model one is not).
enum class CovarianceKind { robust, model, bootstrap, max };
const char* to_string(CovarianceKind k);
}  // namespace gts
