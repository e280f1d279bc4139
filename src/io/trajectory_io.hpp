#pragma once
// trajectory.csv of `gts simulate` (DESIGN.md): a units line (io/csv.hpp), then columns
//   t [s], ref [rad], theta_l [rad], omega_l [rad/s], theta_m [rad], omega_m [rad/s],
//   theta = theta_m - N0 theta_l [rad], tau [N·m],
// then, for the PD + load observer (26), omega_m_hat [rad/s] and T_dead_hat [N·m].
// ref and tau are right-continuous (sim/simulate.hpp): with a sampled controller the tau of
// a row at a sampling instant t_k is the torque held on [t_k, t_k + T_s); at a reference
// edge a row holds the new level and the torque computed with it; the last row (t_final)
// what is in force up to the end, r(t_final⁻) and the last held torque.
#include <string>
#include <vector>

#include "io/csv.hpp"
#include "sim/simulate.hpp"

namespace gts {

// The column names written for a trajectory (with or without the observer states).
std::vector<std::string> trajectory_column_names(bool has_observer);
std::vector<CsvColumn> trajectory_columns(const Trajectory& tr, const PlantParams& p);
// Writes trajectory.csv atomically.
void write_trajectory_csv(const std::string& path, const Trajectory& tr, const PlantParams& p);

}  // namespace gts
