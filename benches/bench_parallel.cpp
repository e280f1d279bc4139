// Every core (issue 15, goal 6): the same work on 1 and on 2 threads side by side in one run
// (model/parallel.hpp), wall and CPU medians (CPU of the whole process, all threads), then
// the wall speed-up per pair and the load average (the machine is shared). Goal: ≥ 1.8×
// wall on 2 cores.
//
//   build/bench_parallel                                  # all pairs, 5 repetitions each
//   build/bench_parallel --benchmark_filter=verify        # one pair
//
// The pairs: gts verify's default run (2448 scenarios, the design's, the claims), identify's
// Monte Carlo over 8 sensor seeds of a 5 s log, one tune evaluation of tune_paper's design
// over its 8 starts, and the solver of a shortened paper tune with Ipopt from 4 starts (the
// multistarts side by side; their Ipopt steps take turns on one lock, their evaluations not),
// with the limited-memory and the exact_fd Hessian.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <string>

#include "analysis/verification_run.hpp"
#include "identify/monte_carlo.hpp"
#include "io/experiment_log.hpp"
#include "io/sensor.hpp"
#include "io/tune_problem_file.hpp"
#include "io/verify_inputs.hpp"
#include "model/parallel.hpp"
#include "model/process_map.hpp"
#include "sim/simulate.hpp"
#include "support/identify_cases.hpp"
#include "support/tune_support.hpp"
#include "tune/evaluate.hpp"
#include "tune/solver_pipeline.hpp"

using namespace gts;

namespace {

void BM_verify_default(benchmark::State& state) {
  const VerifyInputs in = load_verify_inputs("embedded:paper_fl_step_rho20", {}, "").inputs;
  VerifyOptions o;
  o.workers = int(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(run_verification(in, o).must_hold);
}

// The paper plant under PD following a sine, logged by the acceptance sensors
// (tests/support/identify_cases.hpp), seeds 1..8.
void BM_identify_monte_carlo_8_seeds(benchmark::State& state) {
  SimulationProblem pb = gts::test::paper_pd_sine(5.0);
  pb.integrator.output_dt = 1e-3;
  const SimulationResult res = simulate(pb);
  const auto log_of_seed = [&](int s) {
    const SensorOptions so = gts::test::acceptance_sensors(std::uint64_t(s));
    ExperimentLog e = experiment_from_sensor_log(sample_sensor(res.traj, so), false);
    e.name = "seed " + std::to_string(s);
    return e;
  };
  IdentifyOptions o;
  const PlantParams truth;
  o.plant = truth;
  o.hold = InputHold::linear;
  const std::vector<std::pair<std::string, double>> free = {
      {"k_l", 2.0}, {"k_r", 0.5}, {"alpha_l", 0.5}, {"alpha_r", 2.0}};
  for (const auto& [name, f] : free) {
    FreeParameter fp;
    fp.index = plant_param_index(name);
    fp.initial = f * plant_param(truth, fp.index);
    o.free.push_back(fp);
  }
  set_default_workers(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(identify_monte_carlo(8, log_of_seed, o, {}).size());
  set_default_workers(hardware_threads());
}

void BM_tune_evaluation_8_starts(benchmark::State& state) {
  static const TuneProblem p = load_tune_problem("embedded:tune_paper").problem;
  const Design d = baseline_design(p);
  set_default_workers(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(evaluate_design(p, d).objective);
  set_default_workers(hardware_threads());
}

// The solver pipeline of tests/support/tune_support.hpp's shortened paper tune with solver
// ipopt and 4 starts (the box centre, 3 seeded random points; one plain solve each), with
// the limited-memory Hessian (Ipopt's own steps, which take turns, are ~37 % of a solve) and
// with exact_fd (2n gradient runs per iteration: the evaluations are ~94 %).
// `processes`: the starts in processes of their own (model/process_map.hpp, as `gts tune` runs
// them) instead of threads; the CPU column then counts this process only.
void ipopt_4_starts(benchmark::State& state, const char* hessian, bool processes) {
  const TuneProblem p = gts::test::short_paper(
      {"solver.name=ipopt", "solver.multistart=4", std::string("solver.hessian=") + hessian});
  set_default_workers(int(state.range(0)));
  allow_process_tasks(processes);
  for (auto _ : state) {
    BestTracker tracker;
    benchmark::DoNotOptimize(run_solver_pipeline(p, {}, tracker).iterations);
  }
  allow_process_tasks(false);
  set_default_workers(hardware_threads());
}
void BM_tune_ipopt_4_starts(benchmark::State& state) {
  ipopt_4_starts(state, "limited_memory", false);
}
void BM_tune_ipopt_4_starts_exact_fd(benchmark::State& state) {
  ipopt_4_starts(state, "exact_fd", false);
}
void BM_tune_ipopt_4_starts_processes(benchmark::State& state) {
  ipopt_4_starts(state, "limited_memory", true);
}
void BM_tune_ipopt_4_starts_exact_fd_processes(benchmark::State& state) {
  ipopt_4_starts(state, "exact_fd", true);
}

// Console output as usual, and the medians kept for the speed-up lines.
class SpeedupReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median") {
        const std::string name = r.benchmark_name();  // "BM_x/1/.../real_time_median"
        const std::string base = name.substr(0, name.find('/'));
        const std::string arg = name.substr(name.find('/') + 1, 1);
        wall_[base][arg] = r.GetAdjustedRealTime();
        cpu_[base][arg] = r.GetAdjustedCPUTime();
      }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::ifstream la("/proc/loadavg");
    std::string l1, l5, l15;
    la >> l1 >> l5 >> l15;
    std::printf("\nspeed-up (medians; %d hardware threads; load average %s %s %s)\n",
                hardware_threads(), l1.c_str(), l5.c_str(), l15.c_str());
    for (const auto& [base, w] : wall_) {
      if (!w.count("1") || !w.count("2")) continue;
      std::printf("  %-34s wall %.3g -> %.3g s (%.2fx), CPU %.3g -> %.3g s\n", base.c_str(),
                  w.at("1") / 1e3, w.at("2") / 1e3, w.at("1") / w.at("2"), cpu_[base]["1"] / 1e3,
                  cpu_[base]["2"] / 1e3);
    }
  }

 private:
  std::map<std::string, std::map<std::string, double>> wall_, cpu_;
};

}  // namespace

