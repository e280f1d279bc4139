// Plant parameters (validation) and the state equations (14).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>

#include "model/errors.hpp"
#include "model/plant.hpp"
#include "support/paper_cases.hpp"

using namespace gts;

TEST_CASE("State equations (14) satisfy the power balance of (1)", "[plant]") {
  // E = ½J_m ω_m² + ½J_l ω_l² + V(θ), V' = D: along (1),
  //   dE/dt = τ ω_m - c_m ω_m² - c_l ω_l²,
  // because J_l ω̇_l ω_l = N0 D ω_l - c_l ω_l² and J_m ω̇_m ω_m = (τ - D - c_m ω_m) ω_m, and
  // V' θ̇ = D (ω_m - N0 ω_l). Checks every N0 and sign in plant_rhs.
  std::mt19937 g(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const PlantParams& p : {test::paper_plant(), test::generic_plant()}) {
    for (const PlantModel& pm :
         {PlantModel{DeadzoneKind::hard, 0.0}, PlantModel{DeadzoneKind::smooth, 50.0}}) {
      for (int trial = 0; trial < 200; ++trial) {
        PlantState<double> x(2 * u(g), u(g), 0.0, 3 * u(g));
        x[2] = p.N0 * x[0] + 0.01 * u(g);
        const double tau = u(g);
        const PlantState<double> dx = plant_rhs(x, tau, p, pm);
        const double theta = x[2] - p.N0 * x[0];
        const double D = transmission_torque(theta, p, pm);
        const double dE = p.J_m * x[3] * dx[3] + p.J_l * x[1] * dx[1] + D * (dx[2] - p.N0 * dx[0]);
        const double expected = tau * x[3] - p.c_m * x[3] * x[3] - p.c_l * x[1] * x[1];
        CHECK(dx[0] == x[1]);
        CHECK(dx[2] == x[3]);
        CHECK(dE == Approx(expected).margin(1e-14));
      }
    }
  }
}

TEST_CASE("Smooth plant tends to the hard plant as rho grows (Theorem 1 through (14))", "[plant]") {
  const PlantParams p = test::paper_plant();
  const PlantState<double> x(1.0, 0.2, 5.0 + 0.0017, -0.3);
  const PlantState<double> hard = plant_rhs(x, 0.1, p, PlantModel{DeadzoneKind::hard, 0.0});
  for (double rho : {1e3, 1e5, 1e7}) {
    const PlantState<double> sm = plant_rhs(x, 0.1, p, PlantModel{DeadzoneKind::smooth, rho});
    // |Δẋ_2| = N0|η|/J_l < N0 ln2/(ρ J_l), |Δẋ_4| = |η|/J_m < ln2/(ρ J_m).
    CHECK(std::abs(sm[1] - hard[1]) < p.N0 * std::log(2.0) / (rho * p.J_l));
    CHECK(std::abs(sm[3] - hard[3]) < std::log(2.0) / (rho * p.J_m));
  }
}

TEST_CASE("validate() rejects non-physical parameters, naming field and value", "[plant][errors]") {
  struct Bad {
    const char* field;
    double value;
  };
  const Bad bad[] = {{"J_m", 0.0},
                     {"J_l", -1.0},
                     {"c_m", -0.1},
                     {"c_l", -1e-9},
                     {"N0", 0.0},
                     {"k_l", 0.0},
                     {"k_r", -2.0},
                     {"alpha_l", -1e-3},
                     {"alpha_r", -1e-6},
                     {"J_m", std::numeric_limits<double>::quiet_NaN()},
                     {"k_r", std::numeric_limits<double>::infinity()}};
  for (const Bad& b : bad) {
    PlantParams p = test::paper_plant();
    plant_param(p, plant_param_index(b.field)) = b.value;
    INFO(b.field << " = " << b.value);
    try {
      validate(p, "problem.yaml: plant");
      FAIL("accepted");
    } catch (const InputError& e) {
      const std::string msg = e.what();
      CHECK(msg.find(std::string("problem.yaml: plant.") + b.field) != std::string::npos);
    }
  }
  // Boundary values that are physical: zero friction, zero gap.
  PlantParams ok = test::paper_plant();
  ok.c_m = ok.c_l = 0.0;
  ok.alpha_l = ok.alpha_r = 0.0;
  CHECK_NOTHROW(validate(ok));
  CHECK(plant_param_index("alpha_r") == 8);
  CHECK(plant_param_index("nope") == -1);
  CHECK(plant_param_names()[4] == "N0");
}

TEST_CASE("Named parameter indices address the fields of their names", "[plant]") {
  PlantParams p;
  const std::pair<int, double PlantParams::*> fields[] = {
      {kJm, &PlantParams::J_m}, {kJl, &PlantParams::J_l},         {kCm, &PlantParams::c_m},
      {kCl, &PlantParams::c_l}, {kN0, &PlantParams::N0},          {kKl, &PlantParams::k_l},
      {kKr, &PlantParams::k_r}, {kAlphaL, &PlantParams::alpha_l}, {kAlphaR, &PlantParams::alpha_r}};
  const char* names[] = {"J_m", "J_l", "c_m", "c_l", "N0", "k_l", "k_r", "alpha_l", "alpha_r"};
  for (int k = 0; k < kNumPlantParams; ++k) {
    const auto [index, member] = fields[k];
    CHECK(index == k);
    CHECK(plant_param_names()[index] == names[k]);
    CHECK(plant_param_index(names[k]) == index);
    CHECK(&plant_param(p, index) == &(p.*member));
    // plant_param_must_be_positive agrees with validate(): a zero is rejected exactly when
    // the parameter must be > 0 (the other parameters may be 0).
    PlantParams q;
    plant_param(q, index) = 0.0;
    bool rejected = false;
    try {
      validate(q);
    } catch (const InputError&) {
      rejected = true;
    }
    CHECK(rejected == plant_param_must_be_positive(index));
  }
}
