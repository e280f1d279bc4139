// Benchmark of one 10 s paper-step simulation (issue 2, "Performance").
//
// The case: Table I plant with the hard deadzone (2) (the true plant), the derived
// feedback-linearising law (17),(21) (ControllerType::fl) with soft degree ϱ = 20 in the
// law, poles −3 ×4 (k = [81, 108, 54, 12]), x0 = (2, 0.5, 10, 1), step r = 2, t ∈ [0, 10] s,
// DOPRI5 rtol = 1e-8, atol = 1e-10 (the values of problems/paper_fl_step_rho20.yaml; the
// SciPy peer benches/peer_scipy.py uses the same pair).
//
// Benchmarks (each reports steps, rejected steps, rhs evaluations, events and heap
// allocations per run as counters):
//   BM_fl_dopri5_final       simulate() with output_dt = t_final (two output samples):
//                            the integration kernel plus simulate()'s fixed set-up.
//   BM_fl_dopri5_record_1ms  simulate() recording the trajectory every 1 ms (10 001 rows).
//   BM_fl_dopri5_kernel      integrate_dopri5 on ClosedLoop with an observer that records
//                            nothing: the bare kernel.
//   BM_fl_floor_dopri5       the floor: a hand-written mode-locked DOPRI5 of the same loop
//                            (floor_dp5 below), checked to take the same steps and end in the
//                            same state. After the run the bench prints kernel / floor (CPU
//                            medians with --benchmark_repetitions); issue 15's goal ≤ 1.15.
//   BM_pd_dopri5_final / _record_1ms   the PD law (25) (kp = 0.5, kd = 0.05), same 10 s.
//   BM_fl_auto_tol/T/n, BM_fl_dopri5_tol/T/n
//                                      the FL step over T s (final state only) at rtol 10^-n
//                                      (atol rtol/100), with the default method auto (RODAS4
//                                      once the loop rests, stiff) and explicit DOPRI5 alone:
//                                      benches/long_horizon.py.
//   BM_fl_rk4_final / _record_1ms      fixed-step RK4, h = 1e-4 s (100 000 steps).
//   BM_fl_rhs / BM_pd_rhs    one isolated closed-loop right-hand side call (ClosedLoop::rhs)
//                            cycling 8 fixed states (cheaper than an in-loop call; the
//                            perf profile of sim_vs_scipy.py gives the in-loop split).
//
// Modes handled before benchmark::Initialize (used by benches/sim_vs_scipy.py):
//   --print-final [--case=fl|pd] [--rtol=X] [--atol=X] [--no-file-check]
//        [--t-final=T] [--method=auto|dopri5]
//        run the case once (output_dt = t_final; default 10 s, method auto) and print one JSON
//        line with the status, t_end, the final 6-state X(t_final), the integrator counters,
//        and whether the same run loaded from the embedded
//        problems/paper_{fl_step_rho20,pd_step}.yaml (t_final, output_dt and method set
//        alike) ends in a bit-identical state.
//   --check-alloc
//        count calls of the global operator new during whole runs at rtol = 1e-6, 1e-8,
//        1e-10 (so with different step counts), FL and PD, for the bare kernel and for
//        simulate() with 1 ms recording; print a table; exit 1 if the kernel allocates at
//        all or if simulate()'s count grows with the number of steps beyond its event list.
//        (operator new only: Eigen's own malloc path is not seen here; sim_vs_scipy.py
//        cross-checks malloc totals under valgrind.)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <new>
#include <string>
#include <vector>

// First, in its own block: sim/closed_loop.hpp uses gts::Status without including
// model/errors.hpp itself (reported to the lead; not changed here).
#include "io/problem.hpp"
#include "model/errors.hpp"
#include "sim/closed_loop.hpp"
#include "sim/dopri5.hpp"
#include "sim/integrate_closed_loop.hpp"
#include "sim/simulate.hpp"

// ---- counting global operator new (bench-only check: no heap allocation per step) ----
namespace {
std::atomic<long> g_heap_allocs{0};
}  // namespace
// Not inlined, so that tools which replace operator new/delete themselves (valgrind) see
// every call go through the replaced symbols.
#if defined(__GNUC__)
#define GTS_BENCH_NOINLINE __attribute__((noinline))
#else
#define GTS_BENCH_NOINLINE
#endif

