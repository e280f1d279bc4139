// Identification speed (issue 5; goal ≤ 5 s for the acceptance fit):
//  * IdentifyAcceptance: the whole `identify()` of the acceptance experiment (paper plant
//    under PD, 20 s at 1 kHz, 2^16/2^18-count encoders, 1e-5 rad noise, 1 % torque noise,
//    k_l, k_r, alpha_l, alpha_r free from guesses off by a factor of 2);
//  * Jacobian/AutoDiff vs Jacobian/NumericDiff: one evaluation of the full multiple-shooting
//    Jacobian (all segments, 444 blocks of 45 samples) with ceres::Jet (the method) and, as
//    the peer, with central differences of the same residual functor
//    (ceres::NumericDiffCostFunction); Jacobian/AutoDiffContinued: the fit's own cost
//    (identify/segment_cost_function.hpp: Jets over x_s and θ, the continuity rows'
//    derivative in x_{s+1} written out); Residuals: the residuals alone (the floor);
//  * IdentifyRealistic/0, /1: issue 16's realistic 20 s drive log, 8 free parameters (goal
//    ≤ 2 s), with the default input_hold auto, without and with the Coulomb model comparison
//    (whose two fits run side by side: wall time);
//  * LocalDerivatives/even vs LocalDerivatives/jittered: the equation-error start's local
//    quadratic fits (identify/signal_estimates.hpp) of one 20 s log at the six window sizes
//    it tries (5 … 160 samples): on the evenly spaced log by Savitzky–Golay weights, on the
//    same log with its times jittered by 0.1 % of a step by the normal equations (the peer:
//    the method used for every log before issue 15).
//
//   build/bench_identify --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "identify/identify.hpp"
#include "identify/multiple_shooting.hpp"
#include "identify/segment_cost_function.hpp"
#include "identify/signal_estimates.hpp"
#include "io/experiment_log.hpp"
#include "io/files.hpp"
#include "io/identify_problem.hpp"
#include "io/problem.hpp"
#include "io/sensor.hpp"
#include "io/yaml_util.hpp"
#include "support/identify_cases.hpp"

using namespace gts;

