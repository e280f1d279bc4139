// Identification from real-world logs (issue 16): irregular timestamps integrated as they
// are, the motor-encoder-only mode with its identifiable subset, and input_hold: auto.
#include <catch2/catch.hpp>
#include <cmath>

#include "support/identify_cases.hpp"

using namespace gts;
using gts::test::acceptance_sensors;
using gts::test::clean_sensors;
using gts::test::experiment;
using gts::test::free_options;
using gts::test::paper_pd_sine;

namespace {

using gts::test::kBacklash;
using gts::test::kFactor2;

const ParameterEstimate& estimate(const IdentifyResult& r, const std::string& name) {
  for (const auto& e : r.estimates)
    if (e.name == name) return e;
  FAIL("no estimate " << name);
  return r.estimates.front();
}

double rel_err(const IdentifyResult& r, const std::string& name, const PlantParams& truth) {
  const double t = plant_param(truth, plant_param_index(name));
  return (estimate(r, name).value - t) / t;
}

// The rows `keep` of `log`.
ExperimentLog subset(const ExperimentLog& log, const std::vector<size_t>& keep) {
  ExperimentLog e;
  e.name = log.name + " (irregular)";
  for (size_t k : keep) {
    e.t.push_back(log.t[k]);
    e.tau.push_back(log.tau[k]);
    e.theta_m.push_back(log.theta_m[k]);
    e.theta_l.push_back(log.theta_l[k]);
  }
  return e;
}

}  // namespace

TEST_CASE("identify: irregular timestamps (jitter, dropped samples) integrated as logged",
          "[identify][log]") {
  const PlantParams truth;
  // A 10 kHz log thinned to intervals of 0.9, 1.0, 1.1 ms in turn (±8 % jitter), with every
  // 97th interval a dropped sample (+1 ms) and one 6 ms gap at 4 s.
  const ExperimentLog dense = experiment(paper_pd_sine(8.0), acceptance_sensors(3, 10000.0));
  std::vector<size_t> keep{0};
  const int steps[3] = {9, 10, 11};
  for (int i = 1; keep.back() + 70 < dense.size(); ++i) {
    size_t step = size_t(steps[i % 3]);
    if (i % 97 == 0) step += 10;
    if (i == 4000) step = 60;
    keep.push_back(keep.back() + step);
  }
  const ExperimentLog log = subset(dense, keep);
  const IdentifyResult r = identify({log}, free_options(truth, kBacklash, kFactor2));
  REQUIRE(r.status == Status::ok);
  const SamplingStats& s = r.fits[0].sampling;
  CHECK(s.median_dt == Approx(1e-3).epsilon(1e-9));
  CHECK(s.jitter_percent == Approx(100.0 * std::sqrt(2.0 / 3.0) * 0.1).epsilon(0.02));
  const size_t intervals = keep.size() - 1;
  REQUIRE(intervals > 4000);
  CHECK(s.gaps == intervals / 97 + 1);  // every 97th, and the one at interval 4000
  CHECK(s.max_dt == Approx(6e-3).epsilon(1e-9));
  // Each estimate within 3 of its standard errors of the truth, and within 2 %.
  for (const auto& n : kBacklash) {
    const auto& e = estimate(r, n);
    CHECK(std::abs(e.value - plant_param(truth, plant_param_index(n))) < 3.0 * e.std);
    CHECK(std::abs(rel_err(r, n, truth)) < 0.02);
  }
}

TEST_CASE("identify: motor encoder only, the identifiable subset", "[identify][log]") {
  const PlantParams truth;
  ExperimentLog log = experiment(paper_pd_sine(10.0), acceptance_sensors(5), "motor only");
  log.theta_l.clear();
  REQUIRE(log.motor_only());
  const std::vector<std::string> names = {"J_m", "c_m", "alpha_l", "alpha_r"};
  const IdentifyResult r = identify({log}, free_options(truth, names, {1.3, 0.7, 1.2, 0.8}));
  // Without θ_l the load's angle is known only through the gap: shifting θ_l by δ and the
  // gap's edges by ∓N0 δ leaves every motor-side residual unchanged, so α_l and α_r are
  // not separately identifiable (their sum is); J_m and c_m are.
  CHECK(r.motor_only);
  CHECK(r.status == Status::not_identifiable);
  CHECK_FALSE(estimate(r, "alpha_l").identifiable);
  CHECK_FALSE(estimate(r, "alpha_r").identifiable);
  CHECK(std::isnan(estimate(r, "alpha_r").std));
  REQUIRE(estimate(r, "J_m").identifiable);
  REQUIRE(estimate(r, "c_m").identifiable);
  for (const char* n : {"J_m", "c_m"}) {
    const auto& e = estimate(r, n);
    CHECK(std::abs(e.value - plant_param(truth, plant_param_index(n))) < 3.0 * e.std);
    CHECK(std::abs(rel_err(r, n, truth)) < 0.01);
  }
  // The null direction: α_l and α_r in opposite senses (the rank test names both).
  CHECK(r.not_identifiable.size() == 2);
  CHECK(std::isnan(r.fits[0].fit_theta_l));
  CHECK(r.fits[0].fit_theta_m > 99.0);
}

