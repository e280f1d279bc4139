#pragma once
// The closed loop as a hybrid system for integrate_dopri5 (mode = active piece of (2)),
// with optional zero-order-hold execution of the controller.
//
// Sampled controller (sample_time T_s > 0): every t_k = k·T_s < t_final is a time stop;
// on_time_stop at t_k evaluates the law at x(t_k), r(t_k) and holds it on [t_k, t_{k+1}). The
// integrator calls on_time_stop before it records the samples at t_k, so torque(t_k, x)
// returns the new held value: τ is recorded right-continuous (sim/simulate.hpp).
#include <cmath>
#include <limits>

#include "control/closed_loop_rhs.hpp"
#include "model/inline.hpp"
#include "sim/reference.hpp"

namespace gts {

class ClosedLoop {
 public:
  static constexpr int N = 6;
  static constexpr int kNumEvents = 2;  // g0 = θ - α_r, g1 = θ + α_l
  using State = LoopState<double>;

  // `law_p`: the plant parameters the controller's law uses (model mismatch when they
  // differ from the plant's `p`).
  ClosedLoop(const PlantParams& p, const PlantModel& pm, const ControllerSpec& spec,
             const Reference& ref)
      : ClosedLoop(p, pm, spec, ref, p) {}
  ClosedLoop(const PlantParams& p, const PlantModel& pm, const ControllerSpec& spec,
             const Reference& ref, const PlantParams& law_p)
      : p_(p),
        law_p_(law_p),
        pm_(pm),
        spec_(spec),
        ref_(ref),
        c_(controller_params<double>(spec)),
        fl_(spec.is_fl() ? fl_constants<double>(law_p, c_.rho, spec.iota_min)
                         : FlConstants<double>{}) {}

  int initial_mode(const State& x) const {
    return int(contact_of(theta(x), p_.alpha_l, p_.alpha_r));
  }
  double theta(const State& x) const { return x[2] - p_.N0 * x[0]; }
  double event(int i, const State& x) const {
    return i == 0 ? theta(x) - p_.alpha_r : theta(x) + p_.alpha_l;
  }
  int event_side(int i, int mode) const {
    if (i == 0) return mode == int(Contact::right) ? 1 : -1;
    return mode == int(Contact::left) ? -1 : 1;
  }
  int mode_after(int i, int mode) const {
    if (i == 0) return mode == int(Contact::right) ? int(Contact::gap) : int(Contact::right);
    return mode == int(Contact::left) ? int(Contact::gap) : int(Contact::left);
  }

  // Reference used inside the current segment: left limit at the segment's end, so a step
  // that ends on a jump never sees the new level.
  GTS_ALWAYS_INLINE double reference(double t) const {
    return t >= seg_end_ ? ref_.left_limit(t) : ref_(t);
  }

  GTS_ALWAYS_INLINE double commanded_torque(double t, const State& x, bool* singular) const {
    return controller_torque(x, reference(t), law_p_, spec_, c_, fl_, singular);
  }
  // Applied torque: held sample (ZOH) or live law, saturated.
  double torque(double t, const State& x) const {
    if (sampled()) return held_tau_;
    bool sing = false;
    return saturate(commanded_torque(t, x, &sing), spec_.torque_limit);
  }

  GTS_ALWAYS_INLINE void rhs(double t, const State& x, int mode, State& dx) {
    double tau;
    if (sampled()) {
      tau = held_tau_;
    } else {
      bool sing = false;
      tau = saturate(commanded_torque(t, x, &sing), spec_.torque_limit);
      if (sing) failure_ = Status::controller_singular;
    }
    last_tau_ = tau;
    const double th = theta(x);
    const double D = pm_.kind == DeadzoneKind::smooth ? dead_smooth(th, p_, pm_.rho)
                                                      : dead_piece(th, p_, Contact(mode));
    dx = closed_loop_rhs_given(x, tau, D, p_, spec_);
  }