namespace {

struct Fixture {
  SimulationResult sim;
  ExperimentLog log;
  Fixture() {
    // tests/support/identify_cases.hpp: the acceptance experiment of issue 5.
    SimulationProblem pb = gts::test::paper_pd_sine(20.0);
    pb.integrator.output_dt = 1e-3;
    sim = simulate(pb);
    log = experiment_from_sensor_log(sample_sensor(sim.traj, gts::test::acceptance_sensors(1)),
                                     false);
    log.name = "acceptance";
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

IdentifyOptions acceptance_options() {
  IdentifyOptions o;
  o.hold = InputHold::linear;
  const PlantParams truth;
  const char* names[] = {"k_l", "k_r", "alpha_l", "alpha_r"};
  const double factors[] = {2.0, 0.5, 0.5, 2.0};
  for (int i = 0; i < 4; ++i) {
    FreeParameter f;
    f.index = plant_param_index(names[i]);
    f.initial = factors[i] * plant_param(truth, f.index);
    o.free.push_back(f);
  }
  return o;
}

void BM_IdentifyAcceptance(benchmark::State& st) {
  const Fixture& fx = fixture();
  const IdentifyOptions o = acceptance_options();
  int iters = 0;
  for (auto _ : st) {
    const IdentifyResult r = identify({fx.log}, o);
    iters = r.iterations;
    benchmark::DoNotOptimize(r.plant.k_l);
  }
  st.counters["lm_iterations"] = iters;
}
BENCHMARK(BM_IdentifyAcceptance)->Unit(benchmark::kSecond)->Iterations(1);

// The realistic drive log of issue 16 (results/identification/realistic/): `gts simulate
// experiment.yaml --log` as the library writes it (20 s, Coulomb friction 7.5 %, offset 0.05 rad,
// K_t 2 % off, encoders in counts, 1 % timestamp jitter, the drive export) into a temporary
// folder, read back through problem_drive_log.yaml's column mapping; the fit of its 8 free
// parameters alone (/0, the goal ≤ 2 s) and with the Coulomb model comparison (/1, two fits).
struct RealisticFixture {
  IdentifyProblem pb;
  std::vector<ExperimentLog> logs;
  RealisticFixture() {
    namespace fs = std::filesystem;
    const fs::path src = fs::path(GTS_SOURCE_DIR) / "results" / "identification" / "realistic";
    const fs::path tmp = fs::temp_directory_path() / "gts_bench_identify_realistic";
    fs::create_directories(tmp);
    const ProblemFile pf = load_problem((src / "experiment.yaml").string());
    const SimulationResult sim = simulate(pf.sim);
    write_sensor_log((tmp / "realistic.csv").string(),
                     sample_sensor(sim.traj, pf.sensor, pf.sim.plant), sensor_log_metadata(pf),
                     pf.sensor, pf.sim.plant);
    const std::string text = read_text_file((src / "problem_drive_log.yaml").string());
    pb = parse_identify_problem(load_yaml_text(text, "problem_drive_log.yaml"), "realistic",
                                tmp.string());
    for (const auto& f : pb.logs) logs.push_back(read_experiment_log(f, false, false, pb.columns));
  }
};

void BM_IdentifyRealistic(benchmark::State& st) {
  static const RealisticFixture fx;
  IdentifyOptions o = fx.pb.options;
  o.compare_coulomb = st.range(0) != 0;
  int iters = 0;
  for (auto _ : st) {
    const IdentifyResult r = identify(fx.logs, o);
    iters = r.iterations;
    if (r.status != Status::ok) st.SkipWithError(to_string(r.status));
    benchmark::DoNotOptimize(r.plant.k_l);
  }
  st.counters["lm_iterations"] = iters;
}
BENCHMARK(BM_IdentifyRealistic)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();  // wall: /1's two fits run side by side on two cores

// The multiple-shooting problem of the acceptance fit at the truth (segments of 45 samples,
// as chosen by the automatic rule for this log), with AutoDiff or NumericDiff blocks.
struct JacobianProblem {
  SegmentContext ctx;
  std::vector<SegmentSpec> segs;
  std::vector<double> states;
  std::vector<double> theta;
  std::unique_ptr<ceres::Problem> problem;
  std::vector<double*> blocks;

  // mode: 0 AutoDiffCostFunction<SegmentCost> (Jets over x_s, x_{s+1}, θ), 1 central
  // differences, 2 ContinuedSegmentCost (what the fit uses: Jets over x_s and θ).
  explicit JacobianProblem(int mode) {
    const bool numeric = mode == 1;
    const Fixture& fx = fixture();
    const PlantParams truth;
    ctx.fixed = truth;
    ctx.slot.fill(-1);
    const char* names[] = {"k_l", "k_r", "alpha_l", "alpha_r"};
    for (int i = 0; i < 4; ++i) ctx.slot[plant_param_index(names[i])] = i;
    ctx.model = PlantModel{DeadzoneKind::smooth, 8.3e4};
    ctx.hold = InputHold::linear;
    theta = {truth.k_l, truth.k_r, truth.alpha_l, truth.alpha_r};
    const int n = int(fx.log.size()), S = 45;
    for (int first = 0; first < n; first += S) {
      SegmentSpec s;
      s.log = &fx.log;
      s.first = first;
      s.count = std::min(S, n - first);
      s.has_next = first + s.count < n;
      s.n_sub = 1;
      s.w_theta_m = 1 / 3e-5;
      s.w_theta_l = 1 / 1.2e-5;
      segs.push_back(s);
    }
    states.resize(4 * segs.size());
    for (size_t s = 0; s < segs.size(); ++s)
      for (int q = 0; q < 4; ++q) states[4 * s + q] = fx.sim.traj.x[size_t(segs[s].first)][q];
    problem = std::make_unique<ceres::Problem>();
    for (size_t s = 0; s < segs.size(); ++s) {
      ceres::CostFunction* c;
      if (segs[s].has_next) {
        auto* f = new SegmentCost{&ctx, segs[s]};
        if (mode == 2) {
          delete f;
          c = new ContinuedSegmentCost<4>(&ctx, segs[s]);
        } else if (numeric)
          c = new ceres::NumericDiffCostFunction<SegmentCost, ceres::CENTRAL, ceres::DYNAMIC, 4, 4,
                                                 4>(f, ceres::TAKE_OWNERSHIP,
                                                    segs[s].num_residuals());
        else
          c = new ceres::AutoDiffCostFunction<SegmentCost, ceres::DYNAMIC, 4, 4, 4>(
              f, segs[s].num_residuals());
        problem->AddResidualBlock(c, nullptr, &states[4 * s], &states[4 * (s + 1)], theta.data());
      } else {
        auto* f = new LastSegmentCost{&ctx, segs[s]};
        if (numeric)
          c = new ceres::NumericDiffCostFunction<LastSegmentCost, ceres::CENTRAL, ceres::DYNAMIC, 4,
                                                 4>(f, ceres::TAKE_OWNERSHIP,
                                                    segs[s].num_residuals());
        else
          c = new ceres::AutoDiffCostFunction<LastSegmentCost, ceres::DYNAMIC, 4, 4>(
              f, segs[s].num_residuals());
        problem->AddResidualBlock(c, nullptr, &states[4 * s], theta.data());
      }
    }
    for (size_t s = 0; s < segs.size(); ++s) blocks.push_back(&states[4 * s]);
    blocks.push_back(theta.data());
  }
  void evaluate(bool jacobian) {
    ceres::Problem::EvaluateOptions eo;
    eo.parameter_blocks = blocks;
    double cost;
    std::vector<double> res;
    ceres::CRSMatrix J;
    problem->Evaluate(eo, &cost, &res, nullptr, jacobian ? &J : nullptr);
    benchmark::DoNotOptimize(cost);
  }
};

void BM_Jacobian(benchmark::State& st, int mode) {
  JacobianProblem p(mode);
  for (auto _ : st) p.evaluate(true);
  st.counters["jacobians_per_s"] =
      benchmark::Counter(double(st.iterations()), benchmark::Counter::kIsRate);
}
void BM_Residuals(benchmark::State& st) {
  JacobianProblem p(2);
  for (auto _ : st) p.evaluate(false);
  st.counters["evaluations_per_s"] =
      benchmark::Counter(double(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_Jacobian, AutoDiff, 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Jacobian, NumericDiff, 1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Jacobian, AutoDiffContinued, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Residuals)->Unit(benchmark::kMillisecond);

}  // namespace

// The six window sizes of the equation-error start on a 20 s, 1 kHz signal.
void BM_LocalDerivatives(benchmark::State& st, bool jittered) {
  std::vector<double> t, y;
  for (int k = 0; k <= 20000; ++k) {
    t.push_back(1e-3 * k + (jittered && k % 2 ? 1e-6 : 0.0));
    y.push_back(std::sin(1.5 * t.back()) + 1e-5 * std::cos(977.0 * k));
  }
  std::vector<double> dy, d2y;
  for (auto _ : st) {
    for (int w : {5, 10, 20, 40, 80, 160}) {
      local_derivatives(t, y, w, &dy, &d2y);
      benchmark::DoNotOptimize(dy.data());
    }
  }
}
BENCHMARK_CAPTURE(BM_LocalDerivatives, even, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LocalDerivatives, jittered, true)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
