// Every core (issue 15, goal 6): parallel_for (model/parallel.hpp) and each site that uses
// it give results bit-identical to the serial run whatever the thread count. The reference
// is each site run on one thread; the same call on 2-4 threads must equal it exactly (every
// double compared by its bits, every count and text by ==).
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstring>
#include <functional>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "analysis/hunting_check.hpp"
#include "analysis/theorem4_bounds.hpp"
#include "analysis/verification_run.hpp"
#include "analysis/verification_scenarios.hpp"
#include "identify/monte_carlo.hpp"
#include "io/verify_inputs.hpp"
#include "model/parallel.hpp"
#include "model/process_map.hpp"
#include "report/tune_report.hpp"
#include "support/fl_designs.hpp"
#include "support/identify_cases.hpp"
#include "support/tune_support.hpp"
#include "tune/evaluate.hpp"
#include "tune/smooth_nlp.hpp"
#include "tune/tune_outcome.hpp"
#include "tune/tuner.hpp"

using namespace gts;

namespace {

// Sets the process-wide worker count for a scope (and restores it).
class Workers {
 public:
  explicit Workers(int n) : was_(default_workers()) { set_default_workers(n); }
  ~Workers() { set_default_workers(was_); }

 private:
  int was_;
};

// f() with the default worker count set to n (restored after).
template <class F>
auto on_workers(int n, F&& f) {
  Workers w(n);
  return f();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void check_same(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    INFO("index " << i << ": " << a[i] << " vs " << b[i]);
    CHECK(same_bits(a[i], b[i]));
  }
}

// Every field of an evaluation: the report's JSON of it (doubles written to round-trip
// exactly) and the solver-facing vectors bit by bit.
void check_same(const TuneProblem& p, const DesignEvaluation& a, const DesignEvaluation& b) {
  const Theorem4Bound none{};
  CHECK(evaluation_json(p, a, none).dump() == evaluation_json(p, b, none).dump());
  CHECK(same_bits(a.objective, b.objective));
  CHECK(same_bits(a.violation, b.violation));
  CHECK(a.feasible == b.feasible);
  CHECK(a.status == b.status);
  CHECK(a.message == b.message);
  check_same(a.g, b.g);
  check_same(a.margins, b.margins);
  check_same(a.constraint_values, b.constraint_values);
  check_same(std::vector<double>(a.worst.begin(), a.worst.end()),
             std::vector<double>(b.worst.begin(), b.worst.end()));
  check_same(a.design.values, b.design.values);
  REQUIRE(a.scenarios.size() == b.scenarios.size());
  for (size_t i = 0; i < a.scenarios.size(); ++i) {
    const ScenarioEvaluation &x = a.scenarios[i], &y = b.scenarios[i];
    INFO("scenario " << x.name);
    check_same({x.settle_excess, x.window_error, x.error_at, x.time_to_rest, x.tail_motion,
                x.ss_error_grid, x.rest_decay_rate, x.routh_d, x.routh_q, x.contact_decay_rate,
                x.metrics.iae, x.metrics.torque_peak, x.metrics.final_error},
               {y.settle_excess, y.window_error, y.error_at, y.time_to_rest, y.tail_motion,
                y.ss_error_grid, y.rest_decay_rate, y.routh_d, y.routh_q, y.contact_decay_rate,
                y.metrics.iae, y.metrics.torque_peak, y.metrics.final_error});
  }
}

void check_same(const TuneProblem& p, const TuneResult& a, const TuneResult& b) {
  check_same(p, a.best, b.best);
  check_same(p, a.baseline, b.baseline);
  CHECK(a.status == b.status);
  CHECK(a.message == b.message);
  CHECK(a.solver.status == b.solver.status);
  CHECK(a.solver.message == b.solver.message);
  CHECK(a.solver.solver == b.solver.solver);
  check_same(a.solver.values, b.solver.values);
  CHECK(a.solver.iterations == b.solver.iterations);
  CHECK(a.solver.evaluations == b.solver.evaluations);
  CHECK(a.solver.gradient_evaluations == b.solver.gradient_evaluations);
}

}  // namespace

