#pragma once
// Synthetic experiments for the identification tests: the closed loop simulated by
// gts::simulate (DOPRI5, contact events located) and sampled by the sensor model of
// `gts simulate --log` (io/sensor.hpp), converted to identify's ExperimentLog.
#include <string>
#include <vector>

#include "identify/identify.hpp"
#include "io/experiment_log.hpp"
#include "io/problem.hpp"
#include "io/sensor.hpp"
#include "sim/simulate.hpp"

namespace gts::test {

// The acceptance sensors of issue 5: 1 kHz, 2^16 counts/rev motor encoder, 2^18 load
// encoder, 1e-5 rad noise on both, 1 % (multiplicative) torque noise.
inline SensorOptions acceptance_sensors(std::uint64_t seed, double rate = 1000.0) {
  SensorOptions s;
  s.rate = rate;
  s.counts_motor = 65536;
  s.counts_load = 262144;
  s.noise_theta_m = 1e-5;
  s.noise_theta_l = 1e-5;
  s.noise_tau_relative = 0.01;
  s.seed = seed;
  return s;
}

inline SensorOptions clean_sensors(double rate = 1000.0) {
  SensorOptions s;
  s.rate = rate;
  return s;
}

// Paper plant (Table I) under PD (kp 0.5, kd 0.05, continuous) from rest, following a sine
// r = amplitude·sin(2π f t) that drives the gear through the gap onto both flanks.
inline SimulationProblem paper_pd_sine(double t_final, double amplitude = 0.5,
                                       double frequency = 0.25) {
  SimulationProblem pb;
  pb.controller.type = ControllerType::pd;
  pb.controller.kp = 0.5;
  pb.controller.kd = 0.05;
  pb.reference.type = Reference::Type::sine;
  pb.reference.amplitude = amplitude;
  pb.reference.frequency = frequency;
  pb.reference.offset = 0.0;
  pb.reference.phase = 0.0;
  pb.x0 = PlantState<double>::Zero();
  pb.t_final = t_final;
  pb.integrator.rtol = 1e-10;
  pb.integrator.atol = 1e-12;
  return pb;
}

inline ExperimentLog experiment(SimulationProblem pb, const SensorOptions& s,
                                const std::string& name = "synthetic") {
  pb.integrator.output_dt = 1.0 / s.rate;
  const SimulationResult res = simulate(pb);
  ExperimentLog e = experiment_from_sensor_log(sample_sensor(res.traj, s), false);
  e.name = name;
  return e;
}

// The four backlash parameters, and initial guesses off by a factor of 2, each the wrong way
// (the identification issue's acceptance start), for free_options.
inline const std::vector<std::string> kBacklash = {"k_l", "k_r", "alpha_l", "alpha_r"};
inline const std::vector<double> kFactor2 = {2.0, 0.5, 0.5, 2.0};

// Options with the given parameters free, from initial guesses `factor`× the truth.
inline IdentifyOptions free_options(const PlantParams& truth, const std::vector<std::string>& names,
                                    const std::vector<double>& factors) {
  IdentifyOptions o;
  o.plant = truth;
  o.hold = InputHold::linear;  // as given (not input_hold: auto, the default)
  o.hold_auto = false;
  for (size_t i = 0; i < names.size(); ++i) {
    FreeParameter f;
    f.index = plant_param_index(names[i]);
    f.initial = factors[i] * plant_param(truth, f.index);
    o.free.push_back(f);
  }
  return o;
}

}  // namespace gts::test
