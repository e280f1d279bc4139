#include "io/trajectory_io.hpp"

namespace gts {

namespace {

// Name and unit of every column, in file order.
std::vector<std::pair<std::string, std::string>> trajectory_column_units(bool has_observer) {
  std::vector<std::pair<std::string, std::string>> n{
      {"t", "s"},         {"ref", "rad"},       {"theta_l", "rad"}, {"omega_l", "rad/s"},
      {"theta_m", "rad"}, {"omega_m", "rad/s"}, {"theta", "rad"},   {"tau", "N*m"}};
  if (has_observer) {
    n.emplace_back("omega_m_hat", "rad/s");
    n.emplace_back("T_dead_hat", "N*m");
  }
  return n;
}

}  // namespace

std::vector<std::string> trajectory_column_names(bool has_observer) {
  std::vector<std::string> n;
  for (const auto& c : trajectory_column_units(has_observer)) n.push_back(c.first);
  return n;
}

std::vector<CsvColumn> trajectory_columns(const Trajectory& tr, const PlantParams& p) {
  std::vector<CsvColumn> cols;
  for (const auto& [name, unit] : trajectory_column_units(tr.has_observer))
    cols.emplace_back(name, unit);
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
