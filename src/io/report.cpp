#include "io/report.hpp"

#include <cmath>

#include "io/files.hpp"
#include "io/output_folder.hpp"

namespace gts {

nlohmann::json json_number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json json_number(const std::optional<double>& v) {
  return v ? json_number(*v) : nlohmann::json(nullptr);
}

nlohmann::json integrator_stats_json(const IntegratorStats& s) {
  return {{"steps_accepted", s.steps_accepted}, {"steps_rejected", s.steps_rejected},
          {"rhs_evals", s.rhs_evals},           {"events", s.events},
          {"steps_stiff", s.steps_stiff},       {"switches", s.switches},
          {"t_end", json_number(s.t_end)}};
}

nlohmann::json limit_cycle_json(const LimitCycle& lc) {
  return {{"detected", lc.detected},
          {"period", lc.detected ? json_number(lc.period) : nlohmann::json(nullptr)},
          {"amplitude_y", json_number(lc.amplitude_y)},
          {"amplitude_theta", json_number(lc.amplitude_theta)},
          {"cycles", lc.cycles}};
}

nlohmann::json metrics_json(const Metrics& m, const IntegratorStats& s,
                            const std::string& problem) {
  nlohmann::json j;
  j["problem"] = problem;
  j["status"] = to_string(m.status);
  j["message"] = m.message;
  j["final_error"] = json_number(m.final_error);
  j["steady_state_error_worst"] = json_number(m.steady_state_error_worst);
  j["theta_worst"] =
      m.steady_state_error_worst ? json_number(m.theta_worst) : nlohmann::json(nullptr);
  j["torque_peak"] = json_number(m.torque_peak);
  j["overshoot"] = json_number(m.overshoot);
  j["rise_time"] = json_number(m.rise_time);
  j["settling_time"] = json_number(m.settling_time);
  j["peak_deviation"] = json_number(m.peak_deviation);
  j["iae"] = json_number(m.iae);
  j["contact_switches"] = m.contact_switches;
  j["impact_speed_max"] = json_number(m.impact_speed_max);
  j["window_error"] = nlohmann::json::array();
  for (const auto& w : m.window_error)
    j["window_error"].push_back({{"t_a", w.t_a}, {"t_b", w.t_b}, {"value", json_number(w.value)}});
  j["error_at"] = nlohmann::json::array();
  for (const auto& e : m.error_at)
    j["error_at"].push_back({{"t", e.t}, {"value", json_number(e.value)}});
  j["time_to_rest"] = json_number(m.time_to_rest);
  j["limit_cycle"] = limit_cycle_json(m.limit_cycle);
  j["integrator"] = integrator_stats_json(s);
  return j;
}

void write_json(const std::string& path, const nlohmann::json& j) {
  if (j.is_object() && !(j.contains("run_id") && j.contains("schema_version"))) {
    nlohmann::json k = j;
    if (!k.contains("run_id")) k["run_id"] = run_id();  // every report names its run
    if (!k.contains("schema_version")) k["schema_version"] = kReportSchemaVersion;
    write_file_atomic(path, k.dump(2) + "\n");
    return;
  }
  write_file_atomic(path, j.dump(2) + "\n");
}

}  // namespace gts