GTS_BENCH_NOINLINE void* operator new(std::size_t n) {
  g_heap_allocs.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
GTS_BENCH_NOINLINE void* operator new[](std::size_t n) {
  g_heap_allocs.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
GTS_BENCH_NOINLINE void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  g_heap_allocs.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
GTS_BENCH_NOINLINE void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  g_heap_allocs.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
// GCC 12 flags free() in a replaced operator delete as "mismatched" with operator new
// (a false positive: both replacements use malloc/free).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
GTS_BENCH_NOINLINE void operator delete(void* p) noexcept { std::free(p); }
GTS_BENCH_NOINLINE void operator delete[](void* p) noexcept { std::free(p); }
GTS_BENCH_NOINLINE void operator delete(void* p, std::size_t) noexcept { std::free(p); }
GTS_BENCH_NOINLINE void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

using gts::ControllerType;
using gts::IntegrationMethod;

constexpr double kTFinal = 10.0;
constexpr double kRtol = 1e-8;
constexpr double kAtol = 1e-10;

// The paper-step problem (problems/paper_fl_step_rho20.yaml, built in code so the bench
// does not depend on the YAML loader).
gts::SimulationProblem paper_step(ControllerType type, IntegrationMethod method, double output_dt,
                                  double rtol = kRtol, double atol = kAtol) {
  gts::SimulationProblem pb;
  pb.plant.J_m = 0.01;  // Table I (SI units)
  pb.plant.J_l = 0.5;
  pb.plant.c_m = 0.1;
  pb.plant.c_l = 0.12;
  pb.plant.N0 = 5.0;
  pb.plant.k_l = 0.2;
  pb.plant.k_r = 0.3;
  pb.plant.alpha_l = 0.002;
  pb.plant.alpha_r = 0.001;
  pb.plant_model.kind = gts::DeadzoneKind::hard;
  pb.controller.type = type;
  pb.controller.rho = 20.0;
  pb.controller.poles = {-3.0, -3.0, -3.0, -3.0};
  pb.controller.gains = gts::place_poles(pb.controller.poles);
  pb.controller.kp = 0.5;
  pb.controller.kd = 0.05;
  pb.reference.type = gts::Reference::Type::step;
  pb.reference.value = 2.0;
  pb.reference.time = 0.0;
  pb.x0 << 2.0, 0.5, 10.0, 1.0;
  pb.t_final = kTFinal;
  pb.integrator.rtol = rtol;
  pb.integrator.atol = atol;
  pb.integrator.output_dt = output_dt;
  pb.method = method;
  pb.rk4_dt = 1e-4;
  return pb;
}

// Observer for integrate_dopri5 that records nothing except the last sample.
struct LastSample {
  gts::ClosedLoop::State x_last;
  double t_last = 0.0;
  void sample(double t, const gts::ClosedLoop::State& x, int) {
    t_last = t;
    x_last = x;
  }
  void step(double, const gts::ClosedLoop::State&, int) {}
  void event(double, const gts::ClosedLoop::State&, int, int, int) {}
};

void set_counters(benchmark::State& state, const gts::IntegratorStats& s, long allocs) {
  state.counters["steps"] = double(s.steps_accepted);
  state.counters["rejected"] = double(s.steps_rejected);
  state.counters["rhs_evals"] = double(s.rhs_evals);
  state.counters["events"] = double(s.events);
  state.counters["steps_stiff"] = double(s.steps_stiff);
  state.counters["heap_allocs"] = double(allocs);
}

void run_simulate(benchmark::State& state, const gts::SimulationProblem& pb) {
  gts::IntegratorStats last;
  long allocs = 0;
  for (auto _ : state) {
    const long a0 = g_heap_allocs.load(std::memory_order_relaxed);
    gts::SimulationResult r = gts::simulate(pb);
    allocs = g_heap_allocs.load(std::memory_order_relaxed) - a0;
    benchmark::DoNotOptimize(r.traj.x.back());
    if (r.stats.status != gts::Status::ok) {
      state.SkipWithError(gts::to_string(r.stats.status));
      break;
    }
    last = r.stats;
  }
  set_counters(state, last, allocs);
}

void BM_fl_dopri5_final(benchmark::State& state) {
  run_simulate(state, paper_step(ControllerType::fl, IntegrationMethod::dopri5, kTFinal));
}
void BM_fl_dopri5_record_1ms(benchmark::State& state) {
  run_simulate(state, paper_step(ControllerType::fl, IntegrationMethod::dopri5, 1e-3));
}
void BM_pd_dopri5_final(benchmark::State& state) {
  run_simulate(state, paper_step(ControllerType::pd, IntegrationMethod::dopri5, kTFinal));
}
void BM_pd_dopri5_record_1ms(benchmark::State& state) {
  run_simulate(state, paper_step(ControllerType::pd, IntegrationMethod::dopri5, 1e-3));
}
// The long horizon (issue 15, goal 2): the paper step over Args {t_final [s], n}, final state
// only, rtol = 10^-n and atol = rtol / 100, with the default method auto (DOPRI5, RODAS4 while
// stiff: the loop at rest) or explicit DOPRI5 alone.
void run_fl_horizon(benchmark::State& state, bool stiff_switching) {
  const double t_final = double(state.range(0));
  const double rtol = std::pow(10.0, -double(state.range(1)));
  gts::SimulationProblem pb =
      paper_step(ControllerType::fl, IntegrationMethod::dopri5, t_final, rtol, rtol * 1e-2);
  pb.t_final = t_final;
  pb.integrator.stiff_switching = stiff_switching;
  run_simulate(state, pb);
}
void BM_fl_auto_tol(benchmark::State& state) { run_fl_horizon(state, true); }
void BM_fl_dopri5_tol(benchmark::State& state) { run_fl_horizon(state, false); }
void BM_fl_rk4_final(benchmark::State& state) {
  run_simulate(state, paper_step(ControllerType::fl, IntegrationMethod::rk4, kTFinal));
}
void BM_fl_rk4_record_1ms(benchmark::State& state) {
  run_simulate(state, paper_step(ControllerType::fl, IntegrationMethod::rk4, 1e-3));
}

// The bare kernel on a prepared closed loop. `allocs` receives the number of operator new
// calls made by integrate_dopri5 itself (set-up of the loop, which copies the controller
// spec and its pole list, is outside the count).
gts::IntegratorStats run_kernel(const gts::SimulationProblem& pb, LastSample& obs, long* allocs) {
  gts::ClosedLoop loop(pb.plant, pb.plant_model, pb.controller, pb.reference);
  const gts::LoopState<double> X0 = gts::initial_loop_state(pb);
  const long a0 = g_heap_allocs.load(std::memory_order_relaxed);
  gts::IntegratorStats s =
      gts::integrate_closed_loop(loop, 0.0, X0, pb.t_final, pb.integrator, obs);
  *allocs = g_heap_allocs.load(std::memory_order_relaxed) - a0;
  return s;
}

void BM_fl_dopri5_kernel(benchmark::State& state) {
  const gts::SimulationProblem pb =
      paper_step(ControllerType::fl, IntegrationMethod::dopri5, kTFinal);
  gts::IntegratorStats last;
  long allocs = 0;
  for (auto _ : state) {
    LastSample obs;
    const gts::IntegratorStats s = run_kernel(pb, obs, &allocs);
    benchmark::DoNotOptimize(obs.x_last);
    if (s.status != gts::Status::ok) {
      state.SkipWithError(gts::to_string(s.status));
      break;
    }
    last = s;
  }
  set_counters(state, last, allocs);
}

// ---- the floor: a hand-written mode-locked DOPRI5 of the same loop ----------------------
// What an expert would write for this one system: plain arrays, the law (15),(17),(21) with
// its invariants (1/J_l, 1/ϱ, ϱk², …) folded in once, the hard deadzone's active piece (2)
// and the plant (14), inlined into one loop. Same method as integrate_dopri5: DOPRI5 with
// Hairer's starting step, the PI step control, 4 interior event probes per step and the
// Illinois root finder on the dense output, the step cut at the crossing and the mode switched
// there. The 6-state loop of ClosedLoop is kept (the observer's two states have zero
// derivatives under FL) so the scaled error norms, hence the step sizes, are the same.
// BM_fl_floor_dopri5 checks (once, before timing) that it takes the same accepted/rejected
// steps and events as the kernel and ends within 5e-13 (relative) of the kernel's state.
namespace floor_dp5 {

constexpr int N = 6;
using Vec = std::array<double, N>;

struct Law {
  double N0, c_l, c_m, inv_Jl, inv_Jm, J_l, J_m, k_l, k_r, alpha_l, alpha_r;
  double rho, inv_rho, rho_kr, rho_kl, rho_kr2, rho_kl2, iota_min_abs;
  double k0, k1, k2, k3, kg_r;
  bool singular = false;

  explicit Law(const gts::SimulationProblem& pb) {
    const gts::PlantParams& p = pb.plant;
    N0 = p.N0;
    c_l = p.c_l;
    c_m = p.c_m;
    J_l = p.J_l;
    J_m = p.J_m;
    inv_Jl = 1.0 / p.J_l;
    inv_Jm = 1.0 / p.J_m;
    k_l = p.k_l;
    k_r = p.k_r;
    alpha_l = p.alpha_l;
    alpha_r = p.alpha_r;
    rho = pb.controller.rho;
    inv_rho = 1.0 / rho;
    rho_kr = rho * k_r;
    rho_kl = rho * k_l;
    rho_kr2 = rho * k_r * k_r;
    rho_kl2 = rho * k_l * k_l;
    iota_min_abs = pb.controller.iota_min * std::min(k_l, k_r);
    const auto& g = pb.controller.gains;
    k0 = g.k[0];
    k1 = g.k[1];
    k2 = g.k[2];
    k3 = g.k[3];
    kg_r = g.k_g * pb.reference.value;  // a step from t = 0: r constant
  }

  // The closed loop: FL torque from T_s, ι, λ (3),(16) (two exp, two log1p), the
  // coordinates (15), u (21), τ (17, derived form), then (14) with the frozen piece of (2).
  void rhs(const Vec& x, int mode, Vec& dx) {
    const double th = x[2] - N0 * x[0];
    const double thd = x[3] - N0 * x[1];
    const double dr = th - alpha_r, dl = -(th + alpha_l);
    const double a = rho_kr * dr, b = rho_kl * dl;
    const bool ap = a > 0.0, bp = b > 0.0;
    const double ea = std::exp(ap ? -a : a), eb = std::exp(bp ? -b : b);
    const double ia = 1.0 / (1.0 + ea), ib = 1.0 / (1.0 + eb);
    const double spa = std::log1p(ea) * inv_rho, spb = std::log1p(eb) * inv_rho;
    const double Ts = (ap ? k_r * dr + spa : spa) - (bp ? k_l * dl + spb : spb);
    const double iota = k_r * (ap ? ia : ea * ia) + k_l * (bp ? ib : eb * ib);
    const double lambda = rho_kr2 * ea * ia * ia - rho_kl2 * eb * ib * ib;
    const double z3 = (N0 * Ts - c_l * x[1]) * inv_Jl;
    const double z4 = (N0 * iota * thd - c_l * z3) * inv_Jl;
    const double u = -(k0 * x[0] + k1 * x[1] + k2 * z3 + k3 * z4) + kg_r;
    const double N0i = N0 * iota;
    if (!(iota > iota_min_abs)) singular = true;
    const double tau = J_m / N0i * (J_l * u - N0 * lambda * thd * thd + N0 * N0i * z3 + c_l * z4) +
                       Ts + c_m * x[3];
    const double D = mode > 0 ? k_r * dr : mode < 0 ? k_l * (th + alpha_l) : 0.0;
    dx[0] = x[1];
    dx[1] = (N0 * D - c_l * x[1]) * inv_Jl;
    dx[2] = x[3];
    dx[3] = (tau - D - c_m * x[3]) * inv_Jm;
    dx[4] = 0.0;
    dx[5] = 0.0;
  }
  double theta(const Vec& x) const { return x[2] - N0 * x[0]; }
};

struct Result {
  Vec x;
  long steps = 0, rejected = 0, rhs_evals = 0, events = 0;
  bool ok = true;
};

// DOPRI5 (HNW I §II.5), the same tableau as sim/dopri5.hpp.
Result integrate(Law& law, const Vec& x0, double t_final, const gts::IntegratorOptions& o) {
  using namespace gts::dp5;
  Result R;
  Vec x = x0, k1, k2, k3, k4, k5, k6, k7, y1, tmp, r2, r3, r4, r5, xt;
  auto norm = [&](const Vec& v, const Vec& a, const Vec& b) {
    double s = 0;
    for (int i = 0; i < N; ++i) {
      const double sc = o.atol + o.rtol * std::max(std::abs(a[i]), std::abs(b[i]));
      s += (v[i] / sc) * (v[i] / sc);
    }
    return std::sqrt(s / N);
  };
  auto g_th = [&](const Vec& v) { return law.theta(v); };
  double th0 = g_th(x);
  int mode = th0 >= law.alpha_r ? 1 : th0 <= -law.alpha_l ? -1 : 0;
  auto f = [&](const Vec& xx, Vec& dx) {
    law.rhs(xx, mode, dx);
    ++R.rhs_evals;
  };
  auto dense = [&](double s, Vec& out) {
    const double s1 = 1.0 - s;
    for (int i = 0; i < N; ++i)
      out[i] = x[i] + s * (r2[i] + s1 * (r3[i] + s * (r4[i] + s1 * r5[i])));
  };
  // Event g0 = θ - α_r, g1 = θ + α_l, as side·g ≥ 0 while in `mode`.
  auto ev = [&](int i, const Vec& v) {
    const double th = g_th(v);
    return i == 0 ? (mode == 1 ? 1.0 : -1.0) * (th - law.alpha_r)
                  : (mode == -1 ? -1.0 : 1.0) * (th + law.alpha_l);
  };
  double t = 0.0;
  f(x, k1);
  // Hairer's starting step.
  double h;
  {
    const double d0 = norm(x, x, x), d1 = norm(k1, x, x);
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    h0 = std::min(h0, t_final);
    for (int i = 0; i < N; ++i) tmp[i] = x[i] + h0 * k1[i];
    f(tmp, k2);
    for (int i = 0; i < N; ++i) r2[i] = k2[i] - k1[i];
    const double d2 = norm(r2, x, x) / h0;
    const double m = std::max(d1, d2);
    const double h1 = m <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / m, 0.2);
    h = std::min(100 * h0, h1);
  }
  double log_err_prev = std::log(1e-4);
  while (t < t_final && !law.singular) {
    const bool hits_end = t + h >= t_final || t + 1.01 * h >= t_final;
    if (hits_end) h = t_final - t;
    for (int i = 0; i < N; ++i) tmp[i] = x[i] + h * a21 * k1[i];
    f(tmp, k2);
    for (int i = 0; i < N; ++i) tmp[i] = x[i] + h * (a31 * k1[i] + a32 * k2[i]);
    f(tmp, k3);
    for (int i = 0; i < N; ++i) tmp[i] = x[i] + h * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
    f(tmp, k4);
    for (int i = 0; i < N; ++i)
      tmp[i] = x[i] + h * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
    f(tmp, k5);
    for (int i = 0; i < N; ++i)
      tmp[i] = x[i] + h * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
    f(tmp, k6);
    for (int i = 0; i < N; ++i)
      y1[i] = x[i] + h * (a71 * k1[i] + a73 * k3[i] + a74 * k4[i] + a75 * k5[i] + a76 * k6[i]);
    f(y1, k7);
    for (int i = 0; i < N; ++i)
      tmp[i] = h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
    const double en = norm(tmp, x, y1);
    if (!std::isfinite(en)) {
      R.ok = false;
      break;
    }
    if (en > 1.0) {
      ++R.rejected;
      h *= std::max(0.2, 0.9 * std::pow(en, -0.2));
      continue;
    }
    ++R.steps;
    // Dense output (HNW I §II.6).
    for (int i = 0; i < N; ++i) {
      r2[i] = y1[i] - x[i];
      r3[i] = h * k1[i] - r2[i];
      r4[i] = r2[i] - h * k7[i] - r3[i];
      r5[i] = h * (d1 * k1[i] + d3 * k3[i] + d4 * k4[i] + d5 * k5[i] + d6 * k6[i] + d7 * k7[i]);
    }
    // First probe (s = j/5, then y1) on the crossed side of a surface: bracket (s_lo, s_hi].
    int hit = -1;
    double s_lo = 0.0, s_hi = 1.0, s_prev = 0.0;
    for (int j = 1; j <= 5 && hit < 0; ++j) {
      const double s = j == 5 ? 1.0 : j / 5.0;
      if (j == 5)
        xt = y1;
      else
        dense(s, xt);
      for (int i = 0; i < 2 && hit < 0; ++i)
        if (ev(i, xt) < 0) {
          hit = i;
          s_lo = s_prev;
          s_hi = s;
        }
      s_prev = s;
    }
    double s_ev = 1.0;
    int i_ev = -1;
    if (hit >= 0) {
      // The earliest root on [s_lo, s_hi] over both surfaces (Illinois method).
      s_ev = s_hi;
      for (int i = 0; i < 2; ++i) {
        dense(s_hi, xt);
        if (ev(i, xt) >= 0) continue;
        double a = s_lo, b = s_hi;
        dense(a, xt);
        double ga = ev(i, xt);
        dense(b, xt);
        double gb = ev(i, xt);
        int last = 0;
        for (int it = 0; (b - a) * h > o.event_tol && it < 400; ++it) {
          double s = (ga * b - gb * a) / (ga - gb);
          if (!(s > a && s < b)) s = 0.5 * (a + b);
          if (!(s > a && s < b)) break;
          dense(s, xt);
          const double gs = ev(i, xt);
          if (gs <= 0) {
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
        if (b < s_ev || i_ev < 0) {
          s_ev = b;
          i_ev = i;
        }
      }
    }
    // PI step control (Gustafsson; Hairer's DOPRI5 defaults).
    const double log_en = std::log(std::max(en, 1e-300));
    double fac = 0.9 * std::exp(-0.17 * log_en + 0.04 * log_err_prev);
    fac = std::clamp(std::isfinite(fac) ? fac : 10.0, 0.2, 10.0);
    log_err_prev = std::max(log_en, std::log(1e-4));
    const double h_next = h * fac;
    if (i_ev >= 0) {
      if (s_ev >= 1.0) {
        x = y1;
        t += h;
      } else {
        dense(s_ev, xt);
        x = xt;
        t += s_ev * h;
      }
      mode = i_ev == 0 ? (mode == 1 ? 0 : 1) : (mode == -1 ? 0 : -1);
      ++R.events;
      f(x, k1);
      h = std::min(h_next, std::max(h, 1e-3 * h_next));
    } else {
      t = hits_end ? t_final : t + h;
      x = y1;
      k1 = k7;
      h = h_next;
    }
  }
  R.ok = R.ok && !law.singular;
  R.x = x;
  return R;
}

}  // namespace floor_dp5

// The floor, checked once against the kernel: same step counts and events, final state within
// 5e-13 (relative to max(1, |x_i|); the floor divides by J_m as ·(1/J_m): 1.1e-13 seen).
void BM_fl_floor_dopri5(benchmark::State& state) {
  const gts::SimulationProblem pb =
      paper_step(ControllerType::fl, IntegrationMethod::dopri5, kTFinal);
  const gts::LoopState<double> X0 = gts::initial_loop_state(pb);
  floor_dp5::Vec x0;
  for (int i = 0; i < floor_dp5::N; ++i) x0[size_t(i)] = X0[i];
  {
    LastSample obs;
    long allocs = 0;
    const gts::IntegratorStats ks = run_kernel(pb, obs, &allocs);
    floor_dp5::Law law(pb);
    const floor_dp5::Result fr = floor_dp5::integrate(law, x0, pb.t_final, pb.integrator);
    double dev = 0.0;
    for (int i = 0; i < floor_dp5::N; ++i)
      dev = std::max(
          dev, std::abs(fr.x[size_t(i)] - obs.x_last[i]) / std::max(1.0, std::abs(obs.x_last[i])));
    state.counters["max_rel_dev_vs_kernel"] = dev;
    if (!fr.ok || fr.steps != ks.steps_accepted || fr.rejected != ks.steps_rejected ||
        fr.events != ks.events || fr.rhs_evals != ks.rhs_evals || !(dev <= 5e-13)) {
      static char why[256];
      std::snprintf(why, sizeof why,
                    "the floor loop does not reproduce the kernel's run: steps %ld/%ld, "
                    "rejected %ld/%ld, events %ld/%ld, rhs %ld/%ld, max rel. dev. %.3g",
                    fr.steps, ks.steps_accepted, fr.rejected, ks.steps_rejected, fr.events,
                    ks.events, fr.rhs_evals, ks.rhs_evals, dev);
      state.SkipWithError(why);
      return;
    }
  }
  floor_dp5::Result last;
  for (auto _ : state) {
    floor_dp5::Law law(pb);
    last = floor_dp5::integrate(law, x0, pb.t_final, pb.integrator);
    benchmark::DoNotOptimize(last.x);
  }
  state.counters["steps"] = double(last.steps);
  state.counters["rejected"] = double(last.rejected);
  state.counters["rhs_evals"] = double(last.rhs_evals);
  state.counters["events"] = double(last.events);
}

// One ClosedLoop::rhs call at states spread over the gap and both contacts (mode from θ).
void run_rhs(benchmark::State& state, ControllerType type) {
  const gts::SimulationProblem pb = paper_step(type, IntegrationMethod::dopri5, kTFinal);
  gts::ClosedLoop loop(pb.plant, pb.plant_model, pb.controller, pb.reference);
  std::array<gts::ClosedLoop::State, 8> xs;
  std::array<int, 8> modes;
  for (int i = 0; i < 8; ++i) {
    xs[i] = gts::initial_loop_state(pb);
    xs[i][2] += 0.001 * (i - 4);  // θ from -0.004 to 0.003 rad
    modes[i] = loop.initial_mode(xs[i]);
  }
  gts::ClosedLoop::State dx;
  int i = 0;
  for (auto _ : state) {
    loop.rhs(0.5, xs[i], modes[i], dx);
    benchmark::DoNotOptimize(dx);
    i = (i + 1) & 7;
  }
}
void BM_fl_rhs(benchmark::State& state) { run_rhs(state, ControllerType::fl); }
void BM_pd_rhs(benchmark::State& state) { run_rhs(state, ControllerType::pd); }

BENCHMARK(BM_fl_dopri5_final)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_fl_dopri5_record_1ms)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_fl_dopri5_kernel)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_fl_floor_dopri5)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_pd_dopri5_final)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_pd_dopri5_record_1ms)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_fl_auto_tol)
    ->Args({10, 9})
    ->Args({10, 10})
    ->Args({1000, 8})
    ->Args({1000, 9})
    ->Args({1000, 10})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_fl_dopri5_tol)->Args({1000, 8})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_fl_rk4_final)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_fl_rk4_record_1ms)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_fl_rhs);
