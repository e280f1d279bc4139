// The smooth program's settling rows (tune/smooth_nlp.hpp) bound |y(t_i) - r| at the samples
// by band × (1 - solver.band_margin): against the same program without the margin, exactly
// the rows of the samples t_i ≥ T_s change, each as ((y - r)/(band (1 - m)))² - 1 =
// (g₀ + 1)/(1 - m)² - 1, and nothing else does.
#include <catch2/catch.hpp>
#include <vector>

#include "support/tune_paper_like.hpp"
#include "tune/evaluate.hpp"
#include "tune/smooth_nlp.hpp"

using namespace gts;

TEST_CASE("settling rows use band x (1 - band_margin), the other rows do not move",
          "[tune][smooth]") {
  TuneProblem p0 = test::paper_like();
  p0.solver.smooth.band_margin = 0.0;
  TuneProblem p1 = p0;
  const double m = 0.01;
  p1.solver.smooth.band_margin = m;
  const SmoothNlp nlp0(p0, objective_references(p0)), nlp1(p1, objective_references(p1));
  REQUIRE(nlp0.m() == nlp1.m());
  std::vector<double> x;
  REQUIRE(nlp0.start_point({0.26, 0.29, 0.27, 0.28, 0.46}, x));
  std::vector<double> g0(size_t(nlp0.m())), g1(size_t(nlp1.m()));
  double f0 = 0, f1 = 0;
  REQUIRE(nlp0.eval(x.data(), f0, g0.data()));
  REQUIRE(nlp1.eval(x.data(), f1, g1.data()));
  CHECK(f0 == f1);
  int changed = 0;
  for (size_t i = 0; i < g0.size(); ++i) {
    if (g0[i] == g1[i]) continue;
    ++changed;
    INFO("row " << i);
    CHECK(g1[i] == Approx((g0[i] + 1.0) / ((1 - m) * (1 - m)) - 1.0).epsilon(1e-12).margin(1e-14));
  }
  // Samples every sample_dt = 20 ms over 10 s; the settling limit is 4 s: t_i = 4.00 … 10.00.
  REQUIRE(p0.solver.smooth.sample_dt == Approx(0.02));
  CHECK(changed == 301);
}
