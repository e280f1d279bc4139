#include "io/trajectory_io.hpp"

namespace gts {

std::vector<std::string> trajectory_column_names(bool has_observer) {
  std::vector<std::string> n{"t",       "ref",     "theta_l", "omega_l",
                             "theta_m", "omega_m", "theta",   "tau"};
  if (has_observer) {
    n.emplace_back("omega_m_hat");
    n.emplace_back("T_dead_hat");
  }
  return n;
}

std::vector<CsvColumn> trajectory_columns(const Trajectory& tr, const PlantParams& p) {
  const auto names = trajectory_column_names(tr.has_observer);
  std::vector<CsvColumn> cols;
  for (const auto& n : names) cols.push_back({n, {}});
  const size_t n = tr.t.size();
  for (auto& c : cols) c.values.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const auto& x = tr.x[i];
    cols[0].values.push_back(tr.t[i]);
    cols[1].values.push_back(tr.ref[i]);
    cols[2].values.push_back(x[0]);
    cols[3].values.push_back(x[1]);
    cols[4].values.push_back(x[2]);
    cols[5].values.push_back(x[3]);
    cols[6].values.push_back(tr.theta(i, p.N0));
    cols[7].values.push_back(tr.tau[i]);
    if (tr.has_observer) {
      cols[8].values.push_back(x[4]);
      cols[9].values.push_back(x[5]);
    }
  }
  return cols;
}

void write_trajectory_csv(const std::string& path, const Trajectory& tr, const PlantParams& p) {
  write_csv(path, trajectory_columns(tr, p));
}

}  // namespace gts
