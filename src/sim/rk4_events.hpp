#pragma once
// Mode-locked fixed-step RK4 with event splitting for the hard deadzone (2), templated on
// the scalar (double or ceres::Jet) and on the state size.
//
// The hard deadzone (2) is linear on each contact mode (left flank θ ≤ −α_l, gap, right
// flank θ ≥ α_r; θ = θ_m − N0 θ_l). Each fixed step of size h is integrated with the mode
// locked (the frozen piece `dead_piece` extended beyond its domain). When a switching
// function g = θ − α_r or g = θ + α_l changes sign over the step, the crossing fraction
// s ∈ (0, h) with g(RK4_locked(x, s)) = 0 is located by a safeguarded Newton iteration
// (bracketed, bisection when Newton leaves the bracket) on the double values, and then one
// final Newton step is carried out in the scalar type T:
//     s_T = s − g_T(s) / ġ(s),   ġ(s) = ∂g/∂s of the discrete map (below),
// so that for Jets s_T carries the implicit-function derivative ds/dp = −(∂g/∂p)/(∂g/∂s)
// (ġ: the slope of the discrete map s ↦ g(RK4_locked(x, s)), by a central difference.) The
// state at the crossing is RK4_locked(x, s_T) with the step in T, the mode is switched, and
// the rest h − s_T of the step is integrated in the new mode (several crossings per step are
// handled in a loop). The Jet derivatives are then those of the discrete map itself.
//
// Why: the vector field is continuous across the switching surface (both pieces vanish
// there), so at a transversal crossing the saltation matrix is the identity and the flow is
// C¹ in the parameters and the initial state. Each piece being a smooth ODE, RK4 keeps its
// order 4, and the discrete map is differentiable where plain RK4 on (2) has kinks (a kink
// of D(θ) inside a step costs RK4 its order and makes its result non-smooth in α and k).
//
// Grazing and chattering (documented fallback):
//  * a crossing located within `min_substep`·h of the current point is taken at that point
//    (mode switched, no sub-step): counted in EventStepStats::grazing;
//  * entering a mode at a crossing, the new mode's switching function is ≈ 0 there; if it
//    is negative again at the end of the rest of the step, a point inside with the right
//    sign is searched by halving (a short contact or gap flight inside one step); none found
//    means the trajectory only touched the surface: immediate switch back (grazing);
//  * after `max_crossings` switches in one step the rest of the step is integrated in the
//    mode of the current point's θ with no further splitting: counted in chatter_fallbacks.
// A pair of crossings inside one step that leaves the end on the starting side is not seen
// (as with any end-point sign test); with the sub-step rule ω h ≤ 0.25 a contact or a flight
// shorter than a step only happens near grazing, where the penetration — hence the torque
// missed — is O(h²) small.
//
// System concept (State = Eigen::Matrix<T, N, 1>):
//   void rhs(const T& t, const State& x, Contact mode, State& dx) const;  // mode-locked RHS
// Time is a T because after a crossing the rest of the step starts at t + s_T: a right-hand
// side with time-dependent inputs should evaluate them in T (e.g. τ0 + τ̇·t), else the Jet
// derivatives miss the term (∂f/∂t)·(h − s)·ds/dp and disagree with the discrete map's.
//   T    theta(const State& x) const;    // θ, a LINEAR function of the state (θ̇ = theta(ẋ))
//   T    alpha_l() const;  T alpha_r() const;  // break points of (2)
// No heap allocation: fixed-size Eigen vectors only.
#include <Eigen/Core>
#include <cmath>

#include "model/deadzone.hpp"
#include "model/inline.hpp"
#include "model/scalar.hpp"

