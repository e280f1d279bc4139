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
// Failures raised by the right-hand side (e.g. the FL law singular) are trusted only at
// accepted states. A failure raised while evaluating the stages of a trial step — whose
// stage states may lie beyond the point where the trajectory itself fails — rejects the
// step and halves it, so the reported failure time converges to the first time the
// trajectory reaches the failure set (to the step-size floor). Systems without
// clear_failure() keep the old behaviour (failure at the first stage that raises it).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>
#include <utility>

#include "sim/integrator_options.hpp"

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

template <class Sys, class Obs>
IntegratorStats integrate_dopri5(Sys& sys, double t0, const typename Sys::State& x0, double t_final,
                                 const IntegratorOptions& o, Obs& obs) {
  using State = typename Sys::State;
  constexpr int NE = Sys::kNumEvents;
  IntegratorStats st;
  State x = x0, k1, k2, k3, k4, k5, k6, k7, y1, xt, tmp, err;
  Dopri5Dense<State> dense;
  double t = t0;
  int mode = sys.initial_mode(x);

  auto f = [&](double tt, const State& xx, State& dx) {
    sys.rhs(tt, xx, mode, dx);
    ++st.rhs_evals;
  };
  auto scaled_norm = [&](const State& v, const State& a, const State& b) {
    double s = 0;
    for (int i = 0; i < Sys::N; ++i) {
      const double sc = o.atol + o.rtol * std::max(std::abs(a[i]), std::abs(b[i]));
      s += (v[i] / sc) * (v[i] / sc);
    }
    return std::sqrt(s / Sys::N);
  };

  // Output grid t0 + j·output_dt, and the end point.
  long out_j = 0;
  auto next_out_time = [&]() {
    const double to = t0 + double(out_j) * o.output_dt;
    return std::min(to, t_final);
  };
  bool final_sampled = false;

  sys.on_time_stop(t, x, mode);
  obs.sample(t, x, mode);
  ++out_j;
  f(t, x, k1);

  // Initial step (Hairer's heuristic).
  double h = o.h_init;
  if (!(h > 0)) {
    const double d0 = scaled_norm(x, x, x), d1n = scaled_norm(k1, x, x);
    double h0 = (d0 < 1e-5 || d1n < 1e-5) ? 1e-6 : 0.01 * d0 / d1n;
    h0 = std::min(h0, t_final - t0);
    tmp = x + h0 * k1;
    f(t + h0, tmp, k2);
    const double d2 = scaled_norm(k2 - k1, x, x) / h0;
    const double m = std::max(d1n, d2);
    const double h1 = m <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / m, 0.2);
    h = std::min(100 * h0, h1);
    // The probe state x + h0 k1 is not on the trajectory: a failure there is not one.
    if constexpr (detail_dp5::has_clear_failure<Sys>::value) {
      if (sys.failure() != Status::ok) {
        sys.clear_failure();
        f(t, x, k1);  // re-raise it if it belongs to the initial state itself
      }
    }
  }

  double log_err_prev = std::log(1e-4);  // PI step control memory: ln(previous error)
  long attempts = 0;
  while (t < t_final) {
    if (sys.failure() != Status::ok) {
      st.status = sys.failure();
      break;
    }
    if (o.interrupt && o.interrupt->load(std::memory_order_relaxed)) {
      st.status = Status::interrupted;
      st.message = "interrupted at t = " + std::to_string(t) + " s";
      break;
    }
    if (++attempts > o.max_steps) {
      st.status = Status::max_steps_exceeded;
      std::ostringstream os;
      os << "step budget of " << o.max_steps << " attempted steps used up at t = " << t;
      st.message = os.str();
      break;
    }
    const double t_stop = std::min(t_final, sys.next_time_stop(t));
    h = std::min(h, o.h_max);
    bool hits_stop = false;
    if (t + h >= t_stop || t + 1.01 * h >= t_stop) {
      h = t_stop - t;
      hits_stop = true;
    }
    const double h_floor = std::max(o.h_min, 16 * 2.220446049250313e-16 * std::abs(t));
    if (h < h_floor && !hits_stop) {
      st.status = Status::step_size_underflow;
      std::ostringstream os;
      os << "step size " << h << " s below " << h_floor << " s at t = " << t;
      st.message = os.str();
      break;
    }
    using namespace dp5;
    tmp = x + h * a21 * k1;
    f(t + c2 * h, tmp, k2);
    tmp = x + h * (a31 * k1 + a32 * k2);
    f(t + c3 * h, tmp, k3);
    tmp = x + h * (a41 * k1 + a42 * k2 + a43 * k3);
    f(t + c4 * h, tmp, k4);
    tmp = x + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4);
    f(t + c5 * h, tmp, k5);
    tmp = x + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5);
    f(t + h, tmp, k6);
    y1 = x + h * (a71 * k1 + a73 * k3 + a74 * k4 + a75 * k5 + a76 * k6);
    f(t + h, y1, k7);
    if (sys.failure() != Status::ok) {
      if constexpr (detail_dp5::has_clear_failure<Sys>::value) {
        // A trial stage failed: retry with half the step, until the step floor.
        if (h * 0.5 >= h_floor) {
          sys.clear_failure();
          ++st.steps_rejected;
          h *= 0.5;
          continue;
        }
      }
      st.status = sys.failure();
      break;
    }
    err = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    double en = scaled_norm(err, x, y1);
    if (!std::isfinite(en) || !y1.allFinite()) {
      ++st.steps_rejected;
      h *= 0.1;
      if (!x.allFinite()) {
        st.status = Status::non_finite_state;
        break;
      }
      continue;
    }
    if (en > 1.0) {
      ++st.steps_rejected;
      h *= std::max(0.2, 0.9 * std::pow(en, -0.2));
      continue;
    }
    // Accepted: dense output on [t, t + h].
    ++st.steps_accepted;
    dense.t0 = t;
    dense.h = h;
    dense.r1 = x;
    dense.r2 = y1 - x;
    dense.r3 = h * k1 - dense.r2;
    dense.r4 = dense.r2 - h * k7 - dense.r3;
    dense.r5 = h * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * k7);

    // Events: earliest crossing among probes s_j = j/(P+1), j = 1..P+1.
    int ev = -1;
    double s_lo = 0.0, s_hi = 1.0;
    if constexpr (NE > 0) {
      double s_prev = 0.0;
      const int P = std::max(0, o.event_probes);
      for (int j = 1; j <= P + 1 && ev < 0; ++j) {
        const double s = (j == P + 1) ? 1.0 : double(j) / (P + 1);
        if (j == P + 1)
          xt = y1;
        else
          dense.eval(s, xt);
        for (int i = 0; i < NE && ev < 0; ++i) {
          if (sys.event(i, xt) * sys.event_side(i, mode) < 0) {
            ev = i;  // some surface was crossed in (s_prev, s]: located below
            s_lo = s_prev;
            s_hi = s;
          }
        }
        s_prev = s;
      }
      if (ev >= 0) {
        // Re-check every event on [s_lo, s_hi] and take the earliest root (Illinois method
        // on the dense output), ending on the crossed side of the surface.
        double best_s = s_hi;
        int best_i = -1;
        for (int i = 0; i < NE; ++i) {
          const int side = sys.event_side(i, mode);
          dense.eval(s_hi, xt);
          if (sys.event(i, xt) * side >= 0) continue;
          double a = s_lo, b = s_hi;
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
          if (b < best_s || best_i < 0) {
            best_s = b;
            best_i = i;
          }
        }
        ev = best_i;
        s_hi = best_s;
      }
    }
    const double t_new =
        (ev >= 0) ? (s_hi >= 1.0 ? t + h : t + s_hi * h) : (hits_stop ? t_stop : t + h);
    if constexpr (detail_dp5::has_dense_hook<Obs, Dopri5Dense<State>>::value)
      obs.dense(dense, ev >= 0 ? std::min(s_hi, 1.0) : 1.0);
    // Output samples in (t, t_new]. At a time stop the system changes its input (a new ZOH
    // sample, a reference edge): the samples at the stop itself are taken after
    // on_time_stop below, so a recorded input is right-continuous, u(t_k) = u(t_k⁺).
    // Output times within a few ulps below the stop count as at the stop. t_final is not
    // a stop (nothing is applied after it): the last sample holds the input in force up to
    // the end, u(t_final⁻). (An event located at the very end of a step that ends on a
    // stop: both happen.)
    const bool stops_here = hits_stop && t_new < t_final && (ev < 0 || s_hi >= 1.0);
    const double t_step0 = t;
    const double at_stop_below =
        stops_here ? t_new - 8 * 2.220446049250313e-16 * std::max(1.0, std::abs(t_new)) : t_new;
    auto emit_samples = [&](bool strictly_before_stop) {
      while (true) {
        const double to = next_out_time();
        if (final_sampled) break;
        if (strictly_before_stop ? to >= at_stop_below : to > t_new) break;
        if (strictly_before_stop || !stops_here) {
          dense.eval(std::clamp((to - t_step0) / h, 0.0, 1.0), xt);
        } else {
          xt = x;  // at the stop: the state the stop's update was computed at
        }
        if (to >= t_final) final_sampled = true;
        obs.sample(to, xt, mode);
        ++out_j;
      }
    };
    emit_samples(stops_here);
    // PI step control with the defaults of Hairer & Wanner's DOPRI5 (β = 0.04,
    // α = 1/5 - 0.75β, safety 0.9, factor in [0.2, 10]).
    // fac = 0.9 en^-0.17 err_prev^0.04, with ln(err_prev) kept from the previous step.
    const double log_en = std::log(std::max(en, 1e-300));
    double fac = 0.9 * std::exp(-0.17 * log_en + 0.04 * log_err_prev);
    fac = std::clamp(std::isfinite(fac) ? fac : 10.0, 0.2, 10.0);
    log_err_prev = std::max(log_en, std::log(1e-4));
    const double h_next = h * fac;
    if (ev >= 0) {
      if (s_hi >= 1.0)
        x = y1;
      else
        dense.eval(s_hi, x);
      t = t_new;
      const int old_mode = mode;
      mode = sys.mode_after(ev, mode);
      ++st.events;
      if (stops_here) sys.on_time_stop(t, x, mode);
      f(t, x, k1);
      obs.step(t, x, mode);
      obs.event(t, x, ev, old_mode, mode);
      if (stops_here) emit_samples(false);
      h = std::min(h_next, std::max(h, 1e-3 * h_next));
    } else {
      x = y1;
      t = t_new;
      k1 = k7;
      if (stops_here) {
        sys.on_time_stop(t, x, mode);
        f(t, x, k1);
      }
      obs.step(t, x, mode);
      if (stops_here) emit_samples(false);
      h = h_next;
    }
    if (!x.allFinite()) {
      st.status = Status::non_finite_state;
      st.message = "state became non-finite";
      break;
    }
  }
  if (st.status == Status::ok && sys.failure() != Status::ok) st.status = sys.failure();
  st.t_end = t;
  return st;
}

}  // namespace gts
