// gts tune speed (one core): objective evaluations per second — the adaptive DOPRI5
// evaluation NLopt uses (on the 1 ms output grid, the old path, beside the dense-output path
// of solver.eval_output_dt that the finite-time metrics allow; and per start of the new
// tune_paper's eight), the RK4 values and the RK4 forward-sensitivity Jacobian Ipopt uses,
// side by side with the Jacobian by central differences — and the wall time of the full
// paper tune (NLopt and Ipopt) and of a 15-point Pareto front. Goals (issue 4): the paper tune ≤ 10
// s, the front ≤ 60 s on the 2-core machine.
//
//   build/bench_tune --benchmark_filter=evaluation     # evaluations per second
//   build/bench_tune --benchmark_filter=paper_tune     # the full tune, NLopt and Ipopt
//   build/bench_tune --benchmark_filter=pareto         # the 15-point front
//   build/bench_tune --benchmark_filter=window         # the new tune_paper (8 starts, 100 s) and
//   its front
// Goals (issue 14): one design evaluation from one start ≤ 0.45 ms CPU (old path 1.04 ms);
// the single-start tune at that cost ≤ 3 s.
#include <benchmark/benchmark.h>

#include "io/tune_problem_file.hpp"
#include "model/parallel.hpp"
#include "tune/evaluate.hpp"
#include "tune/smooth_nlp.hpp"
#include "tune/tuner.hpp"

using namespace gts;