TEST_CASE("parallel_for: every index once, nesting serial, the lowest index's exception",
          "[parallel]") {
  for (int w : {1, 2, 4}) {
    INFO(w << " workers");
    std::vector<int> hits(100, 0);
    parallel_for(
        hits.size(), [&](size_t i) { ++hits[i]; }, w);
    for (int h : hits) CHECK(h == 1);
    // A parallel_for inside a task of a parallel one: every index once; while every thread of
    // the outer loop has a task, on the task's own thread (the first w tasks start their inner
    // loops once all w threads hold one, and end once all w inner loops have: no thread is idle
    // meanwhile).
    std::mutex mu;
    bool nested_elsewhere = false, deeper_elsewhere = false, outer_marked = true;
    std::atomic<int> started{0}, finished{0};
    std::vector<int> inner_hits(4 * 8, 0);
    parallel_for(
        4,
        [&](size_t k) {
          const auto me = std::this_thread::get_id();
          const bool marked = in_parallel_region();
          ++started;
          const bool all_busy = k < size_t(w);
          while (all_busy && started.load() < w) std::this_thread::yield();
          parallel_for(8, [&](size_t i) {
            std::lock_guard<std::mutex> lock(mu);
            ++inner_hits[k * 8 + i];
            if (all_busy) nested_elsewhere |= std::this_thread::get_id() != me;
            // deeper still: serial on the thread running this inner task
            const auto here = std::this_thread::get_id();
            parallel_for(2,
                         [&](size_t) { deeper_elsewhere |= std::this_thread::get_id() != here; });
          });
          ++finished;
          while (all_busy && finished.load() < w) std::this_thread::yield();
          std::lock_guard<std::mutex> lock(mu);
          outer_marked &= marked || w == 1;
        },
        w);
    for (int h : inner_hits) CHECK(h == 1);
    // (On one worker the outer loop is serial and leaves the cores to the inner one.)
    if (w > 1) CHECK_FALSE(nested_elsewhere);
    CHECK_FALSE(deeper_elsewhere);
    CHECK(outer_marked);
    CHECK_FALSE(in_parallel_region());
    // Tasks 3 and 7 throw: the serial loop's exception (index 3) is the one rethrown.
    try {
      parallel_for(
          10,
          [&](size_t i) {
            if (i == 3 || i == 7) throw std::runtime_error("task " + std::to_string(i));
          },
          w);
      FAIL("no exception");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()) == "task 3");
    }
  }
  CHECK_THROWS_WITH(set_default_workers(0), Catch::Contains("workers = 0"));
  CHECK(hardware_threads() >= 1);
}

TEST_CASE("parallel_for: a thread out of tasks helps the inner loops of the last one",
          "[parallel]") {
  // Two tasks on two threads: task 0 ends at once; task 1 runs `inner` over 16 slow indices,
  // which the idle thread joins.
  const auto last_task_runs = [](const std::function<void(size_t)>& inner) {
    parallel_for(
        2,
        [&](size_t k) {
          if (k == 1) parallel_for(16, inner, 2);
        },
        2);
  };
  std::mutex mu;
  std::set<std::thread::id> ran_inner;
  std::vector<int> hits(16, 0);
  last_task_runs([&](size_t i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::lock_guard<std::mutex> lock(mu);
    ++hits[i];
    ran_inner.insert(std::this_thread::get_id());
  });
  for (int h : hits) CHECK(h == 1);
  CHECK(ran_inner.size() == 2);
  // An inner exception is still the lowest index's.
  try {
    last_task_runs([&](size_t i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      if (i == 5 || i == 11) throw std::runtime_error("inner " + std::to_string(i));
    });
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()) == "inner 5");
  }
}

TEST_CASE("evaluate_design: the scenarios on 1 and 4 threads, bit-identical", "[parallel][tune]") {
  // tune_paper: eight starts (scenarios); the baseline and a design off the centre.
  const TuneProblem p = load_tune_problem("embedded:tune_paper").problem;
  REQUIRE(p.scenarios.size() == 8);
  for (const Design& d :
       {baseline_design(p), p.design.decode_unit(std::vector<double>(p.design.num_free(), 0.3))}) {
    DesignEvaluation serial, par;
    serial = on_workers(1, [&] { return evaluate_design(p, d); });
    par = on_workers(4, [&] { return evaluate_design(p, d); });
    check_same(p, serial, par);
  }
}

