#pragma once
// Which covariance of the estimates is reported as their standard errors (uncertainty.hpp).
namespace gts {
// bootstrap: the linearised parametric bootstrap of bootstrap.hpp (encoder quantisation).
enum class CovarianceKind { robust, model, bootstrap };
const char* to_string(CovarianceKind k);
}  // namespace gts
