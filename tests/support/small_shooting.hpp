#pragma once
// The small multiple-shooting problem that the covariance tests (test_identify_covariance,
// test_identify_bootstrap) build their Jacobians on. (Apart from identify_cases.hpp: it brings
// in Ceres, whose glog CHECK must come before Catch's.)
#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "identify/multiple_shooting.hpp"
#include "identify_cases.hpp"

namespace gts::test {

// A small multiple-shooting problem for the covariance tests: 1 s of the paper's PD sine,
// white encoder noise of 3e-5 rad, exact torque, no quantisation; c_m, k_r, alpha_r free (slots
// 0, 1, 2) on the smooth model (ϱ = 1e4), segments of 100 samples weighted by 1/σ, continuity
// weight 1e4·I plus `w01` at (0, 1). Not copyable: the segments point at `log`.
struct SmallShootingCase {
  SimulationResult sim;
  ExperimentLog log;
  SegmentContext ctx;
  std::vector<SegmentSpec> segs;
  explicit SmallShootingCase(double w01 = 0.0) {
    SimulationProblem pb = paper_pd_sine(1.0);
    pb.integrator.output_dt = 1e-3;
    sim = simulate(pb);
    SensorOptions sn = clean_sensors();
    sn.noise_theta_m = sn.noise_theta_l = 3e-5;
    log = experiment_from_sensor_log(sample_sensor(sim.traj, sn), false);
    ctx.fixed = PlantParams{};
    ctx.slot.fill(-1);
    ctx.slot[plant_param_index("c_m")] = 0;
    ctx.slot[plant_param_index("k_r")] = 1;
    ctx.slot[plant_param_index("alpha_r")] = 2;
    ctx.model = PlantModel{DeadzoneKind::smooth, 1e4};
    ctx.hold = InputHold::linear;
    const int S = 100;
    for (int first = 0; first < int(log.size()); first += S) {
      SegmentSpec s;
      s.log = &log;
      s.first = first;
      s.count = std::min(S, int(log.size()) - first);
      s.has_next = first + s.count < int(log.size());
      s.n_sub = 2;
      s.w_theta_m = s.w_theta_l = 1.0 / 3e-5;
      s.W = Eigen::Matrix4d::Identity() * 1e4;
      s.W(0, 1) = w01;
      segs.push_back(s);
    }
  }
  SmallShootingCase(const SmallShootingCase&) = delete;
  SmallShootingCase& operator=(const SmallShootingCase&) = delete;
};

}  // namespace gts::test
