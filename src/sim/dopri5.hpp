#pragma once
// Adaptive Dormand–Prince 5(4) with the 4th-order dense output of Hairer, Nørsett & Wanner
// (Solving ODEs I, §II.6), event location and mode-locked hybrid integration.
//
// Mode locking: the system's right-hand side depends on a discrete `mode` (here: which
// piece of the hard deadzone (2) is active). Over a step the mode is frozen, so each
// piece is a smooth ODE integrated at full order; the event functions g_i(x) (θ - α_r,
// θ + α_l) are watched on the dense output, the step is cut at the first crossing located
// to `event_tol`, and the mode is switched there.
//
// System concept (see sim/closed_loop.hpp):
//   static constexpr int N, kNumEvents;  using State = Eigen::Matrix<double, N, 1>;
//   int    initial_mode(const State&) const;
//   void   rhs(double t, const State& x, int mode, State& dx);
//   double event(int i, const State& x) const;
//   int    event_side(int i, int mode) const;     // sign of g_i while in `mode`
//   int    mode_after(int i, int mode) const;
//   double next_time_stop(double t) const;       // > t (ZOH samples, reference edges) or inf
//   void   on_time_stop(double t, const State& x, int mode);  // at every stop before
//                                                // t_final, BEFORE the samples and
//                                                // step() at that time
//   Status failure() const;                      // e.g. controller_singular
//   void   clear_failure();                      // optional: forget a failure raised by
//                                                // a trial stage (see below)
// Observer concept:
//   void sample(double t, const State& x, int mode);    // on the output grid
//   void step(double t, const State& x, int mode);      // each accepted step end; the
//                                                       // system's latest rhs() call was
//                                                       // at this (t, x) (at a time stop:
//                                                       // after on_time_stop)
//   void event(double t, const State& x, int i, int old_mode, int new_mode);
//   void dense(const Dopri5Dense<State>& d, double s_end);  // optional: each accepted step's
//                                                       // dense output, valid on [0, s_end]
//                                                       // (s_end < 1: cut at an event)
// No heap allocation happens inside the step loop.
//
// Stiffness switching (IntegratorOptions::stiff_switching): after each accepted DOPRI5 step
// the test of Hairer's DOPRI5 code estimates h·|λ| ≈ h‖f(y1) − f(y_6)‖/‖y1 − y_6‖ (y_6 the
// sixth stage's argument, both at t + h); after 15 estimates above 3.25 (the boundary of the
// stability region on the negative axis) without 6 below in a row, the run continues with
// RODAS4 (sim/rodas4.hpp): same events, time stops, observers and dense form, step factor
// 0.9·en^(-1/4) in [0.2, 6]. It returns to DOPRI5 once 6 accepted RODAS4 steps in a row are
// shorter than the stability-limited step 3.25/|λ| it switched at: accuracy, not stability,
// holds the step again, and the explicit method is the cheaper one there.
//
// Failures raised by the right-hand side (e.g. the FL law singular) are trusted only at
// accepted states. A failure raised while evaluating the stages of a trial step — whose
// stage states may lie beyond the point where the trajectory itself fails — rejects the
// step and halves it, so the reported failure time converges to the first time the
// trajectory reaches the failure set (to the step-size floor). Systems without
// clear_failure() keep the old behaviour (failure at the first stage that raises it).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>
#include <utility>

#include "model/inline.hpp"
#include "sim/integrator_options.hpp"
#include "sim/rodas4.hpp"

namespace gts {

namespace detail_dp5 {
template <class Obs, class Dense, class = void>
struct has_dense_hook : std::false_type {};
template <class Obs, class Dense>
struct has_dense_hook<
    Obs, Dense,
    std::void_t<decltype(std::declval<Obs&>().dense(std::declval<const Dense&>(), 1.0))>>
    : std::true_type {};
template <class Sys, class = void>
struct has_clear_failure : std::false_type {};
template <class Sys>
struct has_clear_failure<Sys, std::void_t<decltype(std::declval<Sys&>().clear_failure())>>
    : std::true_type {};
}  // namespace detail_dp5

namespace dp5 {
// Butcher tableau of DOPRI5.
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                 a76 = 11.0 / 84;
// Error weights b - b̂ (5th minus embedded 4th order).
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;
// Dense output.
constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                 d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                 d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;
}  // namespace dp5

template <class State>
struct Dopri5Dense {
  State r1, r2, r3, r4, r5;
  double t0 = 0, h = 0;
  // x(t0 + s h), s ∈ [0, 1].
  void eval(double s, State& out) const {
    const double s1 = 1.0 - s;
    out = r1 + s * (r2 + s1 * (r3 + s * (r4 + s1 * r5)));
  }
};

namespace detail_dp5 {

// One run of integrate_dopri5: the current point (t, x, mode), the step size, the stage
// buffers (sized at compile time, reused by every step: no allocation in the loop), the
// position on the output grid and the statistics. integrate() is the step loop; each step
// is plan_step → trial_step → check_stage_failure → check_error → accept_step.
template <class Sys, class Obs>
struct Dopri5Run {
  using State = typename Sys::State;
  static constexpr int NE = Sys::kNumEvents;

