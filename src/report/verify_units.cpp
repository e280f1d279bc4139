#include "report/verify_units.hpp"

#include <map>

namespace gts {

std::string verify_column_unit(const std::string& column) {
  static const std::map<std::string, std::string> units = {
      // hunting_runs, contact_rate_vs_stiffness
      {"theta_l0", "rad"},
      {"omega_l0", "rad/s"},
      {"theta_m0", "rad"},
      {"omega_m0", "rad/s"},
      {"tail_load_motion", "rad"},
      {"final_error", "rad"},
      {"limit_cycle", "1"},
      {"at_rest", "1"},
      {"stiffness_fraction", "1"},
      {"stiffness", "N*m/rad"},
      {"slowest_decay_rate", "1/s"},
      // eta_sup_vs_rho, iota_range_vs_rho, eta_vs_theta(_zoom): η is a torque, ι a stiffness
      {"rho", "1/(N*m)"},
      {"theta", "rad"},
      {"theta_at", "rad"},
      {"eta", "N*m"},
      {"sup_abs_eta", "N*m"},
      {"minus_sup_abs_eta", "N*m"},
      {"eta_at_alpha_r", "N*m"},
      {"eta_at_minus_alpha_l", "N*m"},
      {"paper8_lower_printed", "N*m"},
      {"paper8_upper_printed", "N*m"},
      {"paper8_lower_repaired", "N*m"},
      {"paper8_upper_repaired", "N*m"},
      {"paper8_max_abs", "N*m"},
      {"ln2_over_rho", "N*m"},
      {"iota_inf", "N*m/rad"},
      {"iota_sup", "N*m/rad"},
      {"k_m", "N*m/rad"},
      {"k_M", "N*m/rad"},
      {"k_l_plus_k_r", "N*m/rad"},
      // sigma_bound_vs_rho, sigma_measured_scenarios: norms of σ
      {"paper_sigma_star_over_rho_abs", "mixed"},
      {"corrected_lemma1", "mixed"},
      {"sup_theta_norm_sigma", "mixed"},
      {"sup_t_norm_sigma", "mixed"},
      {"paper_abs", "mixed"},
      // steady_state_vs_rho, design_bound_vs_rho, scenario_bounds
      {"worst_equilibrium_error", "rad"},
      {"equilibrium_error_min", "rad"},
      {"equilibrium_error_max", "rad"},
      {"simulated_final_error", "rad"},
      {"abs_simulated_final_error", "rad"},
      {"torque_peak_step", "N*m"},
      {"torque_peak_square", "N*m"},
      {"deviation_bound", "rad"},
      {"deviation_bound_posterior", "rad"},
      {"deviation_simulated", "rad"},
      {"output_bound", "rad"},
      {"y_inf_simulated", "rad"},
      {"paper22", "rad"},
      {"paper22_abs_sigma", "rad"},
      {"id", "1"},
      {"status_ok", "1"},
      {"ratio_deviation", "1"},
      {"ratio_output", "1"},
      {"ratio_paper22_abs", "1"},
  };
  const auto it = units.find(column);
  return it == units.end() ? "" : it->second;
}

}  // namespace gts
