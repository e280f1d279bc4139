// Identification of the drive parameters J_m, J_l, c_m, c_l (and N0) besides the backlash
// (issue 5: "each of the nine plant parameters fixed or free, with an initial guess and
// bounds (sensible defaults, e.g. from an equation-error fit)").
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "identify/equation_error.hpp"
#include "support/identify_cases.hpp"

using namespace gts;
using gts::test::acceptance_sensors;
using gts::test::clean_sensors;
using gts::test::experiment;
using gts::test::paper_pd_sine;

namespace {

const std::vector<std::string> kDrive = {"J_m", "J_l", "c_m", "c_l"};
const std::vector<std::string> kAll8 = {"J_m", "J_l", "c_m",     "c_l",
                                        "k_l", "k_r", "alpha_l", "alpha_r"};

double truth_of(const std::string& n) { return plant_param(PlantParams{}, plant_param_index(n)); }

// Free parameters from the equation-error fit (initial: auto), the plant's values (the
// fallback guesses) off by a factor of 2, alternately up and down.
IdentifyOptions auto_options(const std::vector<std::string>& names) {
  IdentifyOptions o;
  o.hold = InputHold::linear;
  int i = 0;
  for (const auto& n : names) {
    FreeParameter f;
    f.index = plant_param_index(n);
    o.free.push_back(f);
    plant_param(o.plant, f.index) *= (i++ % 2 ? 0.5 : 2.0);
  }
  return o;
}

}  // namespace

TEST_CASE("identify drive: equation error recovers J_m, J_l, c_m, c_l from a clean log",
          "[identify][drive]") {
  // Noise-free log (no quantisation, no noise): the only error is the derivative estimate,
  // a least-squares quadratic over ±w samples. For a harmonic of frequency ω it biases the
  // first derivative by (ωW)²/10 and the second by (ωW)²/14 (W = w·h). The fastest mode of
  // the plant in contact is ω = sqrt(k_r (1/J_m + N0²/J_l)) = 6.7 rad/s; at w = 5 (W = 5 ms)
  // that is ≤ 1.1e-4. The regression splits the reflected inertia and friction into motor
  // and load parts through the gear's relative motion, which amplifies the bias (its
  // condition number is 270, but the bias is not aligned with the worst direction): we
  // allow 10×, 1e-3. Guesses (the fallback values) are off by a factor of 2: before the
  // derivative window was chosen with the free ones fitted, the widest window won and J_m
  // was 4 % off.
  const ExperimentLog log = experiment(paper_pd_sine(20.0), clean_sensors(), "clean");
  const IdentifyOptions o = auto_options(kAll8);
  std::array<bool, kNumAllPlantParams> free{};
  for (const auto& n : kAll8) free[plant_param_index(n)] = true;
  const EquationErrorFit ee = equation_error_fit({log}, o.plant, free);
  INFO(ee.note);
  for (const auto& n : kAll8) {
    const double rel = plant_param(ee.plant, plant_param_index(n)) / truth_of(n) - 1;
    INFO(n << " relative error " << rel);
    CHECK(ee.estimated[plant_param_index(n)]);
    if (n[0] == 'J' || n[0] == 'c' || n[0] == 'k') CHECK(std::abs(rel) < 1e-3);
    // The break points come from the intercepts of the flanks' lines: 1 % (they are
    // intercepts of lines fitted over θ up to 0.46 rad, 200× the gap).
    if (n[0] == 'a') CHECK(std::abs(rel) < 1e-2);
  }
  // The same on the acceptance log (2^16 / 2^18 counts/rev, 1e-5 rad noise, 1 % torque
  // noise): the derivatives are noisy, a wider window is chosen and its lag biases the
  // inertias; measured: J_m −1.3 %, J_l +0.7 %, c_m +0.3 %, c_l −2.6 %; a start well inside
  // the output-error fit's basin (next test).
  const ExperimentLog noisy = experiment(paper_pd_sine(20.0), acceptance_sensors(1), "noisy");
  const EquationErrorFit en = equation_error_fit({noisy}, o.plant, free);
  for (const auto& n : kDrive) {
    const double rel = plant_param(en.plant, plant_param_index(n)) / truth_of(n) - 1;
    INFO(n << " relative error " << rel);
    CHECK(std::abs(rel) < 0.05);
  }
}

