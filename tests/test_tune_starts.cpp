// Tuning over a set of starts (initial_states) with per-start limits: the generated starts
// are the states the key table promises, plants × starts make the scenarios, a vs_baseline
// limit is f × the baseline design's own metric from that start (checked against a direct
// simulation), and a limit scoped to some starts ignores the others.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "analysis/metrics.hpp"
#include "io/tune_problem_file.hpp"
#include "tune/evaluate.hpp"
#include "tune/tuner.hpp"

using namespace gts;

namespace {
const Scenario& named(const TuneProblem& p, const std::string& n) {
  for (const auto& s : p.scenarios)
    if (s.name == n) return s;
  FAIL("no scenario " << n);
  return p.scenarios.front();
}
}  // namespace

TEST_CASE("initial_states: listed and generated starts, plants x starts", "[tune][starts]") {
  const TuneProblem p = load_tune_problem("embedded:tune_paper").problem;
  REQUIRE(p.scenarios.size() == 8);
  const PlantParams& pl = p.plant;
  CHECK(named(p, "move").x0 == PlantState<double>(1.5, -0.3, 7.5, -1.0));
  // At rest at r = 2 with the motor on either edge of the gap.
  CHECK(named(p, "gap_left").x0 == PlantState<double>(2.0, 0.0, pl.N0 * 2.0 - pl.alpha_l, 0.0));
  CHECK(named(p, "gap_right").x0 == PlantState<double>(2.0, 0.0, pl.N0 * 2.0 + pl.alpha_r, 0.0));
  // The paper's x0 moved by ±0.5 rad (θ kept) and ±0.5 rad/s (θ̇ kept).
  const PlantState<double> x0(2.0, 0.5, 10.0, 1.0);
  const PlantState<double> up = named(p, "paper_pos_plus").x0,
                           fast = named(p, "paper_vel_minus").x0;
  CHECK(up[0] == Approx(x0[0] + 0.5));
  CHECK(up[2] - pl.N0 * up[0] == Approx(x0[2] - pl.N0 * x0[0]));
  CHECK(fast[1] == Approx(x0[1] - 0.5));
  CHECK(fast[3] - pl.N0 * fast[1] == Approx(x0[3] - pl.N0 * x0[1]));
  // Two plants × the eight starts.
  const TuneProblem q =
      load_tune_problem(
          "embedded:tune_paper",
          {"scenarios=[{name: nominal}, {name: worn, plant_scale: {alpha_l: 2, alpha_r: 2}}]"})
          .problem;
  REQUIRE(q.scenarios.size() == 16);
  CHECK(q.scenarios[9].name == "worn/move");
  CHECK(q.scenarios[9].start == "move");
  CHECK(q.scenarios[9].plant.alpha_l == Approx(2 * pl.alpha_l));
}

TEST_CASE("vs_baseline limits are f x the baseline's own metric from each start, at least at_least",
          "[tune][starts]") {
  TuneProblem p =
      load_tune_problem("embedded:tune_paper", {"simulation.t_final=12", "window=[4, 12]"}).problem;
  resolve_baseline_limits(p);
  const Constraint* rel = nullptr;
  for (const auto& c : p.constraints)
    if (c.vs_baseline > 0) rel = &c;
  REQUIRE(rel);
  REQUIRE(rel->scenario_limits.size() == p.scenarios.size());
  // Independently: simulate the baseline from each start and take its torque peak.
  const Design b = baseline_design(p);
  for (size_t i = 0; i < p.scenarios.size(); ++i) {
    INFO(p.scenarios[i].name);
    const SimulationProblem pb = scenario_problem(p, p.scenarios[i], b);
    const Metrics m = compute_metrics(pb, simulate(pb));
    CHECK(rel->scenario_limits[i] == Approx(std::max(0.15, 1.1 * m.torque_peak)).epsilon(1e-12));
  }
  // From rest on a gap edge the paper's design needs ~2e-4 N·m: the floor of 0.15 applies.
  CHECK(rel->scenario_limits[2] == 0.15);
  // The far starts need more than 0.15 N·m: their own limit is above the spec's.
  CHECK(rel->scenario_limits[1] > 0.15);
}

TEST_CASE(
    "prepare_tune_problem fills vs_baseline limits; Ipopt refuses the impact count at "
    "parse time",
    "[tune][starts]") {
  // gts tune and the Python module both call prepare_tune_problem after parsing.
  // tune_paper_equilibrium: the formulation Ipopt takes (tune_paper's window is not smooth).
  for (const char* c :
       {"constraints.impacts={max: 5}", "constraints.impacts={vs_baseline: 2, at_least: 3}"}) {
    INFO(c);
    CHECK_THROWS_WITH(
        load_tune_problem("embedded:tune_paper_equilibrium", {c, "solver.name=ipopt"}),
        Catch::Contains("constraints.impacts") && Catch::Contains("use solver nlopt"));
  }
  TuneProblem p = load_tune_problem("embedded:tune_paper",
                                    {"simulation.t_final=12", "window=[4, 12]",
                                     "constraints.impacts={vs_baseline: 2, at_least: 3}"})
                      .problem;
  prepare_tune_problem(p);
  const Constraint* imp = nullptr;
  for (const auto& c : p.constraints)
    if (c.metric == TuneMetric::impacts) imp = &c;
  REQUIRE(imp);
  REQUIRE(imp->scenario_limits.size() == p.scenarios.size());
  // Independently: 2 × the baseline's own impact count from each start, at least 3.
  const Design b = baseline_design(p);
  for (size_t i = 0; i < p.scenarios.size(); ++i) {
    const SimulationProblem pb = scenario_problem(p, p.scenarios[i], b);
    const Metrics m = compute_metrics(pb, simulate(pb));
    CHECK(imp->scenario_limits[i] == Approx(std::max(3.0, 2.0 * double(m.contact_switches))));
  }
}

