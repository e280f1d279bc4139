// Long runs at rest (analysis/hunting_check.hpp) and claim 8.6 of `gts verify`
// (analysis/claims_at_rest.cpp): a design unstable against soft contacts hunts, a limit cycle
// whose amplitude a second integrator reproduces; designs stable against every contact come
// to rest from every start; the claim row carries the rest analysis' rates and the runs.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "analysis/claims.hpp"
#include "analysis/hunting_check.hpp"
#include "analysis/rest_stability.hpp"
#include "support/fl_designs.hpp"

using namespace gts;

namespace {

SimulationProblem step_problem(const ControllerSpec& spec) {
  SimulationProblem pb;  // Table I plant (the defaults), hard deadzone
  pb.plant_model = PlantModel{DeadzoneKind::hard, spec.rho};
  pb.controller = spec;
  pb.reference.type = Reference::Type::step;
  pb.reference.value = 2.0;
  pb.x0 = PlantState<double>(2.0, 0.5, 10.0, 1.0);
  return pb;
}

const ClaimRow& row(const std::vector<ClaimRow>& rows, const std::string& id) {
  const auto it =
      std::find_if(rows.begin(), rows.end(), [&](const ClaimRow& r) { return r.id == id; });
  REQUIRE(it != rows.end());
  return *it;
}

double number(const ClaimRow& r, const std::string& key) {
  for (const auto& [k, v] : r.numbers)
    if (k == key) return v;
  FAIL("no number " << key << " in row " << r.id);
  return 0.0;
}

}  // namespace

TEST_CASE(
    "hunting_check: the hunting design's limit cycle, reproduced by RK4; stable designs at rest",
    "[verify][hunting]") {
  const SimulationProblem tail = step_problem(test::tail_design());
  const std::vector<HuntingStart> starts = hunting_starts(tail, 4, 1);
  REQUIRE(starts.size() == 11);
  // The first six are those of results/tuning/hunting.md (r = 2, Table I).
  const double expected[6][4] = {{2, 0.5, 10, 1},       {0, 0, 0, 0},       {1.9, 0, 9.5, 0},
                                 {2.1, -0.5, 10.5, -1}, {1.99, 0, 9.95, 0}, {2, 0, 10.004, 0}};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 4; ++j)
      CHECK(starts[size_t(i)].x0[j] == Approx(expected[i][j]).margin(1e-12));

  const HuntingCheck hc = hunting_check(tail, starts);
  CHECK(hc.runs.front().at_rest);  // at rest from the paper's x0, which it was tuned on ...
  CHECK(hc.limit_cycles() >= 3);   // ... a limit cycle from others
  CHECK(hc.not_at_rest() == hc.limit_cycles());
  // The limit cycle is an attractor: every hunting run has the same load amplitude, and the
  // fixed-step RK4 (1 ms, no event location) reproduces it to 2 %.
  const HuntingRun* cyc = nullptr;
  for (const HuntingRun& r : hc.runs)
    if (r.limit_cycle) {
      if (!cyc) cyc = &r;
      CHECK(r.tail_motion == Approx(cyc->tail_motion).epsilon(0.01));
    }
  REQUIRE(cyc);
  CHECK(cyc->tail_motion > 1e-4);
  SimulationProblem rk4 = tail;
  rk4.method = IntegrationMethod::rk4;
  rk4.rk4_dt = 1e-3;
  const HuntingCheck hc4 = hunting_check(rk4, {cyc->start});
  REQUIRE(hc4.runs.front().status == Status::ok);
  CHECK(hc4.runs.front().limit_cycle);
  CHECK(hc4.runs.front().tail_motion == Approx(cyc->tail_motion).epsilon(0.02));

  for (const ControllerSpec& spec :
       {test::fl_design(20, {-3, -3, -3, -3}), test::contact_stable_design()}) {
    const SimulationProblem pb = step_problem(spec);
    const HuntingCheck h = hunting_check(pb, hunting_starts(pb, 4, 1));
    CHECK(h.not_at_rest() == 0);
  }
}

