#pragma once
// Controller specification: one of the paper's laws, with optional torque limit and
// sampled-data (zero-order hold) execution.
#include <Eigen/Core>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "control/pole_placement.hpp"

namespace gts {

enum class ControllerType {
  fl,           // feedback-linearising law, derived correctly (see fl_law.hpp)
  fl_printed,   // the law exactly as printed as (17), for comparison
  pd,           // PD (25), derivative on the measurement
  pd_observer,  // PD + Brandenburg load observer (26)
  open_loop,    // τ = 0 (plant alone; for tests and logs)
};

const char* to_string(ControllerType t);

struct ControllerSpec {
  ControllerType type = ControllerType::fl;
  double rho = 20.0;  // soft degree ϱ of the model (3) in the law [1/(N·m)]
  std::vector<std::complex<double>> poles{-3.0, -3.0, -3.0, -3.0};   // closed-loop poles
  StateFeedbackGains gains = place_poles({-3.0, -3.0, -3.0, -3.0});  // k, k_g of (21)
  double kp = 0.5;   // PD proportional gain   [N·m/rad]
  double kd = 0.05;  // PD derivative gain     [N·m·s/rad]
  double ko = 1.0;   // observer gain          [N·m/rad]
  double ks = 0.6;   // partial compensation   [-], 0 < ks < 1
  double torque_limit = std::numeric_limits<double>::infinity();  // |τ| ≤ limit [N·m]
  double sample_time = 0.0;  // > 0: controller runs every sample_time s with ZOH [s]
  double iota_min = 1e-12;   // FL singular when ι < iota_min·min(k_l,k_r)         [-]

  bool has_observer() const { return type == ControllerType::pd_observer; }
  bool is_fl() const { return type == ControllerType::fl || type == ControllerType::fl_printed; }
};

}  // namespace gts
