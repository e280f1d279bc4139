#pragma once
// A log source besides the CSV reader: the log a sensor (io/sensor.hpp) records of a
// simulated experiment, for `gts identify`'s synthetic studies (identify.synthetic).
#include <string>
#include <vector>

#include "identify/experiment.hpp"
#include "io/problem.hpp"
#include "io/sensor.hpp"

namespace gts {

// A simulated experiment: the trajectory of a problem and its sensor model.
struct SimulatedExperiment {
  ProblemFile pf;
  SimulationResult res;
};

// Loads `problem` (with `sets`) and simulates it; a run that does not succeed is an InputError
// naming identify.synthetic.problem.
SimulatedExperiment simulate_experiment(const std::string& problem,
                                        const std::vector<std::string>& sets);

// The experiment as logged through `sensor`, named `name`, checked (validate_log). The sensor
// model always writes omega_m, omega_l; they are kept only when asked for.
ExperimentLog sampled_log(const SimulatedExperiment& s, const SensorOptions& sensor,
                          const std::string& name, bool with_omega_m, bool with_omega_l);

}  // namespace gts