TEST_CASE("smooth program: values, gradient and Jacobian on 1 and 2 threads, bit-identical",
          "[parallel][tune]") {
  // tune_paper_margins (one scenario: its simulation beside the gap grid's rest points and
  // contact decay rates) and tune_robust (several scenarios), at two designs.
  for (const char* name : {"embedded:tune_paper_margins", "embedded:tune_robust"}) {
    INFO(name);
    const TuneProblem p = load_tune_problem(name).problem;
    const SmoothNlp nlp(p, objective_references(p));
    const size_t n = size_t(nlp.n()), m = size_t(nlp.m());
    for (double u : {0.5, 0.3}) {
      std::vector<double> x;
      REQUIRE(nlp.start_point(std::vector<double>(size_t(nlp.n_design()), u), x));
      auto values = [&] {
        std::vector<double> g(m + 1);
        REQUIRE(nlp.eval(x.data(), g[m], g.data()));
        return g;
      };
      auto derivatives = [&] {
        std::vector<double> out(1 + n + m + m * n);
        REQUIRE(nlp.eval_derivatives(x.data(), out[0], out.data() + 1, out.data() + 1 + n,
                                     out.data() + 1 + n + m));
        return out;
      };
      check_same(on_workers(1, values), on_workers(2, values));
      const std::vector<double> d1 = on_workers(1, derivatives), d2 = on_workers(2, derivatives);
      check_same(d1, d2);
    }
  }
}

TEST_CASE("tune: the local stage's multistarts on 1 and 3 threads, bit-identical",
          "[parallel][tune]") {
  // Three local starts from a screening, over two plants (each start's designs evaluated
  // over both scenarios: a parallel_for nested in a start's task, so serial there).
  const TuneProblem p = test::short_paper(
      {"scenarios=[{name: nominal}, {name: worn, plant_scale: {alpha_l: 2, alpha_r: 2}}]",
       "solver.local_starts=3", "solver.screen_points=24", "solver.global_max_evals=0",
       "solver.local_max_evals=120", "solver.polish_algorithm=none"});
  TuneResult serial, par;
  serial = on_workers(1, [&] { return run_tune(p, {}); });
  par = on_workers(3, [&] { return run_tune(p, {}); });
  INFO(serial.solver.solver);
  CHECK(serial.solver.solver.find("3 starts") != std::string::npos);
  check_same(p, serial, par);
}

TEST_CASE("tune: the Ipopt multistarts on 1 and 2 threads and in 2 processes, bit-identical",
          "[parallel][tune]") {
  // Three starts (the box centre, two seeded random points), each a plain solve, then two
  // in a trust region with the finite-difference Hessian (eval_h): every start on an
  // application of its own, the evaluations outside the Ipopt lock.
  for (const std::vector<std::string>& o :
       {std::vector<std::string>{"solver.name=ipopt", "solver.multistart=3"},
        std::vector<std::string>{"solver.name=ipopt", "solver.multistart=2",
                                 "solver.trust_radius=0.05", "solver.max_iter=60",
                                 "solver.hessian=exact_fd"}}) {
    const TuneProblem p = test::short_paper(o);
    TuneResult serial, par, procs;
    serial = on_workers(1, [&] { return run_tune(p, {}); });
    par = on_workers(2, [&] { return run_tune(p, {}); });
    // and in two processes (model/process_map.hpp, as gts tune runs them)
    allow_process_tasks(true);
    procs = on_workers(2, [&] { return run_tune(p, {}); });
    allow_process_tasks(false);
    INFO(serial.solver.solver);
    CHECK(serial.solver.solver.find(std::to_string(p.solver.ipopt.multistart) + " starts") !=
          std::string::npos);
    CHECK(serial.solver.gradient_evaluations > 0);
    check_same(p, serial, par);
    check_same(p, serial, procs);
  }
}