BENCHMARK(BM_pd_rhs);

// ---- modes outside Google Benchmark ------------------------------------------------------

const char* flag_value(int argc, char** argv, const char* name) {
  const size_t n = std::strlen(name);
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], name, n) == 0 && argv[i][n] == '=') return argv[i] + n + 1;
  return nullptr;
}
bool has_flag(int argc, char** argv, const char* name) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], name) == 0) return true;
  return false;
}
double double_flag(int argc, char** argv, const char* name, double dflt) {
  const char* v = flag_value(argc, argv, name);
  if (!v) return dflt;
  char* end = nullptr;
  const double d = std::strtod(v, &end);
  if (end == v || *end != '\0' || !(d > 0)) {
    std::fprintf(stderr, "bench_simulate: %s=%s is not a positive number\n", name, v);
    std::exit(2);
  }
  return d;
}

int print_final(int argc, char** argv) {
  const char* c = flag_value(argc, argv, "--case");
  const std::string which = c ? c : "fl";
  if (which != "fl" && which != "pd") {
    std::fprintf(stderr, "bench_simulate: --case=%s: expected fl or pd\n", which.c_str());
    return 2;
  }
  // --t-final=T (default 10 s) and --method=auto|dopri5 (default auto): the long-horizon
  // bench (benches/long_horizon.py) reads the final states of both methods.
  const double t_final = double_flag(argc, argv, "--t-final", kTFinal);
  const char* m = flag_value(argc, argv, "--method");
  const std::string method = m ? m : "auto";
  if (method != "auto" && method != "dopri5") {
    std::fprintf(stderr, "bench_simulate: --method=%s: expected auto or dopri5\n", m);
    return 2;
  }
  gts::SimulationProblem pb = paper_step(
      which == "fl" ? ControllerType::fl : ControllerType::pd, IntegrationMethod::dopri5, kTFinal,
      double_flag(argc, argv, "--rtol", kRtol), double_flag(argc, argv, "--atol", kAtol));
  pb.t_final = t_final;
  pb.integrator.output_dt = t_final;
  pb.integrator.stiff_switching = method == "auto";
  const gts::SimulationResult r = gts::simulate(pb);
  const auto& x = r.traj.x.back();
  // The same case read from the embedded problem file (PD: the paper's 60 s problem cut to
  // the bench's 10 s): the in-code problem must give bit-identical final states. Skipped
  // with --no-file-check (valgrind allocation totals of the simulation alone).
  const std::string file = which == "fl" ? "paper_fl_step_rho20" : "paper_pd_step";
  const char* file_match = "null";
  if (!has_flag(argc, argv, "--no-file-check")) {
    std::vector<std::string> overrides = {"simulation.output_dt=" + std::to_string(t_final),
                                          "simulation.t_final=" + std::to_string(t_final),
                                          "simulation.method=" + method};
    if (flag_value(argc, argv, "--rtol"))
      overrides.push_back(std::string("simulation.rtol=") + flag_value(argc, argv, "--rtol"));
    if (flag_value(argc, argv, "--atol"))
      overrides.push_back(std::string("simulation.atol=") + flag_value(argc, argv, "--atol"));
    const gts::ProblemFile pf = gts::load_problem("embedded:" + file, overrides);
    const gts::SimulationResult rf = gts::simulate(pf.sim);
    file_match = rf.stats.status == r.stats.status && rf.traj.x.back() == x &&
                         rf.traj.t.back() == r.traj.t.back()
                     ? "true"
                     : "false";
  }
  std::printf(
      "{\"status\": \"%s\", \"case\": \"%s\", \"rtol\": %.3g, \"atol\": %.3g, "
      "\"t_end\": %.17g, \"x\": [%.17g, %.17g, %.17g, %.17g, %.17g, %.17g], "
      "\"steps_accepted\": %ld, \"steps_rejected\": %ld, \"rhs_evals\": %ld, "
      "\"events\": %ld, \"steps_stiff\": %ld, \"method\": \"%s\", "
      "\"problem_file\": \"problems/%s.yaml\", \"problem_file_match\": %s}\n",
      gts::to_string(r.stats.status), which.c_str(), pb.integrator.rtol, pb.integrator.atol,
      r.traj.t.back(), x[0], x[1], x[2], x[3], x[4], x[5], r.stats.steps_accepted,
      r.stats.steps_rejected, r.stats.rhs_evals, r.stats.events, r.stats.steps_stiff,
      method.c_str(), file.c_str(), file_match);
  return r.stats.status == gts::Status::ok ? 0 : 3;
}

