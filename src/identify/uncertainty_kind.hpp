#pragma once
// Which covariance of the estimates is reported as their standard errors (uncertainty.hpp).
namespace gts {
enum class CovarianceKind { robust, model };
const char* to_string(CovarianceKind k);
}  // namespace gts