TEST_CASE("tune: Pareto payoff runs and sweeps side by side, bit-identical", "[parallel][tune]") {
  const TuneProblem p =
      test::short_paper({"pareto.enabled=true", "pareto.levels=3", "solver.global_max_evals=150",
                         "solver.local_max_evals=150", "pareto.local_max_evals=80"});
  ParetoResult serial, par;
  serial = on_workers(1, [&] { return run_pareto(p, {}); });
  par = on_workers(2, [&] { return run_pareto(p, {}); });
  CHECK(serial.status == par.status);
  CHECK(serial.evaluations == par.evaluations);
  CHECK(same_bits(serial.torque_lo, par.torque_lo));
  CHECK(same_bits(serial.torque_hi, par.torque_hi));
  check_same(p, serial.min_torque, par.min_torque);
  check_same(p, serial.min_objective, par.min_objective);
  REQUIRE(serial.points.size() == par.points.size());
  REQUIRE(serial.points.size() == 3);
  for (size_t i = 0; i < serial.points.size(); ++i) {
    INFO("point " << i);
    CHECK(same_bits(serial.points[i].torque_limit, par.points[i].torque_limit));
    CHECK(serial.points[i].dominated == par.points[i].dominated);
    check_same(p, serial.points[i].result, par.points[i].result);
  }
}

TEST_CASE("identify: Monte Carlo seeds on 1 and 3 threads, bit-identical", "[parallel][identify]") {
  const PlantParams truth;
  const SimulationProblem pb = test::paper_pd_sine(4.0);
  const auto log_of_seed = [&](int s) {
    return test::experiment(pb, test::acceptance_sensors(std::uint64_t(s)),
                            "seed " + std::to_string(s));
  };
  const IdentifyOptions o =
      test::free_options(truth, {"k_l", "k_r", "alpha_l", "alpha_r"}, {2.0, 0.5, 0.5, 2.0});
  std::vector<MonteCarloRun> serial, par;
  serial = on_workers(1, [&] { return identify_monte_carlo(3, log_of_seed, o, {}); });
  std::set<unsigned long> seen;
  {
    Workers w(3);
    par = identify_monte_carlo(3, log_of_seed, o,
                               [&](const MonteCarloRun& r) { seen.insert(r.seed); });
  }
  CHECK(seen == std::set<unsigned long>{1, 2, 3});
  REQUIRE(serial.size() == 3);
  REQUIRE(par.size() == 3);
  for (size_t i = 0; i < 3; ++i) {
    const IdentifyResult &a = serial[i].result, &b = par[i].result;
    INFO("seed " << serial[i].seed);
    CHECK(serial[i].seed == par[i].seed);
    CHECK(a.status == b.status);
    CHECK(a.iterations == b.iterations);
    check_same({a.sigma2, a.rms_smooth, a.rms_hard}, {b.sigma2, b.rms_smooth, b.rms_hard});
    REQUIRE(a.estimates.size() == b.estimates.size());
    for (size_t k = 0; k < a.estimates.size(); ++k) {
      check_same({a.estimates[k].value, a.estimates[k].initial},
                 {b.estimates[k].value, b.estimates[k].initial});
      // The standard errors come from ceres::Covariance (SuiteSparseQR on the ATLAS BLAS),
      // whose last bits depend on where its work arrays land in memory: the same fit on two
      // threads of one process (no parallel_for involved) differed by up to 5e-15 relative,
      // measured. So they agree to 1e-13 here, not bit for bit; the fit itself is exact.
      CHECK(a.estimates[k].std == Approx(b.estimates[k].std).epsilon(1e-13).margin(0));
      CHECK(a.estimates[k].std_model == Approx(b.estimates[k].std_model).epsilon(1e-13).margin(0));
    }
  }
}

