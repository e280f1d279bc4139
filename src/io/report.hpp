#pragma once
// metrics.json of `gts simulate`: the Metrics of analysis/metrics.hpp and the integrator
// statistics as JSON (snake_case keys, SI units; overshoot in %). Metrics that are not
// defined for a run (step metrics of a non-constant reference, a limit-cycle period when
// none was detected, any non-finite number) are null.
//
// Keys: problem, status, message, final_error, steady_state_error_worst, theta_worst,
// torque_peak, overshoot, rise_time, settling_time, peak_deviation, iae, contact_switches,
// impact_speed_max, limit_cycle {detected, period, amplitude_y, amplitude_theta, cycles},
// integrator {steps_accepted, steps_rejected, rhs_evals, events, steps_stiff, switches,
// t_end}.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "analysis/metrics.hpp"

namespace gts {

// A finite number, or null.
nlohmann::json json_number(double v);
nlohmann::json json_number(const std::optional<double>& v);

nlohmann::json integrator_stats_json(const IntegratorStats& s);
nlohmann::json limit_cycle_json(const LimitCycle& lc);
nlohmann::json metrics_json(const Metrics& m, const IntegratorStats& s, const std::string& problem);

// The version of the JSON reports' layout (report.json, metrics.json, verification.json,
// runs.json, monte_carlo.json, ...): every report gts writes carries it as "schema_version".
// Raise it when a key is renamed, removed or changes meaning (new keys need no raise).
constexpr int kReportSchemaVersion = 1;

// Writes `j` (2-space indented, trailing newline) atomically. An object gets the run's
// "run_id" (io/output_folder.hpp) and "schema_version" (kReportSchemaVersion) unless it has
// them.
void write_json(const std::string& path, const nlohmann::json& j);

}  // namespace gts