  // Where a step ends relative to the time stops of the system.
  struct StepPlan {
    double t_stop;   // next time stop (or t_final)
    bool hits_stop;  // the step is cut to end exactly on t_stop
    double h_floor;  // smallest admissible step at t
  };
  // An event found inside the accepted step: surface `i` crossed at s·h (i < 0: none, s = 1).
  struct Crossing {
    int i = -1;
    double s = 1.0;
  };
  // The accepted step [t0, t0 + h] as the output sampler sees it.
  struct StepEnd {
    double t0, h;
    double t_new;          // where the step ends (earlier than t0 + h at an event)
    bool stops_here;       // the step ends on a time stop before t_final
    double at_stop_below;  // output times at or above this count as at the stop
  };
  enum class Verdict { accept, retry, stop };

  Sys& sys;
  Obs& obs;
  const IntegratorOptions& o;
  const double t0, t_final;
  // Outside the run object (integrate_dopri5 owns it): its std::string is handed to libstdc++,
  // and a run object whose address escapes that way is memory any libm call might change, so
  // the compiler would keep every stage vector in memory around each exp/log1p of the law.
  IntegratorStats& st;
  State x, k1, k2, k3, k4, k5, k6, k7, y1, xt, tmp, err;
  Dopri5Dense<State> dense;
  Rodas4Step<State> ro;  // the stiff stages (stiff_switching)
  double t;
  int mode;
  double h = 0.0;
  // Stiffness switching: RODAS4 active; the DOPRI5 test's counters; the stability-limited step
  // at the switch and the run of RODAS4 steps below it.
  bool stiff = false;
  int stiff_tests = 0, nonstiff_tests = 0, below_explicit = 0;
  double h_explicit = 0.0;
  double log_err_prev = std::log(1e-4);  // PI step control memory: ln(previous error)
  long attempts = 0;
  long out_j = 0;  // index of the next output time t0 + out_j·output_dt
  bool final_sampled = false;

  Dopri5Run(Sys& s, Obs& ob, const IntegratorOptions& opt, double t_start, const State& x0,
            double t_end, IntegratorStats& stats)
      : sys(s), obs(ob), o(opt), t0(t_start), t_final(t_end), st(stats), x(x0), t(t_start) {
    // (zero, for the compiler's uninitialised-use analysis of the flattened loop)
    k1.setZero(), k2.setZero(), k3.setZero(), k4.setZero(), k5.setZero(), k6.setZero();
    k7.setZero(), y1.setZero(), xt.setZero(), tmp.setZero(), err.setZero();
    mode = sys.initial_mode(x);
  }

  // Inlined into every stage (GCC kept it out of line: a call, and the spills around it, per
  // right-hand side; 5 % of the paper step's kernel, bit-identical).
  GTS_ALWAYS_INLINE void f(double tt, const State& xx, State& dx) {
    sys.rhs(tt, xx, mode, dx);
    ++st.rhs_evals;
  }
  // f as the callable RODAS4's stages take.
  struct Rhs {
    Dopri5Run& run;
    void operator()(double tt, const State& xx, State& dx) { run.f(tt, xx, dx); }
  };
  // RMS norm of v scaled by atol + rtol·max(|a_i|, |b_i|) (HNW I, §II.4).
  double scaled_norm(const State& v, const State& a, const State& b) const {
    double s = 0;
    for (int i = 0; i < Sys::N; ++i) {
      const double sc = o.atol + o.rtol * std::max(std::abs(a[i]), std::abs(b[i]));
      s += (v[i] / sc) * (v[i] / sc);
    }
    return std::sqrt(s / Sys::N);
  }
  // Output grid t0 + j·output_dt, and the end point.
  double next_out_time() const {
    const double to = t0 + double(out_j) * o.output_dt;
    return std::min(to, t_final);
  }