TEST_CASE("a limit scoped to some starts ignores the others", "[tune][starts]") {
  // The paper's design meets torque <= 0.15 from the paper's x0 (0.061 N·m) but not from the
  // move (0.19 N·m): scoped to [paper] it is met, on every start it is not.
  const std::vector<std::string> base = {
      "simulation.t_final=12", "window=[4, 12]", "constraints.rest_decay_rate=~",
      "constraints.contact_decay_rate=~", "constraints.settling_time=~"};
  auto with = [&](const std::string& c) {
    std::vector<std::string> o = base;
    o.push_back(c);
    TuneProblem p = load_tune_problem("embedded:tune_paper", o).problem;
    resolve_baseline_limits(p);
    return evaluate_design(p, baseline_design(p));
  };
  const DesignEvaluation scoped = with("constraints.torque_peak={max: 0.15, starts: [paper]}");
  const DesignEvaluation all = with("constraints.torque_peak={max: 0.15}");
  CHECK(scoped.feasible);
  CHECK(scoped.margins[0] == Approx(0.15 - scoped.scenarios[0].metrics.torque_peak));
  CHECK_FALSE(all.feasible);
  CHECK(all.margins[0] == Approx(0.15 - all.metric(TuneMetric::torque_peak)));
  CHECK(all.metric(TuneMetric::torque_peak) > 0.19);
}

TEST_CASE("window_error of a tune evaluation is the worst start's exact window error",
          "[tune][starts]") {
  const TuneProblem p =
      load_tune_problem("embedded:tune_paper", {"simulation.t_final=12", "window=[4, 12]"}).problem;
  const DesignEvaluation e = evaluate_design(p, baseline_design(p));
  double worst = 0.0;
  for (const auto& se : e.scenarios) {
    REQUIRE(se.metrics.window_error.size() == 1);
    CHECK(se.window_error == Approx(se.metrics.window_error[0].value).epsilon(1e-15));
    worst = std::max(worst, se.window_error);
  }
  CHECK(e.objective == Approx(worst).epsilon(1e-15));
  // The gap-edge starts never move the load (y = r throughout: the motor stays in the gap).
  CHECK(e.scenarios[2].window_error < 1e-12);
}

TEST_CASE(
    "robust.from_identification: plants on the 95 % boundary of the identification's covariance",
    "[tune][starts]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("gts_tune_ident_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // A report.json as gts identify writes it (the keys the parser reads): two free parameters
  // with std 1e-3 and 2e-5 and correlation 0.6.
  const std::string report = (dir / "report.json").string();
  {
    std::ofstream o(report);
    o << R"({"status": "ok",
      "plant": {"J_m": 0.01, "J_l": 0.5, "c_m": 0.1, "c_l": 0.12, "N0": 5, "k_l": 0.21, "k_r": 0.3, "alpha_l": 0.0021, "alpha_r": 0.001},
      "estimates": {"k_l": {"value": 0.21, "std": 1e-3}, "alpha_l": {"value": 0.0021, "std": 2e-5}},
      "correlation": {"names": ["k_l", "alpha_l"], "matrix": [[1.0, 0.6], [0.6, 1.0]]}})";
  }
  const TuneProblem p =
      load_tune_problem("embedded:tune_paper",
                        {"robust={from_identification: '" + report + "', scenarios: 6, seed: 3}"})
          .problem;
  REQUIRE(p.scenarios.size() == 7 * 8);  // (identified + 6 drawn) × 8 starts
  CHECK(p.scenarios[0].name == "identified/paper");
  CHECK(p.scenarios[0].plant.k_l == 0.21);
  // Every drawn plant: (θ - θ̂)ᵀ Σ⁻¹ (θ - θ̂) = χ²_{2, 0.95} = 5.991 (Σ⁻¹ in closed form for 2 × 2).
  const double s1 = 1e-3, s2 = 2e-5, rho = 0.6, det = s1 * s1 * s2 * s2 * (1 - rho * rho);
  for (size_t k = 8; k < p.scenarios.size(); k += 8) {
    const double d1 = p.scenarios[k].plant.k_l - 0.21, d2 = p.scenarios[k].plant.alpha_l - 0.0021;
    const double m2 = (s2 * s2 * d1 * d1 - 2 * rho * s1 * s2 * d1 * d2 + s1 * s1 * d2 * d2) / det;
    INFO(p.scenarios[k].name);
    CHECK(m2 == Approx(5.991465).epsilon(1e-6));
    CHECK(p.scenarios[k].plant.k_r == 0.3);  // not free: the identified value
  }
  // A failed identification is no uncertainty to design against: exit 2 material.
  {
    std::ofstream o(report);
    o << R"({"status": "not_identifiable"})";
  }
  CHECK_THROWS_WITH(
      load_tune_problem("embedded:tune_paper", {"robust={from_identification: '" + report + "'}"}),
      Catch::Contains("status 'not_identifiable'"));
  // --plant FILE: the plant block as an override, doubles exact.
  const std::string ident = (dir / "identified.yaml").string();
  {
    std::ofstream o(ident);
    o << "name: x\nplant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2000019246, "
         "k_r: 0.3, "
         "alpha_l: 0.00200467429, alpha_r: 0.001}\n";
  }
  const TuneProblem q =
      load_tune_problem("embedded:tune_paper", {plant_override_from_file(ident)}).problem;
  CHECK(q.plant.k_l == 0.2000019246);
  CHECK(q.plant.alpha_l == 0.00200467429);
  CHECK(q.scenarios[2].x0[2] ==
        Approx(5 * 2.0 - 0.00200467429).epsilon(1e-15));  // gap_left on the new gap
  fs::remove_all(dir);
}
