#include "io/synthetic_experiment.hpp"

#include "io/experiment_log.hpp"
#include "model/errors.hpp"

namespace gts {

SimulatedExperiment simulate_experiment(const std::string& problem,
                                        const std::vector<std::string>& sets) {
  SimulatedExperiment s;
  s.pf = load_problem(problem, sets);
  check_sensor_grid(s.pf.sensor, s.pf.sim.integrator.output_dt, s.pf.source);
  s.res = simulate(s.pf.sim);
  if (s.res.stats.status != Status::ok)
    throw InputError("identify.synthetic.problem " + problem + ": simulation did not succeed: " +
                     to_string(s.res.stats.status) + " " + s.res.stats.message);
  return s;
}

ExperimentLog sampled_log(const SimulatedExperiment& s, const SensorOptions& sensor,
                          const std::string& name, bool with_omega_m, bool with_omega_l) {
  ExperimentLog e = experiment_from_sensor_log(sample_sensor(s.res.traj, sensor, s.pf.sim.plant),
                                               with_omega_m, with_omega_l);
  e.name = name;
  validate_log(e);
  return e;
}

}  // namespace gts