int check_alloc() {
  bool ok = true;
  std::printf("%-32s %4s %7s %7s %7s %12s\n", "run", "case", "rtol", "steps", "events",
              "heap_allocs");
  for (const ControllerType type : {ControllerType::fl, ControllerType::pd}) {
    const char* name = type == ControllerType::fl ? "fl" : "pd";
    long sim_base = -1, sim_base_events = 0;
    for (const double rtol : {1e-6, 1e-8, 1e-10}) {
      const gts::SimulationProblem kpb = paper_step(type, IntegrationMethod::dopri5, kTFinal, rtol);
      LastSample obs;
      long kernel_allocs = 0;
      const gts::IntegratorStats ks = run_kernel(kpb, obs, &kernel_allocs);
      std::printf("%-32s %4s %7.0e %7ld %7ld %12ld\n", "integrate_dopri5 (kernel)", name, rtol,
                  ks.steps_accepted, ks.events, kernel_allocs);
      if (kernel_allocs != 0 || ks.status != gts::Status::ok) ok = false;

      const gts::SimulationProblem spb = paper_step(type, IntegrationMethod::dopri5, 1e-3, rtol);
      const long a0 = g_heap_allocs.load();
      const gts::SimulationResult r = gts::simulate(spb);
      const long sim_allocs = g_heap_allocs.load() - a0;
      std::printf("%-32s %4s %7.0e %7ld %7ld %12ld\n", "simulate(), 1 ms recording", name, rtol,
                  r.stats.steps_accepted, r.stats.events, sim_allocs);
      if (r.stats.status != gts::Status::ok) ok = false;
      // simulate() allocates a fixed set-up (the controller spec's pole list, the reserved
      // output vectors) plus the doubling growth of its contact-event list. More than that
      // would be per-step allocation.
      if (sim_base < 0) {
        sim_base = sim_allocs;
        sim_base_events = r.stats.events;
      } else {
        long slack = 0;
        for (long e = std::max(1L, sim_base_events); e < std::max(1L, r.stats.events); e *= 2)
          ++slack;
        if (sim_allocs > sim_base + slack) ok = false;
      }
    }
  }
  std::printf("per-step heap allocation: %s\n", ok ? "none" : "FOUND");
  return ok ? 0 : 1;
}