  void integrate() {
    sys.on_time_stop(t, x, mode);
    obs.sample(t, x, mode);
    ++out_j;
    f(t, x, k1);
    h = o.h_init;
    if (!(h > 0)) h = initial_step_size();
    while (t < t_final) {
      if (stop_requested()) break;
      StepPlan plan;
      if (!plan_step(plan)) break;
      trial_step();
      Verdict v = check_stage_failure(plan.h_floor);
      double en = 0.0;
      if (v == Verdict::accept) v = check_error(en);
      if (v == Verdict::retry) continue;
      if (v == Verdict::stop) break;
      accept_step(plan, en);
      if (!x.allFinite()) {
        st.status = Status::non_finite_state;
        st.message = "state became non-finite";
        break;
      }
    }
    if (st.status == Status::ok && sys.failure() != Status::ok) st.status = sys.failure();
    st.t_end = t;
  }

  // Hairer's starting step (HNW I, §II.4, "Starting Step Size"): h0 from ‖x‖/‖f‖, one
  // explicit Euler probe to estimate ‖f'‖, then h1 with h1^5 · max(‖f‖, ‖f'‖) = 0.01.
  double initial_step_size() {
    const double d0 = scaled_norm(x, x, x), d1n = scaled_norm(k1, x, x);
    double h0 = (d0 < 1e-5 || d1n < 1e-5) ? 1e-6 : 0.01 * d0 / d1n;
    h0 = std::min(h0, t_final - t0);
    tmp = x + h0 * k1;
    f(t + h0, tmp, k2);
    const double d2 = scaled_norm(k2 - k1, x, x) / h0;
    const double m = std::max(d1n, d2);
    const double h1 = m <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / m, 0.2);
    const double h_start = std::min(100 * h0, h1);
    // The probe state x + h0 k1 is not on the trajectory: a failure there is not one.
    if constexpr (has_clear_failure<Sys>::value) {
      if (sys.failure() != Status::ok) {
        sys.clear_failure();
        f(t, x, k1);  // re-raise it if it belongs to the initial state itself
      }
    }
    return h_start;
  }

  // A failure of the system, an interrupt or the used-up step budget ends the run.
  bool stop_requested() {
    if (sys.failure() != Status::ok) {
      st.status = sys.failure();
      return true;
    }
    if (o.interrupt && o.interrupt->load(std::memory_order_relaxed)) {
      st.status = Status::interrupted;
      st.message = "interrupted at t = " + std::to_string(t) + " s";
      return true;
    }
    if (++attempts > o.max_steps) {
      st.status = Status::max_steps_exceeded;
      std::ostringstream os;
      os << "step budget of " << o.max_steps << " attempted steps used up at t = " << t;
      st.message = os.str();
      return true;
    }
    return false;
  }

  // Caps h at h_max and cuts it to end on the next time stop (also when it would overshoot
  // the stop by less than 1 %, to avoid a sliver step). False: step-size underflow.
  bool plan_step(StepPlan& p) {
    p.t_stop = std::min(t_final, sys.next_time_stop(t));
    h = std::min(h, o.h_max);
    p.hits_stop = false;
    if (t + h >= p.t_stop || t + 1.01 * h >= p.t_stop) {
      h = p.t_stop - t;
      p.hits_stop = true;
    }
    p.h_floor = std::max(o.h_min, 16 * 2.220446049250313e-16 * std::abs(t));
    if (h < p.h_floor && !p.hits_stop) {
      st.status = Status::step_size_underflow;
      std::ostringstream os;
      os << "step size " << h << " s below " << p.h_floor << " s at t = " << t;
      st.message = os.str();
      return false;
    }
    return true;
  }

