// Identification on the hard deadzone (2) itself (identify.model: hard_events): the
// open-loop segment integrated by event-located, mode-locked RK4 (sim/rk4_events.hpp).
//  * on the stiff gear (J_m 2e-4, J_l 0.05, N0 10, k 300/400, 2 kHz) the segment keeps
//    order 4 with contacts, where plain RK4 on (2) does not;
//  * the Jet Jacobian of a segment's residuals equals central differences;
//  * on the paper plant's acceptance log it lands where the smooth continuation lands
//    (two models of the same data) and meets the acceptance.
#include <ceres/jet.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "identify/open_loop.hpp"
#include "identify/segment_cost.hpp"
#include "io/identify_problem.hpp"
#include "io/yaml_util.hpp"
#include "model/errors.hpp"
#include "support/identify_cases.hpp"
#include "support/stiff_gear.hpp"

using namespace gts;
using gts::test::acceptance_sensors;
using gts::test::experiment;
using gts::test::free_options;
using gts::test::max_theta_error;
using gts::test::paper_pd_sine;
using gts::test::stiff_gear;

namespace {

// 50 ms at 2 kHz of a torque that drives the gear through the gap into both flanks.
ExperimentLog stiff_log() {
  ExperimentLog log;
  log.name = "stiff";
  for (int k = 0; k <= 100; ++k) {
    const double t = k / 2000.0;
    log.t.push_back(t);
    log.tau.push_back(0.4 * std::sin(2 * M_PI * 30 * t) + 0.05 * std::sin(2 * M_PI * 170 * t));
    log.theta_m.push_back(0.0);
    log.theta_l.push_back(0.0);
  }
  return log;
}

int contact_changes(const std::vector<PlantState<double>>& x, const PlantParams& p) {
  int n = 0;
  for (size_t k = 1; k < x.size(); ++k)
    n += contact_of(x[k][2] - p.N0 * x[k][0], p.alpha_l, p.alpha_r) !=
         contact_of(x[k - 1][2] - p.N0 * x[k - 1][0], p.alpha_l, p.alpha_r);
  return n;
}
// The acceptance log (20 s PD sine, the sensors, seed 1) and the four backlash
// parameters free from factor-2 guesses, as the hard_events tests fit them.
const std::vector<std::string>& kBacklashParams = gts::test::kBacklash;
ExperimentLog acceptance_log() {
  return experiment(paper_pd_sine(20.0), acceptance_sensors(1), "seed1");
}
IdentifyOptions backlash_options_from_factor2(const PlantParams& truth) {
  return free_options(truth, kBacklashParams, gts::test::kFactor2);
}
// The same, model hard_events.
IdentifyOptions hard_events_options(const PlantParams& truth) {
  IdentifyOptions o = backlash_options_from_factor2(truth);
  o.model = IdentifyModel::hard_events;
  return o;
}
}  // namespace

TEST_CASE("identify: hard_events segment on the stiff gear keeps order 4", "[identify]") {
  const PlantParams p = stiff_gear();
  const ExperimentLog log = stiff_log();
  const PlantState<double> x0 = PlantState<double>::Zero();
  const PlantModel hard{DeadzoneKind::hard, 0.0};
  const int n = rk4_substeps(std::max(p.k_l, p.k_r), p.J_m, p.J_l, p.N0, p.c_m, p.c_l, 5e-4);
  REQUIRE(n == 4);
  const auto ref = simulate_log(p, log, x0, InputHold::linear, 512 * n, hard, true);
  const int changes = contact_changes(ref, p);
  INFO("contact changes seen at the samples: " << changes);
  REQUIRE(changes >= 4);
  // Errors at n … 16n sub-steps per sample (n: the rule's step, ω h = 0.25). RK4 is not yet
  // asymptotic at ω h = 0.25 (ratios 10, 9, 13, 15 towards 16), so the order is read on
  // the finest pair.
  double e[5], q[5];
  for (int i = 0; i < 5; ++i) {
    e[i] =
        max_theta_error(simulate_log(p, log, x0, InputHold::linear, n << i, hard, true), ref, p.N0);
    q[i] = max_theta_error(simulate_log(p, log, x0, InputHold::linear, n << i, hard), ref, p.N0);
  }
  INFO("events: " << e[0] << ", " << e[1] << ", " << e[2] << ", " << e[3] << ", " << e[4]
                  << " | plain RK4 on (2): " << q[0] << ", " << q[1] << ", " << q[2] << ", " << q[3]
                  << ", " << q[4]);
  CHECK(e[3] / e[4] > 13.0);  // order 4 (16)
  CHECK(e[3] / e[4] < 19.0);
  CHECK(e[0] / e[4] > 5000.0);  // 16^4 = 65536 asymptotically; 8^4 = 4096 would be order 3
  CHECK(q[0] / q[4] < 4096.0);  // plain RK4 loses order at the kinks
  CHECK(e[0] < 1e-6);           // far below the 3e-5 rad encoder noise at the rule's step
  CHECK(q[0] > 50.0 * e[0]);
}

