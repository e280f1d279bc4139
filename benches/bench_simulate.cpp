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
//   BM_pd_dopri5_final / _record_1ms   the PD law (25) (kp = 0.5, kd = 0.05), same 10 s.
//   BM_fl_rk4_final / _record_1ms      fixed-step RK4, h = 1e-4 s (100 000 steps).
//   BM_fl_rhs / BM_pd_rhs    one isolated closed-loop right-hand side call (ClosedLoop::rhs)
//                            cycling 8 fixed states (cheaper than an in-loop call; the
//                            perf profile of sim_vs_scipy.py gives the in-loop split).
//
// Modes handled before benchmark::Initialize (used by benches/sim_vs_scipy.py):
//   --print-final [--case=fl|pd] [--rtol=X] [--atol=X] [--no-file-check]
//        run the case once (dopri5, output_dt = t_final) and print one JSON line with the
//        status, t_end, the final 6-state X(t_final), the integrator counters, and whether
//        the same run loaded from the embedded problems/paper_{fl_step_rho20,pd_step}.yaml
//        (t_final and output_dt set to 10 s) ends in a bit-identical state.
//   --check-alloc
//        count calls of the global operator new during whole runs at rtol = 1e-6, 1e-8,
//        1e-10 (so with different step counts), FL and PD, for the bare kernel and for
//        simulate() with 1 ms recording; print a table; exit 1 if the kernel allocates at
//        all or if simulate()'s count grows with the number of steps beyond its event list.
//        (operator new only: Eigen's own malloc path is not seen here; sim_vs_scipy.py
//        cross-checks malloc totals under valgrind.)
#include <benchmark/benchmark.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

// First, in its own block: sim/closed_loop.hpp uses gts::Status without including
// model/errors.hpp itself (reported to the lead; not changed here).
#include "io/problem.hpp"
#include "model/errors.hpp"
#include "sim/closed_loop.hpp"
#include "sim/dopri5.hpp"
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
  gts::IntegratorStats s = gts::integrate_dopri5(loop, 0.0, X0, pb.t_final, pb.integrator, obs);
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
BENCHMARK(BM_pd_dopri5_final)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_pd_dopri5_record_1ms)->Unit(benchmark::kMicrosecond);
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
  const gts::SimulationProblem pb = paper_step(
      which == "fl" ? ControllerType::fl : ControllerType::pd, IntegrationMethod::dopri5, kTFinal,
      double_flag(argc, argv, "--rtol", kRtol), double_flag(argc, argv, "--atol", kAtol));
  const gts::SimulationResult r = gts::simulate(pb);
  const auto& x = r.traj.x.back();
  // The same case read from the embedded problem file (PD: the paper's 60 s problem cut to
  // the bench's 10 s): the in-code problem must give bit-identical final states. Skipped
  // with --no-file-check (valgrind allocation totals of the simulation alone).
  const std::string file = which == "fl" ? "paper_fl_step_rho20" : "paper_pd_step";
  const char* file_match = "null";
  if (!has_flag(argc, argv, "--no-file-check")) {
    std::vector<std::string> overrides = {"simulation.output_dt=" + std::to_string(kTFinal),
                                          "simulation.t_final=" + std::to_string(kTFinal)};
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
      "\"events\": %ld, \"problem_file\": \"problems/%s.yaml\", "
      "\"problem_file_match\": %s}\n",
      gts::to_string(r.stats.status), which.c_str(), pb.integrator.rtol, pb.integrator.atol,
      r.traj.t.back(), x[0], x[1], x[2], x[3], x[4], x[5], r.stats.steps_accepted,
      r.stats.steps_rejected, r.stats.rhs_evals, r.stats.events, file.c_str(), file_match);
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

}  // namespace

int main(int argc, char** argv) {
  if (has_flag(argc, argv, "--print-final")) return print_final(argc, argv);
  if (has_flag(argc, argv, "--check-alloc")) return check_alloc();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