TEST_CASE("identify: compare_coulomb's two fits side by side, bit-identical",
          "[parallel][identify]") {
  PlantParams truth;
  truth.T_cm = 0.02;
  truth.T_cl = 0.03;
  SimulationProblem pb = test::paper_pd_sine(5.0);
  pb.plant = truth;
  const ExperimentLog log = test::experiment(pb, test::acceptance_sensors(2));
  IdentifyOptions o = test::free_options(
      truth, {"k_l", "k_r", "alpha_l", "alpha_r", "T_cm", "T_cl"}, {2.0, 0.5, 0.5, 2.0, 1.5, 0.7});
  o.compare_coulomb = true;
  o.hold_auto = true;  // the default: each model chooses its own hold
  const IdentifyResult a = on_workers(1, [&] { return identify({log}, o); });
  const IdentifyResult b = on_workers(2, [&] { return identify({log}, o); });
  REQUIRE(a.coulomb_comparison.performed);
  CHECK(a.coulomb_comparison.chosen == b.coulomb_comparison.chosen);
  CHECK(a.status == b.status);
  CHECK(a.iterations == b.iterations);
  check_same({a.coulomb_comparison.coulomb.neg2_log_likelihood,
              a.coulomb_comparison.no_coulomb.neg2_log_likelihood, a.hold_choice.delta},
             {b.coulomb_comparison.coulomb.neg2_log_likelihood,
              b.coulomb_comparison.no_coulomb.neg2_log_likelihood, b.hold_choice.delta});
  REQUIRE(a.estimates.size() == b.estimates.size());
  for (size_t k = 0; k < a.estimates.size(); ++k)
    check_same({a.estimates[k].value}, {b.estimates[k].value});
}

TEST_CASE("verify: a scenario set on 1 and 3 threads, bit-identical", "[parallel][verify]") {
  const auto sub = scenario_subset(default_scenario_set(), 9, 5);
  REQUIRE(sub.size() == 9);
  const ScenarioSetResult a = run_scenario_set(sub, ScenarioSimOptions{}, 1);
  const ScenarioSetResult b = run_scenario_set(sub, ScenarioSimOptions{}, 3);
  REQUIRE(a.outcomes.size() == b.outcomes.size());
  for (size_t i = 0; i < a.outcomes.size(); ++i) {
    const ScenarioOutcome &x = a.outcomes[i], &y = b.outcomes[i];
    INFO("scenario " << x.id);
    CHECK(x.id == y.id);
    CHECK(x.status == y.status);
    CHECK(x.samples == y.samples);
    CHECK(x.steps == y.steps);
    check_same({x.t_reached, x.y_inf, x.deviation_inf, x.y_lin_inf, x.bound_deviation,
                x.bound_deviation_posterior, x.sigma_measured_norm_sup, x.sigma_mismatch_derived,
                x.torque_peak, x.theta_min, x.theta_max},
               {y.t_reached, y.y_inf, y.deviation_inf, y.y_lin_inf, y.bound_deviation,
                y.bound_deviation_posterior, y.sigma_measured_norm_sup, y.sigma_mismatch_derived,
                y.torque_peak, y.theta_min, y.theta_max});
  }
}

TEST_CASE("verify: the whole run (scenario sets, claims side by side) on 1 and 2 threads",
          "[parallel][verify]") {
  const VerifyInputs in = load_verify_inputs("embedded:paper_fl_step_rho20", {}, "").inputs;
  VerifyOptions o;
  o.max_scenarios = 40;
  o.workers = 1;
  const VerificationReport a = run_verification(in, o);
  o.workers = 2;
  const VerificationReport b = run_verification(in, o);
  CHECK(a.must_hold == b.must_hold);
  CHECK(a.must_hold_failed == b.must_hold_failed);
  REQUIRE(a.rows.size() == b.rows.size());
  for (size_t i = 0; i < a.rows.size(); ++i) {
    const ClaimRow &x = a.rows[i], &y = b.rows[i];
    INFO("row " << x.id);
    CHECK(x.id == y.id);
    CHECK(x.toolkit == y.toolkit);
    CHECK(x.verdict == y.verdict);
    CHECK(x.evidence == y.evidence);
    CHECK(x.passed == y.passed);
    REQUIRE(x.numbers.size() == y.numbers.size());
    for (size_t k = 0; k < x.numbers.size(); ++k) {
      CHECK(x.numbers[k].first == y.numbers[k].first);
      CHECK(same_bits(x.numbers[k].second, y.numbers[k].second));
    }
  }
  REQUIRE(a.tables.size() == b.tables.size());
  for (size_t i = 0; i < a.tables.size(); ++i) {
    INFO("table " << a.tables[i].name);
    CHECK(a.tables[i].name == b.tables[i].name);
    REQUIRE(a.tables[i].rows.size() == b.tables[i].rows.size());
    for (size_t r = 0; r < a.tables[i].rows.size(); ++r)
      check_same(a.tables[i].rows[r], b.tables[i].rows[r]);
  }
  REQUIRE(a.design_set.outcomes.size() == b.design_set.outcomes.size());
  for (size_t i = 0; i < a.design_set.outcomes.size(); ++i)
    CHECK(
        same_bits(a.design_set.outcomes[i].deviation_inf, b.design_set.outcomes[i].deviation_inf));
}

