#pragma once
// Options and summary of the adaptive integrator (documented defaults).
#include <atomic>
#include <limits>
#include <string>

#include "model/errors.hpp"

namespace gts {

struct IntegratorOptions {
  double rtol = 1e-8;    // relative tolerance per component                 [-]
  double atol = 1e-10;   // absolute tolerance per component           [state units]
  double h_init = 0.0;   // first step; 0 → Hairer's automatic guess           [s]
  double h_min = 1e-14;  // step-size underflow below max(h_min, 16 ε |t|)      [s]
  double h_max = std::numeric_limits<double>::infinity();  // step cap             [s]
  long max_steps = 5'000'000;                              // budget of attempted steps
  double event_tol = 1e-13;  // event times located to this width                  [s]
  int event_probes = 4;      // interior dense-output probes per step (double crossings)
  double output_dt = 1e-3;   // trajectory sampling interval (dense output)        [s]
  // Switch from DOPRI5 to the L-stable Rosenbrock method RODAS4 (sim/rodas4.hpp) while the
  // problem is stiff, and back when it is not (sim/dopri5.hpp, "Stiffness switching"). For
  // long horizons: at rest DOPRI5's step is held by its stability bound, not by accuracy.
  bool stiff_switching = true;
  // Polled every step: once set (Ctrl-C), the run stops with status interrupted and the
  // trajectory so far. May be null.
  const std::atomic<bool>* interrupt = nullptr;
};

struct IntegratorStats {
  Status status = Status::ok;
  std::string message;
  double t_end = 0.0;  // time reached
  long steps_accepted = 0;
  long steps_rejected = 0;
  long rhs_evals = 0;
  long events = 0;
  long steps_stiff = 0;  // accepted steps taken by RODAS4 (stiff_switching)
  long switches = 0;     // changes between DOPRI5 and RODAS4
};

}  // namespace gts