namespace gts {

struct EventStepOptions {
  double root_tol = 1e-13;     // crossing fraction located to root_tol·h              [-]
  int max_root_iter = 60;      // safeguarded Newton iterations per crossing
  int max_crossings = 8;       // switches per step before the chattering fallback
  double min_substep = 1e-10;  // crossings closer than this·h are taken at the point  [-]
  int max_halvings = 30;       // search for an inside point after entering a mode
};

struct EventStepStats {
  long steps = 0;
  long crossings = 0;          // located mode switches
  long grazing = 0;            // switches taken at the current point (no sub-step)
  long chatter_fallbacks = 0;  // steps finished without splitting (max_crossings reached)
  long root_iterations = 0;
};

namespace detail_rk4e {

// One classical RK4 step of length h (double or T) in the locked `mode`, from (t, x) with
// k1 = f(t, x) given. Time is a T: after a crossing the rest of the step starts at t + s_T.
template <class T, int N, class Sys, class H>
GTS_FLATTEN void locked_step(const Sys& sys, const T& t, const Eigen::Matrix<T, N, 1>& x,
                             const Eigen::Matrix<T, N, 1>& k1, const H& h, Contact mode,
                             Eigen::Matrix<T, N, 1>& out) {
  Eigen::Matrix<T, N, 1> k2, k3, k4, tmp;
  const H half = h * 0.5;
  const T tm = t + half, te = t + h;
  tmp = x + k1 * half;
  sys.rhs(tm, tmp, mode, k2);
  tmp = x + k2 * half;
  sys.rhs(tm, tmp, mode, k3);
  tmp = x + k3 * h;
  sys.rhs(te, tmp, mode, k4);
  out = x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h * (1.0 / 6.0));
}

// Switching function that ends `mode`, signed so that it is ≥ 0 while the mode holds:
// which = 0: the right break point (g = θ − α_r), which = 1: the left one (g = θ + α_l).
template <class T, class Sys, class State>
T exit_function(const Sys& sys, const State& x, Contact mode, int which) {
  if (which == 0) {
    const T g = sys.theta(x) - sys.alpha_r();
    return mode == Contact::right ? g : T(-g);
  }
  const T g = sys.theta(x) + sys.alpha_l();
  return mode == Contact::left ? T(-g) : g;
}
template <class Sys, class State>
double exit_rate(const Sys& sys, const State& dx, Contact mode, int which) {
  const double r = value_of(sys.theta(dx));  // θ is linear in the state
  if (which == 0) return mode == Contact::right ? r : -r;
  return mode == Contact::left ? -r : r;
}
inline int num_exits(Contact mode) { return mode == Contact::gap ? 2 : 1; }
// Exit index i (0 … num_exits−1) of `mode` → which break point.
inline int exit_which(Contact mode, int i) {
  if (mode == Contact::right) return 0;
  if (mode == Contact::left) return 1;
  return i;
}
inline Contact mode_after_exit(Contact mode, int which) {
  if (mode != Contact::gap) return Contact::gap;
  return which == 0 ? Contact::right : Contact::left;
}

}  // namespace detail_rk4e

