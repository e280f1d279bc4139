#pragma once
// Files written by `gts simulate`: trajectory.csv, metrics.json (metrics, integrator
// statistics, rest and contact decay rates, wall time) and the four figures output, torque,
// theta and phase (PNG + .gp, drawn from trajectory.csv). Formats analysis/simulation_run.hpp.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/simulation_run.hpp"
#include "io/plot.hpp"
#include "io/problem.hpp"

namespace gts {

// The four figures of a run, all drawn from trajectory.csv.
std::vector<PlotSpec> simulate_plots(const ProblemFile& pf);

nlohmann::json simulation_metrics_json(const ProblemFile& pf, const SimulationRun& run);

// trajectory.csv and metrics.json into `dir`; returns their names.
std::vector<std::string> write_simulation_data(const std::string& dir, const ProblemFile& pf,
                                               const SimulationRun& run);

// The figures into `dir`; returns the files written (.png, or .gp without gnuplot).
std::vector<std::string> write_simulation_plots(const std::string& dir, const ProblemFile& pf);

}  // namespace gts
