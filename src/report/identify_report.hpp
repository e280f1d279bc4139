#pragma once
// Output files of `gts identify` (cli/cmd_identify.cpp): identified.yaml, report.json, the fit
// CSVs and plots of each log, and the Monte Carlo summary of a synthetic study.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "identify/identify.hpp"
#include "identify/monte_carlo.hpp"
#include "io/identify_problem.hpp"
#include "io/synthetic_experiment.hpp"

namespace gts {

std::string g6(double v);  // 6 significant digits

// A `plant:` problem file usable by `gts simulate` and `gts tune`, with the estimates and
// their intervals in comments.
std::string identified_yaml(const IdentifyProblem& pb, const IdentifyResult& r);

// report.json. `truth` (synthetic experiments) adds estimates.<name>.{truth, error, z}.
nlohmann::json identify_report_json(const IdentifyProblem& pb, const IdentifyResult& r,
                                    const std::vector<std::string>& fit_files,
                                    const PlantParams* truth);

// fit_<k>.csv / validate_<k>.csv with their plots (unless no_plots); appends the file names
// written to `written`, returns the CSV names in the order of r.fits.
std::vector<std::string> write_fit_outputs(const std::string& out,
                                           const std::vector<ExperimentLog>& logs,
                                           const std::vector<ExperimentLog>& held,
                                           const IdentifyResult& r, bool no_plots,
                                           std::vector<std::string>& written);

// monte_carlo.csv (one row per seed), monte_carlo.json (per parameter: truth, mean, spread,
// mean std, spread/std, 95 % coverage, largest relative error) and monte_carlo.png (z-scores
// per seed against ±1.96). Returns the summary JSON.
nlohmann::json write_monte_carlo(const std::string& out, const PlantParams& truth,
                                 const std::vector<MonteCarloRun>& runs, bool no_plots,
                                 std::vector<std::string>& written);

// Everything `gts identify` writes into `dir`: identified.yaml, report.json, problem.yaml
// (`problem_yaml`: the problem as run), the fits of write_fit_outputs, and for a synthetic
// study (`train`, `heldout` may be null) logs/train.csv, logs/validate.csv and the Monte Carlo
// summary. Returns the file names written.
std::vector<std::string> write_identify_outputs(
    const std::string& dir, const IdentifyProblem& pb, const std::string& problem_yaml,
    const std::vector<ExperimentLog>& logs, const std::vector<ExperimentLog>& held,
    const IdentifyResult& r, const std::vector<MonteCarloRun>& mc, const SimulatedExperiment* train,
    const SimulatedExperiment* heldout, bool no_plots);

}  // namespace gts
