#pragma once
// Result files of `gts tune` (all written atomically into the output folder):
//   design.yaml   a complete `gts simulate` problem (nominal plant, the first scenario's
//                 initial state, the reference, the simulation options) whose controller
//                 block is the tuned design: type, rho, poles ({re, im} = the pair re ± im·i),
//                 and k, k_g (consistent with the poles; the simulate parser checks them)
//   report.json   status, objective, every metric (worst case and per scenario), constraint
//                 margins, solver, iterations, evaluations, wall_time, seed, the baseline
//                 (paper's) design on the same spec, and a long-horizon rest check
//   tuned.csv, baseline.csv   trajectories (nominal scenario) of the tuned and baseline designs
//   response.png (+ .gp)      tuned against baseline: output, |r - y| (log), torque
//   scenarios.csv, scenarios.png (+ .gp)   with several scenarios: every scenario's |r - y|
//   scenarios/<name>.yaml   with several scenarios: one gts simulate problem per scenario
// and, for the Pareto sweep (--pareto):
//   pareto.csv    one row per torque level: limit, status, torque_peak, objective,
//                 steady_state_error_worst, settling_time, dominated, rho, poles
//   pareto.png (+ .gp), pareto/point_NN.yaml (a gts simulate problem per point), report.json
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tune/tune_outcome.hpp"

namespace gts {

// design.yaml text for design `d` of problem `p` (scenario 0's initial state).
std::string design_yaml(const TuneProblem& p, const Design& d, const std::string& name,
                        const std::string& comment);

nlohmann::json design_json(const TuneProblem& p, const Design& d);
// `b`: the Theorem 4 bound of e.design (design_bound).
nlohmann::json evaluation_json(const TuneProblem& p, const DesignEvaluation& e,
                               const Theorem4Bound& b);
nlohmann::json tune_report_json(const TuneProblem& p, const TuneOutcome& o,
                                const std::string& source);

// Writes design.yaml, report.json, tuned.csv, baseline.csv and the response plot into `dir`
// (created), with several scenarios also scenarios.csv/png and scenarios/<name>.yaml.
// `plots`: draw PNGs (gnuplot) as well as the .gp scripts. Returns the scenario problems'
// file names (relative to `dir`; none with one scenario).
std::vector<std::string> write_tune_outputs(const std::string& dir, const TuneProblem& p,
                                            const TuneOutcome& o, const std::string& source,
                                            bool plots);

void write_pareto_outputs(const std::string& dir, const TuneProblem& p, const ParetoOutcome& o,
                          const std::string& source, bool plots);

}  // namespace gts