TEST_CASE(
    "claim 8.6: holds for the paper's design, fails for the hunting one, with the rest analysis' "
    "rates",
    "[verify][hunting]") {
  const ScenarioSetResult none;
  for (const bool hunting : {false, true}) {
    const ControllerSpec spec =
        hunting ? test::tail_design() : test::fl_design(20, {-3, -3, -3, -3});
    VerifyInputs in;
    in.design = spec;
    in.reference.type = Reference::Type::step;
    in.reference.value = 2.0;
    const ClaimContext ctx{in, none, none, {}};
    std::vector<ClaimRow> rows;
    std::vector<DataTable> tables;
    claims_at_rest(ctx, rows, tables);
    const ClaimRow& r = row(rows, "8.6");
    INFO(r.toolkit);
    CHECK_FALSE(r.must_hold);  // a property of the design, not a toolkit check
    const std::optional<RestStability> rs = rest_stability(step_problem(spec));
    REQUIRE(rs);
    CHECK(number(r, "rest_decay_rate") == rs->rest_decay_rate);
    CHECK(number(r, "contact_decay_rate") == rs->contact_decay_rate);
    REQUIRE(tables.size() == 2);
    CHECK(tables[0].name == "hunting_runs");
    CHECK(tables[1].name == "contact_rate_vs_stiffness");
    CHECK(tables[0].rows.size() == size_t(number(r, "runs")));
    CHECK(number(r, "runs") == 7 + in.hunting_random_states);
    if (hunting) {
      CHECK(rs->contact_decay_rate < 0);
      CHECK(r.verdict == "fails");
      CHECK(number(r, "runs_limit_cycle") >= 3);
    } else {
      CHECK(rs->contact_decay_rate > 0);
      CHECK(r.verdict == "holds");
      CHECK(number(r, "runs_not_at_rest") == 0);
    }
  }
}

TEST_CASE(
    "contact_rate_profile: never below contact_decay_rate in its range; finds the zero-margin "
    "design's soft-contact instability",
    "[verify][hunting]") {
  // The zero-margin Ipopt design of results/tuning (contact_0): contact_decay_rate ≈ 0 on
  // [1 %, 100 %] of max k, but unstable for softer contacts, which the rate does not see.
  const ControllerSpec zero_margin =
      test::fl_design(0.10000007469714006, {{-0.9129470377921711, 4.472508809552419},
                                            {-0.9129470377921711, -4.472508809552419},
                                            -0.2838433591308194,
                                            -8.932463271746041});
  std::vector<double> f;
  for (int i = 0; i <= 60; ++i) f.push_back(std::pow(10.0, -5.0 + 5.0 * i / 60.0));
  for (const ControllerSpec& spec : {test::fl_design(20, {-3, -3, -3, -3}), test::tail_design(),
                                     test::contact_stable_design(), zero_margin}) {
    const SimulationProblem pb = step_problem(spec);
    const std::optional<RestStability> rs = rest_stability(pb);
    REQUIRE(rs);
    const std::vector<double> prof = contact_rate_profile(pb, f);
    REQUIRE(prof.size() == f.size());
    // The eigenvalues at each sampled N (companion matrix) against the bisection on the
    // Liénard–Chipart rows (the exact minimum over the range): no sample lies below it, and
    // the grid (12 points a decade) comes within 0.1 % of it.
    double in_range = 1e300;
    for (size_t i = 0; i < f.size(); ++i)
      if (f[i] >= 0.01 * (1 - 1e-12)) {
        CHECK(prof[i] >= rs->contact_decay_rate - 1e-9 * (1 + std::abs(rs->contact_decay_rate)));
        in_range = std::min(in_range, prof[i]);
      }
    CHECK(in_range - rs->contact_decay_rate <= 1e-3 * std::abs(rs->contact_decay_rate) + 1e-6);
  }
  const SimulationProblem pb = step_problem(zero_margin);
  const std::vector<double> prof = contact_rate_profile(pb, f);
  CHECK(rest_stability(pb)->contact_decay_rate >= 0.0);
  CHECK(rest_stability(pb)->contact_decay_rate < 1e-6);
  CHECK(*std::min_element(prof.begin(), prof.begin() + 36) < -1e-3);  // f < 1 %: unstable somewhere
}