  // Stages 2–7 of the Dormand–Prince tableau (HNW I, §II.5) from (t, x) with
  // k1 = f(t, x) given; y1 is the 5th-order solution and k7 = f(t + h, y1) (FSAL: the
  // next step's k1). The stage sums are plain loops, component by component in the order the
  // Eigen expressions x + h (a_1 k1 + …) had (the same numbers): with them the paper step's
  // kernel is 10 µs faster (benches/README.md, session 14).
  void trial_step() {
    if (stiff) return trial_step_stiff();
    using namespace dp5;
    constexpr int n = Sys::N;
    for (int i = 0; i < n; ++i) tmp[i] = x[i] + h * a21 * k1[i];
    f(t + c2 * h, tmp, k2);
    for (int i = 0; i < n; ++i) tmp[i] = x[i] + h * (a31 * k1[i] + a32 * k2[i]);
    f(t + c3 * h, tmp, k3);
    for (int i = 0; i < n; ++i) tmp[i] = x[i] + h * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
    f(t + c4 * h, tmp, k4);
    for (int i = 0; i < n; ++i)
      tmp[i] = x[i] + h * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
    f(t + c5 * h, tmp, k5);
    for (int i = 0; i < n; ++i)
      tmp[i] = x[i] + h * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
    f(t + h, tmp, k6);
    for (int i = 0; i < n; ++i)
      y1[i] = x[i] + h * (a71 * k1[i] + a73 * k3[i] + a74 * k4[i] + a75 * k5[i] + a76 * k6[i]);
    f(t + h, y1, k7);
  }

  // RODAS4 from (t, x): the Jacobian once per step start (kept over rejected trials), the
  // stages, err = the embedded difference, k7 = f(t + h, y1) as in DOPRI5 (the next k1, and the
  // observers' latest right-hand side). A singular E yields a non-finite trial (h / 10).
  void trial_step_stiff() {
    Rhs fr{*this};
    if (!ro.jacobian_valid) ro.jacobian(fr, t, x, k1);
    if (!ro.trial(fr, t, x, k1, h, y1, err)) {
      y1.setConstant(std::numeric_limits<double>::quiet_NaN());
      return;
    }
    f(t + h, y1, k7);
  }

  // A failure raised by a stage (see the header): retry with half the step down to the
  // floor when the system can forget it, else it ends the run.
  Verdict check_stage_failure(double h_floor) {
    if (sys.failure() == Status::ok) return Verdict::accept;
    if constexpr (has_clear_failure<Sys>::value) {
      // A trial stage failed: retry with half the step, until the step floor.
      if (h * 0.5 >= h_floor) {
        sys.clear_failure();
        ro.jacobian_valid = false;  // it may hold a failed evaluation
        ++st.steps_rejected;
        h *= 0.5;
        return Verdict::retry;
      }
    }
    st.status = sys.failure();
    return Verdict::stop;
  }

  // Error estimate y1 − ŷ1 = h Σ (b_i − b̂_i) k_i, its scaled norm `en`; a non-finite trial
  // shrinks h tenfold, en > 1 rejects with the standard factor max(0.2, 0.9 en^(-1/5)).
  Verdict check_error(double& en) {
    using namespace dp5;
    if (!stiff) err = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    en = scaled_norm(err, x, y1);
    if (!std::isfinite(en) || !y1.allFinite()) {
      ++st.steps_rejected;
      h *= 0.1;
      if (!x.allFinite()) {
        st.status = Status::non_finite_state;
        return Verdict::stop;
      }
      return Verdict::retry;
    }
    if (en > 1.0) {
      ++st.steps_rejected;
      h *= std::max(0.2, 0.9 * std::pow(en, stiff ? -0.25 : -0.2));
      return Verdict::retry;
    }
    return Verdict::accept;
  }

  // The accepted step: dense output, event location, output samples, step-size control,
  // then the move to the step's end (at an event: the crossing, in the new mode).
  void accept_step(const StepPlan& plan, double en) {
    ++st.steps_accepted;
    if (stiff) ++st.steps_stiff;
    ro.jacobian_valid = false;  // the next step starts elsewhere
    fit_dense_output();
    const Crossing ev = locate_event();
    const double t_new =
        (ev.i >= 0) ? (ev.s >= 1.0 ? t + h : t + ev.s * h) : (plan.hits_stop ? plan.t_stop : t + h);
    if constexpr (has_dense_hook<Obs, Dopri5Dense<State>>::value)
      obs.dense(dense, ev.i >= 0 ? std::min(ev.s, 1.0) : 1.0);
    // Output samples in (t, t_new]. At a time stop the system changes its input (a new ZOH
    // sample, a reference edge): the samples at the stop itself are taken after
    // on_time_stop below, so a recorded input is right-continuous, u(t_k) = u(t_k⁺).
    // Output times within a few ulps below the stop count as at the stop. t_final is not
    // a stop (nothing is applied after it): the last sample holds the input in force up to
    // the end, u(t_final⁻). (An event located at the very end of a step that ends on a
    // stop: both happen.)
    StepEnd e;
    e.t0 = t;
    e.h = h;
    e.t_new = t_new;
    e.stops_here = plan.hits_stop && t_new < t_final && (ev.i < 0 || ev.s >= 1.0);
    e.at_stop_below =
        e.stops_here ? t_new - 8 * 2.220446049250313e-16 * std::max(1.0, std::abs(t_new)) : t_new;
    record_samples(e, e.stops_here);
    const double h_next = h * pi_step_factor(en);
    if (o.stiff_switching) update_stiffness();
    if (ev.i >= 0) {
      if (ev.s >= 1.0)
        x = y1;
      else
        dense.eval(ev.s, x);
      t = t_new;
      const int old_mode = mode;
      mode = sys.mode_after(ev.i, mode);
      ++st.events;
      if (e.stops_here) sys.on_time_stop(t, x, mode);
      f(t, x, k1);
      obs.step(t, x, mode);
      obs.event(t, x, ev.i, old_mode, mode);
      if (e.stops_here) record_samples(e, false);
      // After an event the step does not grow: min(h_next, h) (fac ≤ 10, so the bound
      // 1e-3·h_next never binds).
      h = std::min(h_next, std::max(h, 1e-3 * h_next));
    } else {
      x = y1;
      t = t_new;
      k1 = k7;  // FSAL
      if (e.stops_here) {
        sys.on_time_stop(t, x, mode);
        f(t, x, k1);
      }
      obs.step(t, x, mode);
      if (e.stops_here) record_samples(e, false);
      h = h_next;
    }
  }

