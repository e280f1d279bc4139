#pragma once
// JSON of the Theorem-4 bound of one design (analysis/theorem4_bounds.hpp), for
// `gts verify` and for `gts tune` to report the bound of each design it writes.
// Keys (SI units): status, message, applicable, not_applicable_reason, law_may_be_singular,
// rho, k, k_g, r_inf_norm, z0, sup_eta, iota_inf, iota_sup, sigma_sup, sigma_norm_sup,
// l1_Hb, l1_sHb, l1_H, free_response_sup, forced_bound, deviation_bound, output_bound,
// paper_sigma_star, paper_rho_in, paper_bound_22, paper_bound_22_abs_sigma.
#include <nlohmann/json.hpp>

#include "analysis/theorem4_bounds.hpp"

namespace gts {

nlohmann::json theorem4_bound_json(const Theorem4Bound& b);

}  // namespace gts
