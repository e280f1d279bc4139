// A log that never closes the gap on one side cannot show that side's flank: the status
// is not_identifiable naming k_l and alpha_l, with no huge or NaN interval reported for
// the identifiable parameters.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "support/identify_cases.hpp"

using namespace gts;

namespace {
// r(t) = v t + A sin(2π f t) with v > A 2π f: the load never reverses, friction keeps the
// gear on the right flank (θ > α_r) after the start.
SimulationProblem right_flank_only(double t_final) {
  SimulationProblem pb = gts::test::paper_pd_sine(t_final);
  pb.reference = Reference{};
  pb.reference.type = Reference::Type::pwl;
  for (double t = 0; t <= t_final + 1e-9; t += 1e-3) {
    pb.reference.pwl_t.push_back(t);
    pb.reference.pwl_r.push_back(1.0 * t + 0.05 * std::sin(2 * M_PI * 1.0 * t));
  }
  return pb;
}
}  // namespace

TEST_CASE("identify: one flank never engaged → not_identifiable naming k_l, alpha_l",
          "[identify]") {
  const PlantParams truth;
  SimulationProblem pb = right_flank_only(10.0);
  const ExperimentLog log = gts::test::experiment(pb, gts::test::acceptance_sensors(5), "ramp");
  // The premise: after the first instants θ stays on the right flank.
  double theta_min_after = HUGE_VAL;
  for (size_t k = 500; k < log.size(); ++k)
    theta_min_after = std::min(theta_min_after, log.theta_m[k] - truth.N0 * log.theta_l[k]);
  REQUIRE(theta_min_after > truth.alpha_r);

  const IdentifyResult r = identify(
      {log},
      gts::test::free_options(truth, {"k_l", "k_r", "alpha_l", "alpha_r"}, {2.0, 0.5, 0.5, 2.0}));
  INFO(r.message);
  CHECK(r.status == Status::not_identifiable);
  auto named = [&](const std::string& n) {
    return std::find(r.not_identifiable.begin(), r.not_identifiable.end(), n) !=
           r.not_identifiable.end();
  };
  CHECK(named("k_l"));
  CHECK(named("alpha_l"));
  CHECK_FALSE(named("k_r"));
  CHECK_FALSE(named("alpha_r"));
  CHECK(r.message.find("k_l") != std::string::npos);
  for (const auto& e : r.estimates) {
    INFO(e.name << " = " << e.value << " ± " << e.std);
    if (e.name == "k_l" || e.name == "alpha_l") {
      CHECK_FALSE(e.identifiable);
      CHECK(std::isnan(e.std));  // reported as not identifiable, not as a huge interval
    } else {
      CHECK(e.identifiable);
      const double t = plant_param(truth, plant_param_index(e.name));
      CHECK(std::isfinite(e.std));
      CHECK(e.std < 0.05 * t);
      CHECK(std::abs(e.value - t) < 4.0 * e.std);
    }
  }
}