  // The common case the paper's runs, tune and verify take: the FL law (17) as derived, the
  // hard deadzone, the law live (no hold), no Coulomb terms, no observer, a step reference.
  // Then rhs_fl_hard() gives rhs()'s numbers bit for bit (tests/test_closed_loop_fast.cpp), and
  // integrate_closed_loop (sim/integrate_closed_loop.hpp) integrates with it.
  bool fl_hard_live() const {
    return spec_.type == ControllerType::fl && pm_.kind == DeadzoneKind::hard && !sampled() &&
           !spec_.has_observer() && p_.T_cl == 0.0 && p_.T_cm == 0.0 &&
           ref_.type == Reference::Type::step;
  }
  // rhs() without its run-time switches, for fl_hard_live() loops: the same law (fl_torque, the
  // saturation) and (14) with the frozen piece of (2), in the same order. Why it exists: the
  // same computation behind rhs()'s switches (controller type, deadzone kind, hold, Coulomb
  // terms, observer, reference type) measures 80 against 55 µs on the paper step's 1140
  // right-hand sides (benches/README.md, session 14).
  GTS_ALWAYS_INLINE void rhs_fl_hard(double t, const State& x, int mode, State& dx) {
    const PlantParams& p = law_p_;
    // reference(t) for a step: left limit at the segment's end, no call into Reference.
    const double r = t >= seg_end_ ? (t <= ref_.time ? ref_.initial : ref_.value)
                                   : (t < ref_.time ? ref_.initial : ref_.value);
    const PlantState<double> xp = x.template head<4>();
    bool sing = false;
    double tau = fl_torque(xp, r, p, fl_, c_.k, c_.k_g, FlVariant::derived, &sing);
    if (sing) failure_ = Status::controller_singular;
    tau = saturate(tau, spec_.torque_limit);
    last_tau_ = tau;
    // (14) without its Coulomb terms (zero here), written into dx: plant_rhs_given_torque's
    // 4-vector, returned and copied in as packets, puts the kernel back at 74 µs.
    const double D = dead_piece(theta(x), p_, Contact(mode));
    const double load = p_.N0 * D - p_.c_l * x[1];
    const double motor = tau - D - p_.c_m * x[3];
    dx[0] = x[1];
    dx[1] = load / p_.J_l;
    dx[2] = x[3];
    dx[3] = motor / p_.J_m;
    dx[4] = 0.0;
    dx[5] = 0.0;
  }

  double next_time_stop(double t) const {
    double next = ref_.next_breakpoint(t);
    if (sampled()) {
      // The first sample instant k·Ts strictly after t (no fudge: one of 1e-9·Ts skipped
      // a sample lying just after t, leaving τ held for an extra period).
      const double Ts = spec_.sample_time;
      double k = std::floor(t / Ts) + 1.0;
      if ((k - 1.0) * Ts > t) k -= 1.0;  // quotient rounded up onto an integer
      if (k * Ts <= t) k += 1.0;         // t on a sample, or quotient rounded down
      next = std::min(next, k * Ts);
    }
    return next;
  }
  void on_time_stop(double t, const State& x, int /*mode*/) {
    seg_end_ = ref_.next_breakpoint(t);
    if (sampled()) {
      const double Ts = spec_.sample_time;
      const double k = std::round(t / Ts);
      if (std::abs(t - k * Ts) <= 1e-9 * Ts || t == 0.0) {
        bool sing = false;
        held_tau_ = saturate(controller_torque(x, ref_(t), law_p_, spec_, c_, fl_, &sing),
                             spec_.torque_limit);
        if (sing) failure_ = Status::controller_singular;
      }
    }
  }
  // Applied torque of the latest rhs() call (the integrator's observers are called right
  // after an evaluation at the state they are given: no second evaluation of the law).
  double last_torque() const { return last_tau_; }
  Status failure() const { return failure_; }
  void clear_failure() { failure_ = Status::ok; }
  bool sampled() const { return spec_.sample_time > 0; }
  const PlantParams& params() const { return p_; }

 private:
  PlantParams p_;
  PlantParams law_p_;
  PlantModel pm_;
  ControllerSpec spec_;
  Reference ref_;
  ControllerParamsT<double> c_;
  FlConstants<double> fl_;  // the law's invariants (once per run, not per right-hand side)
  double held_tau_ = 0.0;
  double last_tau_ = 0.0;
  double seg_end_ = std::numeric_limits<double>::infinity();
  Status failure_ = Status::ok;
};

// A fl_hard_live() ClosedLoop as a system of its own for the integrators: rhs() is
// rhs_fl_hard(), everything else the loop's.
class ClosedLoopFlHard {
 public:
  static constexpr int N = ClosedLoop::N;
  static constexpr int kNumEvents = ClosedLoop::kNumEvents;
  using State = ClosedLoop::State;
  explicit ClosedLoopFlHard(ClosedLoop& loop) : loop_(loop) {}
  int initial_mode(const State& x) const { return loop_.initial_mode(x); }
  double event(int i, const State& x) const { return loop_.event(i, x); }
  int event_side(int i, int mode) const { return loop_.event_side(i, mode); }
  int mode_after(int i, int mode) const { return loop_.mode_after(i, mode); }
  GTS_ALWAYS_INLINE void rhs(double t, const State& x, int mode, State& dx) {
    loop_.rhs_fl_hard(t, x, mode, dx);
  }
  double next_time_stop(double t) const { return loop_.next_time_stop(t); }
  void on_time_stop(double t, const State& x, int mode) { loop_.on_time_stop(t, x, mode); }
  Status failure() const { return loop_.failure(); }
  void clear_failure() { loop_.clear_failure(); }

 private:
  ClosedLoop& loop_;
};

}  // namespace gts
