#include "io/bound_json.hpp"

#include "io/report.hpp"

namespace gts {

namespace {
template <class V>
nlohmann::json arr(const V& v, int n) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < n; ++i) a.push_back(json_number(v[i]));
  return a;
}
}  // namespace

nlohmann::json theorem4_bound_json(const Theorem4Bound& b) {
  nlohmann::json j;
  j["status"] = to_string(b.status);
  j["message"] = b.message;
  j["applicable"] = b.applicable;
  j["not_applicable_reason"] = b.not_applicable_reason;
  j["law_may_be_singular"] = b.law_may_be_singular;
  j["rho"] = json_number(b.rho);
  j["k"] = arr(b.k, 4);
  j["k_g"] = json_number(b.k_g);
  j["r_inf_norm"] = json_number(b.r_inf_norm);
  j["z0"] = arr(b.z0, 4);
  j["sup_eta"] = json_number(b.sup_eta);
  j["iota_inf"] = json_number(b.iota_inf);
  j["iota_sup"] = json_number(b.iota_sup);
  j["sigma_sup"] = arr(b.sigma_sup, 4);
  j["sigma_norm_sup"] = json_number(b.sigma_norm_sup);
  j["l1_Hb"] = json_number(b.l1_Hb);
  j["l1_sHb"] = json_number(b.l1_sHb);
  j["l1_H"] = arr(b.l1_H, 4);
  j["free_response_sup"] = json_number(b.free_response_sup);
  j["forced_bound"] = json_number(b.forced_bound);
  j["deviation_bound"] = json_number(b.deviation_bound);
  j["output_bound"] = json_number(b.output_bound);
  j["paper_sigma_star"] = json_number(b.paper_sigma_star);
  j["paper_rho_in"] = json_number(b.paper_rho_in);
  j["paper_bound_22"] = json_number(b.paper_bound_22);
  j["paper_bound_22_abs_sigma"] = json_number(b.paper_bound_22_abs_sigma);
  return j;
}

}  // namespace gts