namespace {
void check_recovered(const IdentifyResult& r, double max_rel) {
  INFO(r.message);
  REQUIRE(r.status == Status::ok);
  for (const auto& e : r.estimates) {
    const double t = truth_of(e.name);
    INFO(e.name << " = " << e.value << " ± " << e.std << " (truth " << t << ", start " << e.initial
                << " from " << e.initial_source << ")");
    CHECK(e.identifiable);
    CHECK(std::isfinite(e.std));
    CHECK(std::abs(e.value - t) < 3.0 * e.std);
    CHECK(std::abs(e.value - t) < max_rel * t);
  }
  CHECK(r.covariance_crosscheck >= 0);
  CHECK(r.covariance_crosscheck < 1e-6);
}
}  // namespace

TEST_CASE("identify drive: output error with J_m, J_l, c_m, c_l free recovers them",
          "[identify][drive]") {
  // Acceptance log, 10 s; the drive parameters alone, from initial: auto (equation error),
  // their fallback values off by a factor of 2.
  const ExperimentLog log = experiment(paper_pd_sine(10.0), acceptance_sensors(4), "seed4");
  const IdentifyResult r = identify({log}, auto_options(kDrive));
  for (const auto& e : r.estimates) CHECK(e.initial_source == "equation_error");
  check_recovered(r, 5e-3);
}

TEST_CASE("identify drive: all nine free (N0 too) recovered within their intervals",
          "[identify][drive]") {
  // With both encoders measured and the torque known in N·m nothing scales away: N0 is
  // fixed by θ = θ_m − N0 θ_l (the flanks sit at fixed θ), J_m, c_m by the motor equation,
  // J_l/N0 and c_l/N0 by the load's. N0 has no equation-error estimate: its start is given
  // (+2 %; a gear ratio is usually known exactly).
  const ExperimentLog log = experiment(paper_pd_sine(10.0), acceptance_sensors(6), "seed6");
  IdentifyOptions o = auto_options(kAll8);
  FreeParameter n0;
  n0.index = plant_param_index("N0");
  n0.initial = 1.02 * PlantParams{}.N0;
  o.free.push_back(n0);
  const IdentifyResult r = identify({log}, o);
  REQUIRE(r.estimates.size() == 9);
  CHECK(r.estimates[8].initial_source == "given");
  check_recovered(r, 1e-2);
}

TEST_CASE("identify drive: one flank never engaged names only k_l, alpha_l", "[identify][drive]") {
  // The structurally unidentifiable combination of this model: a log that never leaves the
  // right flank shows nothing of the left one. The drive parameters stay identifiable.
  SimulationProblem pb = paper_pd_sine(4.0);
  pb.reference = Reference{};
  pb.reference.type = Reference::Type::pwl;
  for (double t = 0; t <= 4.0 + 1e-9; t += 1e-3) {
    pb.reference.pwl_t.push_back(t);
    pb.reference.pwl_r.push_back(1.0 * t + 0.05 * std::sin(2 * M_PI * 1.0 * t));
  }
  const ExperimentLog log = experiment(pb, acceptance_sensors(5), "ramp");
  IdentifyOptions o = auto_options(kAll8);
  // The left flank has no data at all: its start cannot come from the equation error.
  for (auto& f : o.free)
    if (f.index == plant_param_index("k_l") || f.index == plant_param_index("alpha_l"))
      f.initial = 2.0 * truth_of(plant_param_names()[f.index]);
  // Levenberg–Marquardt creeps along the null direction (247 iterations over 7 stages with
  // the default cap of 100 per stage); 15 per stage keep the test short, and the rank
  // verdict does not depend on where along that direction it stops.
  o.max_iterations = 15;
  const IdentifyResult r = identify({log}, o);
  INFO(r.message);
  CHECK(r.status == Status::not_identifiable);
  std::vector<std::string> named = r.not_identifiable;
  std::sort(named.begin(), named.end());
  CHECK(named == std::vector<std::string>{"alpha_l", "k_l"});
  for (const auto& e : r.estimates) {
    INFO(e.name << " = " << e.value << " ± " << e.std);
    if (e.name == "k_l" || e.name == "alpha_l") {
      CHECK(std::isnan(e.std));
    } else {
      CHECK(e.identifiable);
      CHECK(std::abs(e.value - truth_of(e.name)) < 4.0 * e.std);
    }
  }
}