// Console output plus the ratio of the kernel's CPU time to the floor's, from the same run
// (medians when --benchmark_repetitions is given, else the single runs).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      if (median || r.run_type == Run::RT_Iteration) {
        auto& slot = cpu_[r.run_name.function_name];
        if (median || !slot.second) slot = {r.GetAdjustedCPUTime(), median};
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void print_ratio() const {
    const auto k = cpu_.find("BM_fl_dopri5_kernel"), f = cpu_.find("BM_fl_floor_dopri5");
    if (k == cpu_.end() || f == cpu_.end()) return;
    std::printf("kernel / floor (CPU %s): %.2f us / %.2f us = %.3f (goal <= 1.15)\n",
                k->second.second ? "medians" : "times", k->second.first, f->second.first,
                k->second.first / f->second.first);
  }

 private:
  std::map<std::string, std::pair<double, bool>> cpu_;  // name → (CPU time, is a median)
};

}  // namespace

int main(int argc, char** argv) {
  if (has_flag(argc, argv, "--print-final")) return print_final(argc, argv);
  if (has_flag(argc, argv, "--check-alloc")) return check_alloc();
  // The ratio reporter is a console one: with --benchmark_format=json (benches/sim_vs_scipy.py)
  // the library's own reporter keeps stdout pure JSON.
  bool console = true;
  for (int i = 1; i < argc; ++i)
    console = console && std::string(argv[i]).rfind("--benchmark_format=", 0) != 0;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (!console) {
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
  }
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_ratio();
  benchmark::Shutdown();
  return 0;
}