// One step x(t) → x(t + h) in hybrid mode `mode` (updated to the mode at t + h).
// `on_crossing(t_c, from, to)` is called at each switch (t_c its double time).
template <class T, int N, class Sys, class OnCrossing>
void rk4_events_step(const Sys& sys, double t, Eigen::Matrix<T, N, 1>& x, double h, Contact& mode,
                     const EventStepOptions& o, EventStepStats* stats, OnCrossing&& on_crossing) {
  using State = Eigen::Matrix<T, N, 1>;
  using namespace detail_rk4e;
  EventStepStats local;
  EventStepStats& st = stats ? *stats : local;
  ++st.steps;
  State k1, trial, xs, dxs;
  T rem = T(h);   // rest of the step (carries ds/dp once a crossing has been taken)
  double tc = t;  // current time (double value)
  T tcT = T(t);   // current time in T (carries −ds/dp of the rest after a crossing)
  int switches = 0;
  for (;;) {
    const double remv = value_of(rem);
    if (remv <= 0.0) return;
    sys.rhs(tcT, x, mode, k1);
    if (switches >= o.max_crossings) {  // chattering fallback: no more splitting
      ++st.chatter_fallbacks;
      mode = contact_of(value_of(sys.theta(x)), value_of(sys.alpha_l()), value_of(sys.alpha_r()));
      sys.rhs(tcT, x, mode, k1);
      locked_step<T, N>(sys, tcT, x, k1, rem, mode, trial);
      x = trial;
      mode = contact_of(value_of(sys.theta(x)), value_of(sys.alpha_l()), value_of(sys.alpha_r()));
      return;
    }
    locked_step<T, N>(sys, tcT, x, k1, rem, mode, trial);
    // Earliest exit crossed at the end of the rest of the step.
    int best_which = -1;
    double best_s = remv;
    T best_sT(0.0);
    State best_x = trial;  // overwritten by the earliest exit (read only when one is found)
    for (int i = 0; i < num_exits(mode); ++i) {
      const int which = exit_which(mode, i);
      double eb = value_of(exit_function<T>(sys, trial, mode, which));
      if (!(eb < 0.0)) continue;
      double a = 0.0, b = remv;
      double ea = value_of(exit_function<T>(sys, x, mode, which));
      if (ea <= 0.0) {
        // On the surface (just entered) or slightly beyond (round-off): find an inside
        // point by halving; none → the trajectory only touches the surface (grazing).
        bool found = false;
        double m = remv;
        for (int q = 0; q < o.max_halvings && !found; ++q) {
          m *= 0.5;
          locked_step<T, N>(sys, tcT, x, k1, m, mode, xs);
          const double em = value_of(exit_function<T>(sys, xs, mode, which));
          if (em > 0.0) {
            found = true;
            a = m;
            ea = em;
          } else if (m < o.min_substep * h) {
            break;
          }
        }
        if (!found) {
          best_which = which;  // earliest possible: at the current point
          best_s = 0.0;
          best_x = x;
          best_sT = T(0.0);
          continue;
        }
        // the crossing is in (a, b) with e(a) > 0 > e(b); a is not the earliest root of a
        // touch at 0, which is the grazing contact just handled by the halving search
      }
      // Safeguarded Newton on the double values: bracket [a, b], e(a) > 0 > e(b).
      double s = a + (b - a) * ea / (ea - eb);
      double es = 0.0, rate = 0.0;
      for (int it = 0; it < o.max_root_iter; ++it) {
        ++st.root_iterations;
        locked_step<T, N>(sys, tcT, x, k1, s, mode, xs);
        sys.rhs(tcT + s, xs, mode, dxs);
        es = value_of(exit_function<T>(sys, xs, mode, which));
        rate = exit_rate(sys, dxs, mode, which);
        if (es > 0.0) {
          a = s;
          ea = es;
        } else if (es < 0.0) {
          b = s;
          eb = es;
        } else {
          break;
        }
        double sn = rate < 0.0 ? s - es / rate : 0.5 * (a + b);
        if (!(sn > a && sn < b)) sn = 0.5 * (a + b);
        const double ds = std::abs(sn - s);
        s = sn;
        if (ds <= o.root_tol * h || b - a <= o.root_tol * h) {
          ++st.root_iterations;
          locked_step<T, N>(sys, tcT, x, k1, s, mode, xs);
          sys.rhs(tcT + s, xs, mode, dxs);
          rate = exit_rate(sys, dxs, mode, which);
          break;
        }
      }
      if (s >= best_s && best_which >= 0) continue;
      // ∂e/∂s of the discrete map s ↦ e(RK4_locked(x, s)) by a central difference (one-sided
      // near the ends): the RHS rate ė differs from it by O((ω s)^4), which at ω h = 0.25
      // puts a 1e-5 relative error into ds/dp — and, because the discrete rest-of-step
      // does not cancel ds exactly (O((ω h)²)), into the Jacobian.
      {
        const double eps = 1e-3 * h;
        const double sp = std::min(s + eps, remv), sm = std::max(s - eps, 0.0);
        if (sp > sm) {
          State xq;
          locked_step<T, N>(sys, tcT, x, k1, sp, mode, xq);
          const double ep = value_of(exit_function<T>(sys, xq, mode, which));
          locked_step<T, N>(sys, tcT, x, k1, sm, mode, xq);
          const double em = value_of(exit_function<T>(sys, xq, mode, which));
          const double slope = (ep - em) / (sp - sm);
          if (slope < 0.0) rate = slope;
        }
      }
      // Final Newton step in T: s_T = s − e_T(s)/ė(s) carries ds/dp for Jets.
      const T eT = exit_function<T>(sys, xs, mode, which);
      T sT = T(s);
      State xc = xs;
      if (rate < 0.0) {
        const T delta = -eT / rate;  // value ≈ 0, derivatives −(∂e/∂p)/ė
        sT = sT + delta;
        // The crossing state of the discrete map, RK4_locked(x, s_T) with the step in T (not
        // x(s) + ẋ(s)·δ: ∂RK4/∂s differs from ẋ by O((ω s)^4), an error of 1e-5 relative in
        // the Jacobian at ω h = 0.25).
        locked_step<T, N>(sys, tcT, x, k1, sT, mode, xc);
      }
      best_which = which;
      best_s = s;
      best_sT = sT;
      best_x = xc;
    }
    if (best_which < 0) {  // no crossing: accept the locked step
      x = trial;
      return;
    }
    ++st.crossings;
    ++switches;
    if (best_s < o.min_substep * h) {  // grazing: switch at the current point
      ++st.grazing;
      const Contact from = mode;
      mode = mode_after_exit(mode, best_which);
      on_crossing(tc, from, mode);
      continue;
    }
    x = best_x;
    rem = rem - best_sT;
    tc += best_s;
    tcT = tcT + best_sT;
    const Contact from = mode;
    mode = mode_after_exit(mode, best_which);
    on_crossing(tc, from, mode);
  }
}

template <class T, int N, class Sys>
void rk4_events_step(const Sys& sys, double t, Eigen::Matrix<T, N, 1>& x, double h, Contact& mode,
                     const EventStepOptions& o = EventStepOptions(),
                     EventStepStats* stats = nullptr) {
  rk4_events_step<T, N>(sys, t, x, h, mode, o, stats, [](double, Contact, Contact) {});
}

// n steps of size h from t0 in hybrid mode `mode`; `after_step(i, t, x, mode)` after step i
// (1-based).
template <class T, int N, class Sys, class After>
void rk4_events_integrate(const Sys& sys, double t0, Eigen::Matrix<T, N, 1>& x, double h, long n,
                          Contact& mode, After&& after_step,
                          const EventStepOptions& o = EventStepOptions(),
                          EventStepStats* stats = nullptr) {
  for (long i = 1; i <= n; ++i) {
    rk4_events_step<T, N>(sys, t0 + double(i - 1) * h, x, h, mode, o, stats);
    after_step(i, t0 + double(i) * h, x, mode);
  }
}

// The contact mode of a state (for the first step).
template <class T, int N, class Sys>
Contact initial_contact(const Sys& sys, const Eigen::Matrix<T, N, 1>& x) {
  return contact_of(value_of(sys.theta(x)), value_of(sys.alpha_l()), value_of(sys.alpha_r()));
}

}  // namespace gts