  // Stiffness switching (see the header), after the accepted step [t, t + h] and its next step
  // size from the method that took it.
  void update_stiffness() {
    if (!stiff) {
      // tmp is the sixth stage's argument and k6 = f(t + h, tmp); k7 = f(t + h, y1).
      const double den = (y1 - tmp).squaredNorm();
      const double hl = den > 0 ? h * std::sqrt((k7 - k6).squaredNorm() / den) : 0.0;
      if (hl > 3.25) {
        nonstiff_tests = 0;
        if (++stiff_tests >= 15) {
          stiff = true;
          ++st.switches;
          h_explicit = h;  // held at the stability bound: 3.25/|λ| ≈ h
          below_explicit = 0;
        }
      } else if (++nonstiff_tests >= 6) {
        stiff_tests = 0;
      }
    } else if (h < h_explicit) {
      if (++below_explicit >= 6) {
        stiff = false;
        ++st.switches;
        stiff_tests = nonstiff_tests = 0;
        log_err_prev = std::log(1e-4);
      }
    } else {
      below_explicit = 0;
    }
  }

  // Continuous extension of order 4 on [t, t + h] (HNW I, §II.6; the coefficients r1…r5
  // of Hairer's DOPRI5 code): r2 = y1 − x, r3 = h k1 − r2, r4 = r2 − h k7 − r3, and r5 from
  // the dense-output weights d_i.
  void fit_dense_output() {
    if (stiff) return ro.dense(t, h, x, y1, dense);
    using namespace dp5;
    dense.t0 = t;
    dense.h = h;
    dense.r1 = x;
    dense.r2 = y1 - x;
    dense.r3 = h * k1 - dense.r2;
    dense.r4 = dense.r2 - h * k7 - dense.r3;
    dense.r5 = h * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * k7);
  }

  // The earliest event in the accepted step, located on the dense output.
  Crossing locate_event() {
    Crossing c;
    if constexpr (NE > 0) {
      double s_lo = 0.0;
      if (!bracket_first_crossing(c, s_lo)) return c;
      // Re-check every event on [s_lo, s_hi] and take the earliest root, ending on the
      // crossed side of the surface.
      const double s_hi = c.s;
      double best_s = s_hi;
      int best_i = -1;
      for (int i = 0; i < NE; ++i) {
        const int side = sys.event_side(i, mode);
        dense.eval(s_hi, xt);
        if (sys.event(i, xt) * side >= 0) continue;
        const double b = locate_root(i, side, s_lo, s_hi);
        if (b < best_s || best_i < 0) {
          best_s = b;
          best_i = i;
        }
      }
      c.i = best_i;
      c.s = best_s;
    }
    return c;
  }

