#include "sim/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "sim/closed_loop.hpp"
#include "sim/dopri5.hpp"
#include "sim/integrate_closed_loop.hpp"
#include "sim/rk4.hpp"
#include "sim/torque_peak.hpp"

namespace gts {

LoopState<double> initial_loop_state(const SimulationProblem& pb) {
  LoopState<double> X;
  X.head<4>() = pb.x0;
  X[4] = pb.x0[3];
  X[5] = 0.0;
  return X;
}

namespace {

// Records the output grid, the torque peak and contact events. The torque peak is max |τ|
// over the samples, every step end and, inside each step, the extremum of τ on the step's
// dense output (sim/torque_peak.hpp): it does not depend on the output grid. (A sampled law
// holds τ between step ends: there the step ends and samples hold every value.)
struct Recorder {
  const ClosedLoop& loop;
  Trajectory& tr;
  ClosedLoop::State mid{};                // the dense output inside a step (scratch, no allocation)
  Dopri5Dense<ClosedLoop::State> last{};  // the latest accepted step's dense output
  double last_s_end = 1.0;
  double tau_start = 0.0, tau_mid = 0.0;  // τ at that step's start and midpoint
  // max |τ| over step ends, midpoints and located extrema only (not the samples): the bar a
  // step's parabola must come near to be refined, the same whatever the output grid.
  double step_peak = 0.0;
  bool first = true;
  void peak(double tau) {
    step_peak = std::max(step_peak, std::abs(tau));
    tr.torque_peak_all_steps = std::max(tr.torque_peak_all_steps, step_peak);
  }
  void sample(double t, const ClosedLoop::State& x, int) {
    tr.t.push_back(t);
    tr.ref.push_back(loop.reference(t));
    const double tau = loop.torque(t, x);
    tr.tau.push_back(tau);
    tr.x.push_back(x);
    tr.torque_peak_all_steps = std::max(tr.torque_peak_all_steps, std::abs(tau));
    if (first) tau_start = tau;  // τ(0): the first step's start
    first = false;
  }
  void dense(const Dopri5Dense<ClosedLoop::State>& d, double s_end) {
    tr.y_segments.push_back(
        LoadSegment::from_dopri5(d.t0, d.h, s_end, d.r1[0], d.r2[0], d.r3[0], d.r4[0], d.r5[0]));
    last = d;
    last_s_end = s_end;
    d.eval(0.5 * s_end, mid);
    tau_mid = loop.torque(d.t0 + 0.5 * s_end * d.h, mid);
    peak(tau_mid);
  }
  // The step's end: τ there is the latest right-hand side's (no second law evaluation).
  void step(double, const ClosedLoop::State&, int) {
    const double tau_end = loop.last_torque();
    peak(tau_end);
    if (!loop.sampled()) {
      // Refined when the parabola comes within 1 % of the steps' peak (its own error is far
      // smaller on an accurate step).
      const double p =
          step_torque_peak(tau_start, tau_mid, tau_end, 0.99 * step_peak, [&](double u) {
            const double s = u * last_s_end;
            last.eval(s, mid);
            return loop.torque(last.t0 + s * last.h, mid);
          });
      peak(p);
    }
    tau_start = tau_end;
  }
  void event(double t, const ClosedLoop::State& x, int, int from, int to) {
    const auto& p = loop.params();
    tr.events.push_back({t, from, to, x[3] - p.N0 * x[1]});
  }
};

// Why the state left the range no geared axis reaches (|θ| > 1e9 rad, |ω| > 1e5 rad/s, the
// bounds of a plausible log, io/csv.hpp), or nothing: an unstable integration, or a loop
// whose law overflows, grows without bound while every number stays finite.
std::optional<std::string> divergence(const LoopState<double>& X) {
  constexpr double kMaxAngle = 1e9, kMaxSpeed = 1e5;
  const char* names[4] = {"theta_l", "omega_l", "theta_m", "omega_m"};
  for (int i = 0; i < 4; ++i) {
    const double lim = i % 2 ? kMaxSpeed : kMaxAngle;
    if (std::abs(X[i]) > lim) {
      std::ostringstream os;
      os << "state diverged: |" << names[i] << "| = " << std::abs(X[i]) << " > " << lim
         << (i % 2 ? " rad/s" : " rad");
      return os.str();
    }
  }
  return std::nullopt;
}

SimulationResult simulate_rk4(const SimulationProblem& pb) {
  SimulationResult res;
  Trajectory& tr = res.traj;
  tr.y_segments.reserve(size_t(std::ceil(pb.t_final / pb.rk4_dt)) + 1);
  const ControllerParamsT<double> c = controller_params<double>(pb.controller);
  const double h = pb.rk4_dt;
  const long n = long(std::ceil(pb.t_final / h - 1e-9));
  const long out_every = std::max(1L, long(std::llround(pb.integrator.output_dt / h)));
  const long hold_every = pb.controller.sample_time > 0
                              ? std::max(1L, long(std::llround(pb.controller.sample_time / h)))
                              : 0;
  bool singular = false;
  double held = 0.0;
  double t_step0 = 0.0, t_step_end = 0.0;  // the current step [t_step0, t_step_end]
  auto law_r = [&](double r, const LoopState<double>& X) {
    return saturate(controller_torque(X, r, law_params(pb), pb.controller, c, &singular),
                    pb.controller.torque_limit);
  };
  // At a step's end the stages see r(t⁻), as in the adaptive path: a step that ends on a
  // reference jump belongs to the old level. Recorded and sampled values use r(t).
  auto law = [&](double t, const LoopState<double>& X) { return law_r(pb.reference(t), X); };
  auto f = [&](double t, const LoopState<double>& X, LoopState<double>& dX) {
    const double r = t > t_step0 + 0.75 * h ? pb.reference.left_limit(t_step_end) : pb.reference(t);
    const double tau = hold_every ? held : law_r(r, X);
    const double th = X[2] - pb.plant.N0 * X[0];
    dX = closed_loop_rhs_given(X, tau, transmission_torque(th, pb.plant, pb.plant_model), pb.plant,
                               pb.controller);
  };
  LoopState<double> X = initial_loop_state(pb);
  // The last row holds what is in force up to the end: r(t_final⁻), the last held value.
  auto record = [&](double t, bool at_end) {
    const double r = at_end ? pb.reference.left_limit(t) : pb.reference(t);
    tr.t.push_back(t);
    tr.ref.push_back(r);
    const double tau = hold_every ? held : law_r(r, X);
    tr.tau.push_back(tau);
    tr.x.push_back(X);
    tr.torque_peak_all_steps = std::max(tr.torque_peak_all_steps, std::abs(tau));
  };
  if (hold_every) held = law(0.0, X);
  record(0.0, false);
  int mode = int(contact_of(X[2] - pb.plant.N0 * X[0], pb.plant.alpha_l, pb.plant.alpha_r));
  for (long i = 1; i <= n && !singular; ++i) {
    const double t0 = double(i - 1) * h;
    t_step0 = t0;
    t_step_end = double(i) * h;
    const double y0 = X[0], v0 = X[1];
    rk4_step<double, 6>(f, t0, X, h);
    // The law was singular at a stage of this step (τ = 0 was substituted there): the step
    // is not valid, stop at the previous one (as the adaptive path does).
    if (singular) break;
    const double t = double(i) * h;
    ++res.stats.steps_accepted;
    res.stats.rhs_evals += 4;
    tr.y_segments.push_back(LoadSegment::hermite(t0, h, y0, v0, X[0], X[1]));
    const int m = int(contact_of(X[2] - pb.plant.N0 * X[0], pb.plant.alpha_l, pb.plant.alpha_r));
    if (m != mode) {
      tr.events.push_back({t, mode, m, X[3] - pb.plant.N0 * X[1]});
      ++res.stats.events;
      mode = m;
    }
    if (!X.allFinite()) {
      res.stats.status = Status::non_finite_state;
      res.stats.message = "state became non-finite";
      break;
    }
    if (pb.integrator.interrupt && pb.integrator.interrupt->load(std::memory_order_relaxed)) {
      res.stats.status = Status::interrupted;
      res.stats.message = "interrupted at t = " + std::to_string(t) + " s";
      break;
    }
    if (const auto why = divergence(X)) {
      res.stats.status = Status::diverged;
      std::ostringstream os;
      os << *why << " at t = " << t << " s: fixed-step RK4 is unstable at rk4_dt = " << h
         << " s for this loop; lower simulation.rk4_dt";
      res.stats.message = os.str();
      break;
    }
    // A new sample is held from t on (right-continuous τ); every held value counts in the
    // torque peak, as in the adaptive path (every sample instant is a step end there).
    if (hold_every && i % hold_every == 0 && i < n) {
      held = law(t, X);
      tr.torque_peak_all_steps = std::max(tr.torque_peak_all_steps, std::abs(held));
    }
    if (i % out_every == 0 || i == n) record(t, i == n);
    res.stats.t_end = t;
  }
  if (singular) res.stats.status = Status::controller_singular;
  return res;
}

}  // namespace

SimulationResult simulate(const SimulationProblem& pb) {
  SimulationResult res;
  if (pb.method == IntegrationMethod::rk4) {
    res = simulate_rk4(pb);
  } else {
    ClosedLoop loop(pb.plant, pb.plant_model, pb.controller, pb.reference, law_params(pb));
    const size_t n_out = size_t(pb.t_final / pb.integrator.output_dt) + 3;
    res.traj.t.reserve(n_out);
    res.traj.ref.reserve(n_out);
    res.traj.tau.reserve(n_out);
    res.traj.x.reserve(n_out);
    res.traj.y_segments.reserve(1024);
    res.traj.has_observer = pb.controller.has_observer();
    Recorder rec{loop, res.traj};
    res.stats =
        integrate_closed_loop(loop, 0.0, initial_loop_state(pb), pb.t_final, pb.integrator, rec);
    if (res.stats.status == Status::ok)
      for (size_t i = 0; i < res.traj.x.size(); ++i)
        if (const auto why = divergence(res.traj.x[i])) {
          res.stats.status = Status::diverged;
          std::ostringstream os;
          os << *why << " at t = " << res.traj.t[i] << " s";
          res.stats.message = os.str();
          break;
        }
  }
  if (res.stats.status == Status::controller_singular && res.stats.message.empty()) {
    // Two causes share the status: ι below iota_min (ϱ too large for the gap), or a torque
    // that overflowed although ι is fine (gains out of range, e.g. poles near 0). A
    // recorded non-finite τ tells them apart; such rows are dropped (a trajectory holds
    // only numbers).
    Trajectory& tr = res.traj;
    size_t keep = 0;
    while (keep < tr.t.size() && std::isfinite(tr.tau[keep])) ++keep;
    std::ostringstream os;
    if (keep < tr.t.size()) {
      os << "feedback-linearising law: the torque is not finite (" << tr.tau[keep]
         << ") at t = " << tr.t[keep]
         << " s although iota is fine: the gains are out of range (check "
         << "controller.poles / k, k_g)";
      tr.t.resize(keep);
      tr.ref.resize(keep);
      tr.tau.resize(keep);
      tr.x.resize(keep);
    } else {
      os << "feedback-linearising law singular at t = " << res.stats.t_end << " s: iota below "
         << pb.controller.iota_min << "·min(k_l,k_r) (soft degree rho = " << pb.controller.rho
         << " too large for this gap; lower rho)";
    }
    res.stats.message = os.str();
  }
  res.traj.has_observer = pb.controller.has_observer();
  return res;
}

}  // namespace gts