TEST_CASE("hunting check: the long runs on 1 and 3 threads, bit-identical", "[parallel][verify]") {
  for (const ControllerSpec& spec : {test::fl_design(20, {-3, -3, -3, -3}), test::tail_design()}) {
    SimulationProblem pb;
    pb.controller = spec;
    pb.reference.type = Reference::Type::step;
    pb.reference.value = 2.0;
    pb.x0 = PlantState<double>(2.0, 0.5, 10.0, 1.0);
    pb.integrator.max_steps = 5'000'000;
    const auto starts = hunting_starts(pb, 2);
    HuntingCheck a, b;
    a = on_workers(1, [&] { return hunting_check(pb, starts); });
    b = on_workers(3, [&] { return hunting_check(pb, starts); });
    REQUIRE(a.runs.size() == starts.size());
    REQUIRE(b.runs.size() == starts.size());
    for (size_t i = 0; i < a.runs.size(); ++i) {
      INFO(a.runs[i].start.label);
      CHECK(a.runs[i].status == b.runs[i].status);
      CHECK(a.runs[i].limit_cycle == b.runs[i].limit_cycle);
      CHECK(a.runs[i].at_rest == b.runs[i].at_rest);
      check_same({a.runs[i].tail_motion, a.runs[i].final_error},
                 {b.runs[i].tail_motion, b.runs[i].final_error});
    }
  }
}

TEST_CASE("tune outcome: rest check, responses and error curves side by side, bit-identical",
          "[parallel][tune]") {
  const TuneProblem p =
      load_tune_problem("embedded:tune_paper", {"simulation.t_final=12", "window=[4, 12]"}).problem;
  REQUIRE(p.scenarios.size() == 8);
  TuneResult r;
  r.baseline = evaluate_design(p, baseline_design(p));
  r.best = evaluate_design(p, p.design.decode_unit(std::vector<double>(p.design.num_free(), 0.4)));
  TuneOutcome a, b;
  a = on_workers(1, [&] { return tune_outcome(p, r); });
  b = on_workers(3, [&] { return tune_outcome(p, r); });
  CHECK(a.rest.status == b.rest.status);
  CHECK(a.rest.inside == b.rest.inside);
  check_same({a.rest.final_error, a.rest.tail_motion, a.rest.steady_state_error_worst},
             {b.rest.final_error, b.rest.tail_motion, b.rest.steady_state_error_worst});
  check_same(a.worst_tuned, b.worst_tuned);
  check_same(a.worst_baseline, b.worst_baseline);
  REQUIRE(a.scenario_errors.size() == 8);
  REQUIRE(b.scenario_errors.size() == 8);
  for (size_t i = 0; i < 8; ++i) {
    CHECK(a.scenario_errors[i].name == b.scenario_errors[i].name);
    check_same(a.scenario_errors[i].tuned, b.scenario_errors[i].tuned);
    check_same(a.scenario_errors[i].baseline, b.scenario_errors[i].baseline);
  }
  check_same(a.tuned_response.t, b.tuned_response.t);
  REQUIRE(a.tuned_response.x.size() == b.tuned_response.x.size());
  for (size_t i = 0; i < a.tuned_response.x.size(); ++i)
    CHECK(std::memcmp(a.tuned_response.x[i].data(), b.tuned_response.x[i].data(),
                      sizeof(double) * 4) == 0);
  check_same(a.baseline_response.tau, b.baseline_response.tau);
}