TEST_CASE("identify: a motor-only fit that misses the data is not_converged, not an estimate",
          "[identify][log]") {
  // The backlash from factor-2 guesses without the load encoder: Levenberg–Marquardt ends in
  // a local minimum (on the paper's 20 s log: θ_m residual ~500× the encoder noise), which
  // reweighting alone would take for noise. The adequacy check names it.
  const PlantParams truth;
  ExperimentLog log = experiment(paper_pd_sine(10.0), acceptance_sensors(5), "motor only");
  log.theta_l.clear();
  const IdentifyResult r = identify({log}, free_options(truth, kBacklash, kFactor2));
  INFO(r.message);
  const double ratio = r.fits[0].rms_theta_m / 3e-5;  // the data's encoder noise ≈ 3e-5 rad
  CHECK(r.status == Status::not_converged);
  CHECK(r.message.find("did not reach the data") != std::string::npos);
  CHECK(ratio > 10.0);
  // k_l, k_r there are far from the truth: the status, not their flags, is what tells.
  CHECK(std::abs(rel_err(r, "k_l", truth)) > 0.05);
}

TEST_CASE("identify: input_hold auto picks zoh on a held log, linear on a continuous one",
          "[identify][log]") {
  const PlantParams truth;
  SimulationProblem held_pb = paper_pd_sine(10.0);
  held_pb.controller.sample_time = 1e-3;  // the drive's 1 kHz held PD command
  const ExperimentLog held = experiment(held_pb, acceptance_sensors(7), "held");
  const ExperimentLog cont = experiment(paper_pd_sine(10.0), acceptance_sensors(7), "continuous");
  IdentifyOptions o = free_options(truth, kBacklash, kFactor2);
  o.hold_auto = true;

  const IdentifyResult a_held = identify({held}, o);
  REQUIRE(a_held.status == Status::ok);
  CHECK(a_held.hold_choice.automatic);
  CHECK(a_held.hold_choice.method == "fit_comparison");  // noisy torque at the control rate
  CHECK(a_held.hold_choice.chosen == InputHold::zoh);
  CHECK(a_held.hold_choice.delta > 0);
  // The wrong hold (linear) on the held log biases α_r more than the choice.
  IdentifyOptions lin = o;
  lin.hold_auto = false;
  lin.hold = InputHold::linear;
  const IdentifyResult l_held = identify({held}, lin);
  CHECK(std::abs(rel_err(a_held, "alpha_r", truth)) < std::abs(rel_err(l_held, "alpha_r", truth)));
  // The alternative's estimates are the linear fit's.
  REQUIRE(a_held.hold_choice.alternative_names.size() == 4);
  CHECK(a_held.hold_choice.alternative_values[3] ==
        Approx(estimate(l_held, "alpha_r").value).epsilon(1e-9));
  // The zoh fit starts from the linear one's estimates at its last soft degree: a second
  // method, zoh from the guesses, lands on the same estimates.
  IdentifyOptions z = lin;
  z.hold = InputHold::zoh;
  const IdentifyResult z_held = identify({held}, z);
  REQUIRE(z_held.status == Status::ok);
  for (const auto& e : z_held.estimates) {
    INFO(e.name << ": cold zoh " << e.value << " ± " << e.std << ", warm "
                << estimate(a_held, e.name).value);
    CHECK(std::abs(estimate(a_held, e.name).value - e.value) < 0.05 * e.std);
  }

  const IdentifyResult a_cont = identify({cont}, o);
  REQUIRE(a_cont.status == Status::ok);
  CHECK(a_cont.hold_choice.chosen == InputHold::linear);
  CHECK(a_cont.hold_choice.delta < 0);
}

TEST_CASE("input_hold auto: a held command logged faster than it changes is a run of steps",
          "[identify][log]") {
  SimulationProblem pb = paper_pd_sine(2.0);
  pb.controller.sample_time = 1e-3;
  // 4 kHz logger, exact torque: 3 of 4 consecutive samples repeat the held command.
  const ExperimentLog held = experiment(pb, clean_sensors(4000.0));
  CHECK(repeated_torque_fraction({held}) == Approx(0.75).margin(0.01));
  const ExperimentLog cont = experiment(paper_pd_sine(2.0), clean_sensors(4000.0));
  CHECK(repeated_torque_fraction({cont}) < 0.01);
}

TEST_CASE("identify: input_hold auto on an oversampled held command: zoh by the steps test",
          "[identify][log]") {
  const PlantParams truth;
  SimulationProblem pb = paper_pd_sine(5.0);
  pb.controller.sample_time = 1e-3;
  const ExperimentLog held = experiment(pb, clean_sensors(4000.0), "held 4 kHz");
  IdentifyOptions o = free_options(truth, kBacklash, kFactor2);
  o.hold_auto = true;
  const IdentifyResult r = identify({held}, o);
  REQUIRE(r.status == Status::ok);
  CHECK(r.hold_choice.method == "steps");  // one fit, no comparison
  CHECK(r.hold_choice.chosen == InputHold::zoh);
  CHECK(std::isnan(r.hold_choice.delta));
  // zoh is the exact model of this log (the torque is held on each log interval): only the
  // integration error remains.
  for (const auto& n : kBacklash) CHECK(std::abs(rel_err(r, n, truth)) < 1e-3);
  // The same log under the default linear hold: fitted as asked, with a note that the torque
  // looks held (the steps test: 3 of 4 samples repeat at 4 kHz of a 1 kHz hold).
  o.hold_auto = false;
  o.hold = InputHold::linear;
  const IdentifyResult lin = identify({held}, o);
  CHECK(lin.hold_choice.chosen == InputHold::linear);
  CHECK(lin.hold_choice.repeated_fraction == Approx(0.75).margin(0.01));
  CHECK(lin.hold_choice.note.find("looks held") != std::string::npos);
  // A continuous torque gets no such note.
  SimulationProblem pc = paper_pd_sine(5.0);
  const IdentifyResult cont = identify({experiment(pc, clean_sensors(1000.0), "continuous")}, o);
  CHECK(cont.hold_choice.note.empty());
}
