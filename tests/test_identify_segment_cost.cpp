// ContinuedSegmentCost (identify/segment_cost_function.hpp): Jets over x_s and θ only, the
// continuity rows' derivative in x_{s+1} written out. Its residuals and Jacobians must be the
// numbers of ceres::AutoDiffCostFunction<SegmentCost> (Jets over all three blocks) — on the
// smooth model with and without a robust loss, and on the event-located hard model.
#include <catch2/catch.hpp>
#include <cmath>

#include "identify/segment_cost_function.hpp"
#include "support/identify_cases.hpp"

using namespace gts;

TEST_CASE("ContinuedSegmentCost: the residuals and Jacobians of SegmentCost's autodiff",
          "[identify]") {
  const ExperimentLog log =
      gts::test::experiment(gts::test::paper_pd_sine(2.0), gts::test::acceptance_sensors(3), "a");
  const PlantParams truth;
  SegmentContext ctx;
  ctx.fixed = truth;
  ctx.slot.fill(-1);
  const char* names[] = {"k_l", "k_r", "alpha_l", "alpha_r"};
  for (int i = 0; i < 4; ++i) ctx.slot[size_t(plant_param_index(names[i]))] = i;
  ctx.hold = InputHold::linear;
  const std::vector<double> theta = {0.21, 0.29, 0.0021, 0.0009};
  struct Variant {
    const char* what;
    bool events;
    LossType loss;
  };
  for (const Variant& v :
       {Variant{"smooth", false, LossType::none}, Variant{"smooth + Huber", false, LossType::huber},
        Variant{"hard, events", true, LossType::none}}) {
    INFO(v.what);
    ctx.model = PlantModel{DeadzoneKind::smooth, 2e3};
    ctx.events = v.events;
    ctx.loss = v.loss;
    ctx.loss_scale = 0.5;               // the Huber corner inside the data
    for (int first : {0, 400, 1150}) {  // at rest, through the gap, on a flank
      INFO("first " << first);
      SegmentSpec s;
      s.log = &log;
      s.first = first;
      s.count = 45;
      s.has_next = true;
      s.n_sub = 2;
      s.w_theta_m = 1 / 3e-5;
      s.w_theta_l = 1 / 1.2e-5;
      s.W << 2.0, 0.1, 0.0, 0.3, 0.1, 5.0, 0.2, 0.0, 0.0, 0.2, 3.0, 0.1, 0.3, 0.0, 0.1, 4.0;
      double x0[4], xn[4];
      for (int q = 0; q < 4; ++q) {
        x0[q] = (q % 2 ? 0.01 : 0.001) * (q + 1) + (q == 2 ? 5 * log.theta_l[size_t(first)] : 0);
        xn[q] = x0[q] + 1e-4 * (q + 1);
      }
      x0[0] = log.theta_l[size_t(first)];
      x0[2] = log.theta_m[size_t(first)];
      const double* params[3] = {x0, xn, theta.data()};
      const size_t n = static_cast<size_t>(s.num_residuals());
      ceres::AutoDiffCostFunction<SegmentCost, ceres::DYNAMIC, 4, 4, 4> reference(
          new SegmentCost{&ctx, s}, int(n));
      ContinuedSegmentCost<4> cost(&ctx, s);
      REQUIRE(cost.num_residuals() == int(n));
      REQUIRE(cost.parameter_block_sizes() == std::vector<int32_t>{4, 4, 4});
      std::vector<double> r1(n), r2(n);
      std::vector<double> a0(4 * n), a1(4 * n), a2(4 * n), b0(4 * n), b1(4 * n), b2(4 * n);
      double* ja[3] = {a0.data(), a1.data(), a2.data()};
      double* jb[3] = {b0.data(), b1.data(), b2.data()};
      REQUIRE(reference.Evaluate(params, r1.data(), ja));
      REQUIRE(cost.Evaluate(params, r2.data(), jb));
      double scale = 0;
      for (double x : a2) scale = std::max(scale, std::abs(x));
      REQUIRE(scale > 0);
      for (size_t i = 0; i < n; ++i) CHECK(r2[i] == Approx(r1[i]).margin(1e-12));
      for (size_t i = 0; i < a0.size(); ++i) {
        CHECK(b0[i] == Approx(a0[i]).margin(1e-12 * scale));
        CHECK(b1[i] == Approx(a1[i]).margin(1e-12 * scale));
        CHECK(b2[i] == Approx(a2[i]).margin(1e-12 * scale));
      }
      // Residuals alone, and a constant block (no Jacobian asked for it).
      std::vector<double> r3(n);
      REQUIRE(cost.Evaluate(params, r3.data(), nullptr));
      CHECK(r3 == r2);
      double* partial[3] = {nullptr, b1.data(), nullptr};
      REQUIRE(cost.Evaluate(params, r3.data(), partial));
      CHECK(r3 == r2);
    }
  }
}