TEST_CASE("identify: hard_events segment Jacobian equals central differences", "[identify]") {
  using J = ceres::Jet<double, 8>;  // 4 initial states + 4 backlash parameters
  const PlantParams p = stiff_gear();
  const ExperimentLog log = stiff_log();
  SegmentContext c;
  c.fixed = p;
  c.slot.fill(-1);
  for (int i = 0; i < 4; ++i) c.slot[5 + i] = i;  // k_l, k_r, alpha_l, alpha_r
  c.events = true;
  c.hold = InputHold::linear;
  SegmentSpec s;
  s.log = &log;
  s.first = 0;
  s.count = 100;
  s.n_sub = 4;
  s.w_theta_m = 1.0;
  s.w_theta_l = 1.0;
  const int m = s.num_residuals();
  const double x0[4] = {0.0, 0.0, 0.0, 0.0};
  const double th[4] = {p.k_l, p.k_r, p.alpha_l, p.alpha_r};
  J xj[4], tj[4];
  for (int i = 0; i < 4; ++i) {
    xj[i] = J(x0[i], i);
    tj[i] = J(th[i], 4 + i);
  }
  std::vector<J> rj(m);
  REQUIRE(segment_residuals<J>(c, s, xj, nullptr, tj, rj.data()));
  double worst = 0;
  for (int d = 0; d < 8; ++d) {
    double xp[4], xm[4], tp[4], tm[4];
    for (int i = 0; i < 4; ++i) xp[i] = xm[i] = x0[i], tp[i] = tm[i] = th[i];
    const double del = d < 4 ? (d % 2 ? 1e-6 : 1e-8) : 1e-6 * th[d - 4];  // speeds: 1e-6 rad/s
    if (d < 4)
      xp[d] += del, xm[d] -= del;
    else
      tp[d - 4] += del, tm[d - 4] -= del;
    std::vector<double> rp(m), rm(m);
    REQUIRE(segment_residuals<double>(c, s, xp, nullptr, tp, rp.data()));
    REQUIRE(segment_residuals<double>(c, s, xm, nullptr, tm, rm.data()));
    double num = 0, den = 0;
    for (int r = 0; r < m; ++r) {
      const double fd = (rp[r] - rm[r]) / (2 * del);
      num = std::max(num, std::abs(rj[r].v[d] - fd));
      den = std::max(den, std::abs(fd));
    }
    INFO("direction " << d << ": max |jet − fd| / max |fd| = " << num / den);
    CHECK(num / den < 1e-6);
    worst = std::max(worst, num / den);
  }
  INFO("worst " << worst);
  CHECK(worst < 1e-6);
}

TEST_CASE("identify: hard_events on the acceptance log agrees with the smooth continuation",
          "[identify]") {
  const PlantParams truth;
  const ExperimentLog log = acceptance_log();
  IdentifyOptions o = backlash_options_from_factor2(truth);
  const IdentifyResult smooth = identify({log}, o);
  o.model = IdentifyModel::hard_events;
  const IdentifyResult hard = identify({log}, o);
  REQUIRE(smooth.status == Status::ok);
  REQUIRE(hard.status == Status::ok);
  REQUIRE(hard.stages.back().hard_events);
  // The continuation stopped early (mismatch below events_switch), then the hard stage.
  CHECK(hard.stages.size() < smooth.stages.size());
  for (size_t i = 0; i < kBacklashParams.size(); ++i) {
    const auto& eh = hard.estimates[i];
    const auto& es = smooth.estimates[i];
    const double t = plant_param(truth, plant_param_index(eh.name));
    INFO(eh.name << ": hard_events " << eh.value << " ± " << eh.std << ", smooth " << es.value
                 << " ± " << es.std);
    // Two models of the same data: the smooth one at mismatch < 0.1 std errors.
    CHECK(std::abs(eh.value - es.value) < 0.2 * es.std);
    CHECK(std::abs(eh.value - t) < 3.0 * eh.std);
    CHECK(std::abs(eh.value - t) / t < (i < 2 ? 0.005 : 0.02));  // issue 5 acceptance
    CHECK(eh.std == Approx(es.std).epsilon(0.1));
  }
}

// The continuation's stages before the final solve stop at solver.stage_function_tolerance
// (1e-7): a second method, every stage at the final tolerance (1e-10), lands on the same
// estimates — the final solve sets the digits — in more iterations.
TEST_CASE("identify: loose continuation stages land where tight ones do", "[identify]") {
  const PlantParams truth;
  const ExperimentLog log = acceptance_log();
  for (const IdentifyModel model : {IdentifyModel::smooth, IdentifyModel::hard_events}) {
    IdentifyOptions o = backlash_options_from_factor2(truth);
    o.model = model;
    const IdentifyResult loose = identify({log}, o);
    o.stage_function_tolerance = o.function_tolerance;
    const IdentifyResult tight = identify({log}, o);
    REQUIRE(loose.status == Status::ok);
    REQUIRE(tight.status == Status::ok);
    INFO(to_string(model) << ": iterations " << loose.iterations << " loose, " << tight.iterations
                          << " tight");
    CHECK(loose.iterations < tight.iterations);
    for (size_t i = 0; i < kBacklashParams.size(); ++i) {
      const auto& el = loose.estimates[i];
      const auto& et = tight.estimates[i];
      INFO(el.name << ": " << el.value << " (loose) vs " << et.value << " (tight) ± " << et.std);
      CHECK(std::abs(el.value - et.value) < 0.02 * et.std);
      CHECK(el.std == Approx(et.std).epsilon(0.01));
    }
  }
}