// Every pair: 1 and 2 threads, wall time (the speed-up) and the process's CPU time (all
// threads), medians of `reps` repetitions; `one_iteration` = false lets Google Benchmark choose
// the iterations (the short tune evaluation).
void one_vs_two_threads(benchmark::internal::Benchmark* b, int reps, bool one_iteration = true) {
  b->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Repetitions(reps);
  if (one_iteration) b->Iterations(1);
  b->ReportAggregatesOnly(true)->UseRealTime()->MeasureProcessCPUTime();
}
BENCHMARK(BM_verify_default)->Apply([](auto* b) { one_vs_two_threads(b, 3); });
BENCHMARK(BM_identify_monte_carlo_8_seeds)->Apply([](auto* b) { one_vs_two_threads(b, 5); });
BENCHMARK(BM_tune_evaluation_8_starts)->Apply([](auto* b) { one_vs_two_threads(b, 5, false); });
BENCHMARK(BM_tune_ipopt_4_starts)->Apply([](auto* b) { one_vs_two_threads(b, 5); });
BENCHMARK(BM_tune_ipopt_4_starts_exact_fd)->Apply([](auto* b) { one_vs_two_threads(b, 3); });
BENCHMARK(BM_tune_ipopt_4_starts_processes)->Apply([](auto* b) { one_vs_two_threads(b, 5); });
BENCHMARK(BM_tune_ipopt_4_starts_exact_fd_processes)->Apply([](auto* b) {
  one_vs_two_threads(b, 3);
});

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  SpeedupReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
