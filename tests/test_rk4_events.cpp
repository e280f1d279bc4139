// Mode-locked RK4 with event splitting (sim/rk4_events.hpp) on the open-loop plant (14)
// with the hard deadzone (2), driven by a smooth torque that pushes the gear back and forth
// through the gap: order 4 against DOPRI5 (rtol 1e-12, events located) where plain RK4 on
// (2) loses its order; crossing times against DOPRI5's event times; Jet derivatives against
// central differences; and the derivative continuous in α_r where plain RK4's jumps.
#include <ceres/jet.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "model/plant.hpp"
#include "sim/dopri5.hpp"
#include "sim/rk4.hpp"
#include "sim/rk4_events.hpp"

using namespace gts;

namespace {

template <class T>
T drive_torque(const T& t) {
  using std::sin;
  return 0.02 * sin(2 * M_PI * 0.5 * t) + 0.006 * sin(2 * M_PI * 1.7 * t + 0.4);
}

// The plant with its deadzone piece locked to `mode` (the rk4_events system concept).
template <class T>
struct LockedPlant {
  PlantParamsT<T> p;
  void rhs(const T& t, const PlantState<T>& x, Contact mode, PlantState<T>& dx) const {
    dx = plant_rhs_given_torque(x, drive_torque(t), dead_piece(theta(x), p, mode), p);
  }
  T theta(const PlantState<T>& x) const { return x[2] - p.N0 * x[0]; }
  T alpha_l() const { return p.alpha_l; }
  T alpha_r() const { return p.alpha_r; }
};

// The same plant for integrate_dopri5 (mode-locked, events at θ = α_r and θ = −α_l).
struct Dp5Plant {
  static constexpr int N = 4;
  static constexpr int kNumEvents = 2;
  using State = PlantState<double>;
  LockedPlant<double> f;
  int initial_mode(const State& x) const {
    return int(contact_of(f.theta(x), f.p.alpha_l, f.p.alpha_r));
  }
  void rhs(double t, const State& x, int mode, State& dx) const { f.rhs(t, x, Contact(mode), dx); }
  double event(int i, const State& x) const {
    return i == 0 ? f.theta(x) - f.p.alpha_r : f.theta(x) + f.p.alpha_l;
  }
  int event_side(int i, int mode) const {
    if (i == 0) return mode == int(Contact::right) ? 1 : -1;
    return mode == int(Contact::left) ? -1 : 1;
  }
  int mode_after(int i, int mode) const {
    if (i == 0) return mode == int(Contact::right) ? int(Contact::gap) : int(Contact::right);
    return mode == int(Contact::left) ? int(Contact::gap) : int(Contact::left);
  }
  double next_time_stop(double) const { return std::numeric_limits<double>::infinity(); }
  void on_time_stop(double, const State&, int) {}
  Status failure() const { return Status::ok; }
};
struct Dp5Obs {
  PlantState<double> last;
  std::vector<double> events;
  void sample(double, const PlantState<double>&, int) {}
  void step(double, const PlantState<double>& x, int) { last = x; }
  void event(double t, const PlantState<double>&, int, int, int) { events.push_back(t); }
};

PlantParams paper_plant() { return PlantParams{}; }  // Table I
constexpr double kT = 4.0;

PlantState<double> reference_end(const PlantParams& p, std::vector<double>* events) {
  Dp5Plant sys{LockedPlant<double>{p}};
  Dp5Obs obs;
  IntegratorOptions o;
  o.rtol = 1e-12;
  o.atol = 1e-15;
  o.event_tol = 1e-14;
  o.output_dt = kT;
  const IntegratorStats st = integrate_dopri5(sys, 0.0, PlantState<double>::Zero(), kT, o, obs);
  REQUIRE(st.status == Status::ok);
  if (events) *events = obs.events;
  return obs.last;
}

template <class T>
PlantState<T> events_end(const PlantParamsT<T>& p, const PlantState<T>& x0, long n,
                         std::vector<double>* crossings = nullptr,
                         EventStepStats* stats = nullptr) {
  const LockedPlant<T> sys{p};
  PlantState<T> x = x0;
  Contact mode = initial_contact<T, 4>(sys, x);
  const double h = kT / double(n);
  for (long i = 0; i < n; ++i)
    rk4_events_step<T, 4>(sys, double(i) * h, x, h, mode, EventStepOptions(), stats,
                          [&](double t, Contact, Contact) {
                            if (crossings) crossings->push_back(t);
                          });
  return x;
}

template <class T>
PlantState<T> plain_end(const PlantParamsT<T>& p, const PlantState<T>& x0, long n) {
  auto f = [&](double t, const PlantState<T>& x, PlantState<T>& dx) {
    dx = plant_rhs_given_torque(x, T(drive_torque(t)), dead_hard(T(x[2] - p.N0 * x[0]), p), p);
  };
  PlantState<T> x = x0;
  rk4_integrate<T, 4>(f, 0.0, x, kT / double(n), n, [](long, double, const PlantState<T>&) {});
  return x;
}

double state_err(const PlantState<double>& a, const PlantState<double>& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("rk4_events: order 4 with contact switches, plain RK4 loses it", "[rk4_events]") {
  const PlantParams p = paper_plant();
  std::vector<double> ev;
  const PlantState<double> ref = reference_end(p, &ev);
  INFO("DOPRI5 contact events: " << ev.size());
  REQUIRE(ev.size() >= 6);  // the trajectory crosses the gap and bounces on both flanks
  const PlantState<double> x0 = PlantState<double>::Zero();
  double plain_min_ratio = 1e9, e_fine = 0, q_fine = 0;
  for (long n : {400L, 800L}) {  // h = 10 ms, 5 ms (ω h ≤ 0.07)
    const double e1 = state_err(events_end(p, x0, n), ref);
    const double e2 = state_err(events_end(p, x0, 2 * n), ref);
    const double q1 = state_err(plain_end(p, x0, n), ref);
    const double q2 = state_err(plain_end(p, x0, 2 * n), ref);
    INFO("n " << n << ": events err " << e1 << ", ratio h/(h/2) " << e1 / e2 << " | plain RK4 err "
              << q1 << ", ratio " << q1 / q2);
    CHECK(e1 / e2 > 14.0);  // order 4: 2^4 = 16
    CHECK(e1 / e2 < 18.5);
    plain_min_ratio = std::min(plain_min_ratio, q1 / q2);
    e_fine = e2;
    q_fine = q2;
  }
  INFO("plain RK4's worst ratio " << plain_min_ratio << "; at h = 2.5 ms events err " << e_fine
                                  << ", plain " << q_fine);
  CHECK(plain_min_ratio < 8.0);    // plain RK4 on (2) does not keep order 4 ...
  CHECK(q_fine > 100.0 * e_fine);  // ... and is far less accurate at the same step
}

TEST_CASE("rk4_events: crossing times agree with DOPRI5 events", "[rk4_events]") {
  const PlantParams p = paper_plant();
  std::vector<double> ev, cr;
  reference_end(p, &ev);
  EventStepStats st;
  events_end(p, PlantState<double>(PlantState<double>::Zero()), 800, &cr, &st);
  REQUIRE(cr.size() == ev.size());
  double worst = 0;
  for (size_t i = 0; i < ev.size(); ++i) worst = std::max(worst, std::abs(cr[i] - ev[i]));
  INFO("worst crossing-time error " << worst << " s at h = 5 ms; grazing " << st.grazing
                                    << ", fallbacks " << st.chatter_fallbacks
                                    << ", root iterations " << st.root_iterations);
  CHECK(st.crossings == long(ev.size()));
  CHECK(st.grazing == 0);
  CHECK(st.chatter_fallbacks == 0);
  CHECK(worst < 1e-7);  // 2e-5 h: the crossing carries RK4's O(h^4) state error only
  CHECK(double(st.root_iterations) / double(st.crossings) < 6.0);  // Newton converges fast
}

TEST_CASE("rk4_events: Jet derivatives equal central differences", "[rk4_events]") {
  using J = ceres::Jet<double, 3>;
  const PlantParams p = paper_plant();
  const long n = 400;
  PlantParamsT<J> pj = p.cast<J>();
  pj.alpha_r.v[0] = 1;
  pj.k_l.v[1] = 1;
  PlantState<J> xj = PlantState<J>::Zero();
  xj[2] = J(1e-4);
  xj[2].v[2] = 1;
  const PlantState<J> ej = events_end(pj, xj, n);
  PlantState<double> x0 = PlantState<double>::Zero();
  x0[2] = 1e-4;
  for (int d = 0; d < 3; ++d) {
    const double base = d == 0 ? p.alpha_r : d == 1 ? p.k_l : x0[2];
    const double del = d == 2 ? 1e-8 : 1e-6 * std::abs(base);  // state: absolute
    auto run = [&](double sign) {
      PlantParams q = p;
      PlantState<double> x = x0;
      if (d == 0) q.alpha_r += sign * del;
      if (d == 1) q.k_l += sign * del;
      if (d == 2) x[2] += sign * del;
      return events_end(q, x, n);
    };
    const PlantState<double> fd = (run(1) - run(-1)) / (2 * del);
    PlantState<double> jet;
    for (int c = 0; c < 4; ++c) jet[c] = ej[c].v[d];
    const double rel = (jet - fd).cwiseAbs().maxCoeff() / fd.cwiseAbs().maxCoeff();
    INFO("direction " << d << " (alpha_r, k_l, theta_m(0)): jet " << jet.transpose() << " | fd "
                      << fd.transpose() << " | relative " << rel);
    CHECK(rel < 1e-6);
  }
}

TEST_CASE("rk4_events: derivative continuous in alpha_r, plain RK4's jumps", "[rk4_events]") {
  const PlantParams p = paper_plant();
  const long n = 400;
  auto max_slope_jump = [&](bool events, double dalpha, int m) {
    std::vector<double> v(m + 1);
    for (int j = 0; j <= m; ++j) {
      PlantParams q = p;
      q.alpha_r = p.alpha_r + j * dalpha;
      const PlantState<double> x =
          events ? events_end(q, PlantState<double>(PlantState<double>::Zero()), n)
                 : plain_end(q, PlantState<double>(PlantState<double>::Zero()), n);
      v[j] = x[0];
    }
    double worst = 0;
    for (int j = 0; j + 2 <= m; ++j)
      worst = std::max(worst, std::abs((v[j + 2] - 2 * v[j + 1] + v[j]) / dalpha));
    return worst;
  };
  const double d1 = 2e-7;
  const double ev1 = max_slope_jump(true, d1, 100), ev2 = max_slope_jump(true, d1 / 2, 200);
  const double pl1 = max_slope_jump(false, d1, 100), pl2 = max_slope_jump(false, d1 / 2, 200);
  // Largest change of the finite-difference slope between neighbouring grid points: for a
  // derivative that is continuous (Lipschitz) it halves with the grid spacing; a jump stays.
  INFO("largest slope change, spacing 2e-7 and 1e-7: events "
       << ev1 << ", " << ev2 << " (ratio " << ev1 / ev2 << ") | plain RK4 " << pl1 << ", " << pl2
       << " (ratio " << pl1 / pl2 << ")");
  CHECK(ev1 / ev2 > 1.8);
  CHECK(ev1 / ev2 < 2.2);
  CHECK(pl1 / pl2 < 1.2);
  CHECK(pl2 > 10.0 * ev2);
}