// input_hold auto's zoh fit starts from the linear fit's estimates; under hard_events it skips
// the continuation in ϱ altogether (Fit's `warm`). A second method, the zoh fit from the
// guesses with the whole continuation, lands on the same estimates.
TEST_CASE("identify: hard_events with input_hold auto: the warm zoh fit equals a cold one",
          "[identify]") {
  const PlantParams truth;
  const ExperimentLog log = acceptance_log();
  IdentifyOptions o = hard_events_options(truth);
  o.hold_auto = true;
  const IdentifyResult a = identify({log}, o);
  REQUIRE(a.status == Status::ok);
  REQUIRE(a.hold_choice.method == "fit_comparison");
  CHECK(a.hold_choice.chosen == InputHold::linear);  // a continuous torque, sampled
  o.hold_auto = false;
  o.hold = InputHold::zoh;
  const IdentifyResult z = identify({log}, o);
  REQUIRE(z.status == Status::ok);
  REQUIRE(a.hold_choice.alternative_values.size() == kBacklashParams.size());
  for (size_t i = 0; i < kBacklashParams.size(); ++i) {
    INFO(kBacklashParams[i] << ": warm zoh " << a.hold_choice.alternative_values[i] << ", cold "
                            << z.estimates[i].value << " ± " << z.estimates[i].std);
    CHECK(std::abs(a.hold_choice.alternative_values[i] - z.estimates[i].value) <
          0.05 * z.estimates[i].std);
  }
}

TEST_CASE("identify: the model key of problem files", "[identify]") {
  const std::string head =
      "plant: {J_m: 2.0e-4, J_l: 0.05, c_m: 0.01, c_l: 0.2, N0: 10, k_l: 300, k_r: 400, "
      "alpha_l: 0.005, alpha_r: 0.003}\n"
      "identify:\n  logs: [a.csv]\n  free: [k_l]\n";
  const auto parse = [&](const std::string& extra) {
    return parse_identify_problem(load_yaml_text(head + extra, "p.yaml"), "p", ".").options;
  };
  CHECK(parse("").model == IdentifyModel::smooth);  // the default
  const IdentifyOptions o = parse("  model: hard_events\n  rho: {events_switch: 3}\n");
  CHECK(o.model == IdentifyModel::hard_events);
  CHECK(o.events_switch == 3.0);
  try {
    parse("  model: hard\n");
    FAIL("no InputError");
  } catch (const InputError& e) {
    const std::string msg = e.what();
    INFO(msg);
    CHECK(msg.find("p.yaml") != std::string::npos);
    CHECK(msg.find("model") != std::string::npos);
    CHECK(msg.find("hard_events") != std::string::npos);  // names the choices
  }
  CHECK_THROWS_AS(parse("  rho: {events_switch: -1}\n"), InputError);
  CHECK(parse("").settle_tolerance == 1e-6);
  CHECK(parse("  solver: {settle_tolerance: 0, settle_window: 5}\n").settle_window == 5);
  CHECK_THROWS_AS(parse("  solver: {settle_tolerance: -1}\n"), InputError);
  CHECK_THROWS_AS(parse("  solver: {settle_window: 0}\n"), InputError);
}

TEST_CASE("identify: the settle rule of hard_events stops on the parameters, not the states",
          "[identify]") {
  const PlantParams truth;
  const ExperimentLog log = acceptance_log();
  IdentifyOptions o = hard_events_options(truth);
  o.settle_tolerance = 0.0;  // off: Ceres's own tolerances end the final stage
  const IdentifyResult off = identify({log}, o);
  o.settle_tolerance = 1e-6;  // the default
  const IdentifyResult def = identify({log}, o);
  o.settle_tolerance = 1e-3;  // loose: must fire
  o.settle_window = 2;
  const IdentifyResult loose = identify({log}, o);
  REQUIRE(off.status == Status::ok);
  REQUIRE(def.status == Status::ok);
  REQUIRE(loose.status == Status::ok);
  CHECK(off.message.find("settle rule") == std::string::npos);
  INFO(loose.message);
  CHECK(loose.message.find("settle rule") != std::string::npos);
  CHECK(loose.stages.back().iterations <= off.stages.back().iterations);
  for (size_t i = 0; i < kBacklashParams.size(); ++i) {
    const auto& a = off.estimates[i];
    const auto& b = def.estimates[i];
    INFO(a.name << ": settle off " << a.value << ", default " << b.value << " ± " << a.std);
    // The default rule stops where the parameters no longer move: the same estimate to a
    // small fraction of its standard error.
    CHECK(std::abs(b.value - a.value) < 0.05 * a.std);
  }
}