namespace {

// One core: these benches measure the serial cost (benches/bench_parallel.cpp compares
// thread counts; a design's scenarios would otherwise run on every core).
const bool kOneCore = (set_default_workers(1), true);

const TuneProblem& paper() {
  static const TuneProblem p = load_tune_problem("embedded:tune_paper_equilibrium").problem;
  return p;
}
// The paper's design (poles -3 ×4, ϱ = 20) in the unit box of tune_paper's design space.
std::vector<double> paper_u() {
  const TuneProblem& p = paper();
  return p.design.unit_from_values({3.0, 1.0, 3.0, 1.0, std::log10(20.0)});
}

// The paper's single-start tune (tune_paper_equilibrium) with evaluations on a coarse output
// grid: the window, settling and rest metrics come from the dense output (eval_output_dt).
const TuneProblem& paper_dense() {
  static const TuneProblem p = [] {
    TuneProblem q = paper();
    q.solver.eval_output_dt = 0.5;
    return q;
  }();
  return p;
}
// The finite-time tune_paper: worst-case window error over [4, 100] s from 8 starts.
const TuneProblem& window_problem() {
  static const TuneProblem p = [] {
    TuneProblem q = load_tune_problem("embedded:tune_paper").problem;
    resolve_baseline_limits(q);
    return q;
  }();
  return p;
}

void tune_counters(benchmark::State& st, const TuneResult& r) {
  st.counters["objective"] = r.best.objective;
  st.counters["improvement"] = r.baseline.objective / r.best.objective;
  st.counters["evaluations"] = double(r.solver.evaluations);
  st.counters["ok"] = r.status == Status::ok ? 1 : 0;
}

void pareto_counters(benchmark::State& st, const ParetoResult& r) {
  int kept = 0;
  for (const auto& q : r.points) kept += q.dominated ? 0 : 1;
  st.counters["points"] = double(r.points.size());
  st.counters["kept"] = kept;
  st.counters["evaluations"] = double(r.evaluations);
}

// One DOPRI5 evaluation of the paper's design on problem `p` (one start).
void evaluation_bench(benchmark::State& st, const TuneProblem& p) {
  const Design d = p.design.decode_unit(paper_u());
  for (auto _ : st) benchmark::DoNotOptimize(evaluate_design(p, d).objective);
  st.counters["evaluations_per_s"] =
      benchmark::Counter(double(st.iterations()), benchmark::Counter::kIsRate);
}

void BM_evaluation_dopri5_dense(benchmark::State& st) { evaluation_bench(st, paper_dense()); }

// One evaluation of the paper's design on the new tune_paper (8 starts × 100 s); the counter
// per_start is its CPU time divided by the number of starts.
void BM_evaluation_window_8_starts(benchmark::State& st) {
  const TuneProblem& p = window_problem();
  const Design d = baseline_design(p);
  for (auto _ : st) benchmark::DoNotOptimize(evaluate_design(p, d).objective);
  st.counters["starts"] = double(p.scenarios.size());
  st.counters["per_start_ms"] =
      benchmark::Counter(double(st.iterations()) * double(p.scenarios.size()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The peer of the 8-start evaluation: the same eight starts as eight one-start problems,
// evaluated in turn. Equal per-start times: the set adds no cost per start.
void BM_evaluation_window_starts_one_by_one(benchmark::State& st) {
  static const std::vector<TuneProblem> single = [] {
    std::vector<TuneProblem> v;
    const TuneProblem& q = window_problem();
    for (size_t i = 0; i < q.scenarios.size(); ++i) {
      TuneProblem one = q;
      one.scenarios = {q.scenarios[i]};
      for (auto& c : one.constraints)
        if (!c.scenario_limits.empty()) c.scenario_limits = {c.scenario_limits[i]};
      for (auto& c : one.constraints) c.starts.clear();
      v.push_back(one);
    }
    return v;
  }();
  const Design d = baseline_design(window_problem());
  for (auto _ : st)
    for (const TuneProblem& one : single)
      benchmark::DoNotOptimize(evaluate_design(one, d).objective);
  st.counters["per_start_ms"] =
      benchmark::Counter(double(st.iterations()) * double(single.size()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_window_tune(benchmark::State& st) {
  for (auto _ : st) {
    tune_counters(st, run_tune(window_problem(), {}));
  }
}

void BM_window_pareto_15_points(benchmark::State& st) {
  TuneProblem p = window_problem();
  p.pareto.enabled = true;
  p.pareto.levels = 15;
  for (auto _ : st) {
    pareto_counters(st, run_pareto(p, {}));
  }
}

void BM_paper_tune_nlopt_dense(benchmark::State& st) {
  for (auto _ : st) {
    tune_counters(st, run_tune(paper_dense(), {}));
  }
}

void BM_evaluation_dopri5(benchmark::State& st) { evaluation_bench(st, paper()); }

void BM_evaluation_rk4_values(benchmark::State& st) {
  const TuneProblem& p = paper();
  const SmoothNlp nlp(p, objective_references(p));
  std::vector<double> x;
  nlp.start_point(paper_u(), x);
  std::vector<double> g(size_t(nlp.m()));
  double f = 0;
  for (auto _ : st) benchmark::DoNotOptimize(nlp.eval(x.data(), f, g.data()));
  st.counters["evaluations_per_s"] =
      benchmark::Counter(double(st.iterations()), benchmark::Counter::kIsRate);
}

void BM_evaluation_rk4_jacobian_jets(benchmark::State& st) {
  const TuneProblem& p = paper();
  const SmoothNlp nlp(p, objective_references(p));
  std::vector<double> x;
  nlp.start_point(paper_u(), x);
  const size_t n = size_t(nlp.n()), m = size_t(nlp.m());
  std::vector<double> g(m), grad(n), jac(m * n);
  double f = 0;
  for (auto _ : st)
    benchmark::DoNotOptimize(nlp.eval_derivatives(x.data(), f, grad.data(), g.data(), jac.data()));
  st.counters["evaluations_per_s"] =
      benchmark::Counter(double(st.iterations()), benchmark::Counter::kIsRate);
}

// The peer: the same Jacobian by central differences (2 n value evaluations).
void BM_evaluation_rk4_jacobian_central_differences(benchmark::State& st) {
  const TuneProblem& p = paper();
  const SmoothNlp nlp(p, objective_references(p));
  std::vector<double> x;
  nlp.start_point(paper_u(), x);
  const size_t n = size_t(nlp.n()), m = size_t(nlp.m());
  std::vector<double> gp(m), gm(m), jac(m * n);
  for (auto _ : st) {
    for (size_t i = 0; i < n; ++i) {
      std::vector<double> xp = x, xm = x;
      xp[i] += 1e-6;
      xm[i] -= 1e-6;
      double fp, fm;
      nlp.eval(xp.data(), fp, gp.data());
      nlp.eval(xm.data(), fm, gm.data());
      for (size_t r = 0; r < m; ++r) jac[r * n + i] = (gp[r] - gm[r]) / 2e-6;
    }
    benchmark::DoNotOptimize(jac.data());
  }
  st.counters["evaluations_per_s"] =
      benchmark::Counter(double(st.iterations()), benchmark::Counter::kIsRate);
}

void BM_paper_tune_nlopt(benchmark::State& st) {
  for (auto _ : st) {
    tune_counters(st, run_tune(paper(), {}));
  }
}

void BM_paper_tune_ipopt(benchmark::State& st) {
  TuneProblem p = paper();
  p.solver.solver = SolverKind::ipopt;
  for (auto _ : st) {
    const TuneResult r = run_tune(p, {});
    tune_counters(st, r);
    st.counters["gradient_evaluations"] = double(r.solver.gradient_evaluations);
  }
}

void BM_pareto_15_points(benchmark::State& st) {
  TuneProblem p = paper();
  p.pareto.enabled = true;
  p.pareto.levels = 15;
  for (auto _ : st) {
    const ParetoResult r = run_pareto(p, {});
    pareto_counters(st, r);
    st.counters["torque_lo"] = r.torque_lo;
    st.counters["torque_hi"] = r.torque_hi;
  }
}

}  // namespace

BENCHMARK(BM_evaluation_dopri5)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_evaluation_dopri5_dense)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_evaluation_window_8_starts)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_evaluation_window_starts_one_by_one)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_evaluation_rk4_values)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_evaluation_rk4_jacobian_jets)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_evaluation_rk4_jacobian_central_differences)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_paper_tune_nlopt)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_paper_tune_nlopt_dense)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_paper_tune_ipopt)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3);
BENCHMARK(BM_pareto_15_points)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_window_tune)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_window_pareto_15_points)->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK_MAIN();