  // Probes the event functions at s_j = j/(P+1), j = 1..P+1 (P = event_probes; s = 1 is
  // y1 itself) and stops at the first probe on the crossed side of some surface: the
  // crossing lies in (s_lo, c.s]. A pair of crossings between two probes is not seen.
  bool bracket_first_crossing(Crossing& c, double& s_lo) {
    double s_prev = 0.0;
    const int P = std::max(0, o.event_probes);
    for (int j = 1; j <= P + 1 && c.i < 0; ++j) {
      const double s = (j == P + 1) ? 1.0 : double(j) / (P + 1);
      if (j == P + 1)
        xt = y1;
      else
        dense.eval(s, xt);
      for (int i = 0; i < NE && c.i < 0; ++i) {
        if (sys.event(i, xt) * sys.event_side(i, mode) < 0) {
          c.i = i;  // some surface was crossed in (s_prev, s]: located below
          s_lo = s_prev;
          c.s = s;
        }
      }
      s_prev = s;
    }
    return c.i >= 0;
  }

  // Root of g = side·event_i on the dense output in [a, b], g(a) ≥ 0 > g(b), by the
  // Illinois method (regula falsi that halves the stale end's g when the same end moves
  // twice in a row, which restores superlinear convergence). Returns the end on the
  // crossed side (g ≤ 0).
  double locate_root(int i, int side, double a, double b) {
    dense.eval(a, xt);
    double ga = sys.event(i, xt) * side;  // ≥ 0 (not crossed)
    dense.eval(b, xt);
    double gb = sys.event(i, xt) * side;  // < 0 (crossed)
    int last = 0;
    // Stop at event_tol, or when [a, b] holds no double strictly inside (a long
    // step: h·ulp(s) > event_tol), or after a generous iteration cap.
    for (int iter = 0; (b - a) * h > o.event_tol && iter < 400; ++iter) {
      double s = (ga * b - gb * a) / (ga - gb);
      if (!(s > a && s < b)) s = 0.5 * (a + b);
      if (!(s > a && s < b)) break;
      dense.eval(s, xt);
      const double gs = sys.event(i, xt) * side;
      if (gs <= 0) {  // zero counts as reached: end on the surface
        b = s;
        gb = gs;
        if (last == -1) ga *= 0.5;
        last = -1;
      } else {
        a = s;
        ga = gs;
        if (last == 1) gb *= 0.5;
        last = 1;
      }
    }
    return b;
  }

  // Output samples on the grid in (step start, t_new] (strictly_before_stop: only those
  // below the stop), from the dense output; at the stop itself the state x.
  void record_samples(const StepEnd& e, bool strictly_before_stop) {
    while (true) {
      const double to = next_out_time();
      if (final_sampled) break;
      if (strictly_before_stop ? to >= e.at_stop_below : to > e.t_new) break;
      if (strictly_before_stop || !e.stops_here) {
        dense.eval(std::clamp((to - e.t0) / e.h, 0.0, 1.0), xt);
      } else {
        xt = x;  // at the stop: the state the stop's update was computed at
      }
      if (to >= t_final) final_sampled = true;
      obs.sample(to, xt, mode);
      ++out_j;
    }
  }

  // PI step control (Gustafsson's) with the defaults of Hairer & Wanner's DOPRI5 code
  // (β = 0.04, α = 1/5 - 0.75β, safety 0.9, factor in [0.2, 10]):
  // fac = 0.9 en^-0.17 err_prev^0.04, with ln(err_prev) kept from the previous accepted step.
  double pi_step_factor(double en) {
    if (stiff) {
      const double fac = 0.9 * std::pow(std::max(en, 1e-300), -0.25);
      return std::clamp(std::isfinite(fac) ? fac : 6.0, 0.2, 6.0);
    }
    const double log_en = std::log(std::max(en, 1e-300));
    double fac = 0.9 * std::exp(-0.17 * log_en + 0.04 * log_err_prev);
    fac = std::clamp(std::isfinite(fac) ? fac : 10.0, 0.2, 10.0);
    log_err_prev = std::max(log_en, std::log(1e-4));
    return fac;
  }
};

}  // namespace detail_dp5

// Flattened: the run object is a local of this one function, and nothing takes its address out
// of it, so the compiler keeps its stage vectors as it would local arrays across the law's libm
// calls (with integrate() a method called on it, *this was memory any call might change: the
// floor's own loop slows by 40 % that way; benches/README.md, session 14).
template <class Sys, class Obs>
GTS_FLATTEN IntegratorStats integrate_dopri5(Sys& sys, double t0, const typename Sys::State& x0,
                                             double t_final, const IntegratorOptions& o, Obs& obs) {
  IntegratorStats st;
  detail_dp5::Dopri5Run<Sys, Obs> run(sys, obs, o, t0, x0, t_final, st);
  run.integrate();
  return st;
}

}  // namespace gts
