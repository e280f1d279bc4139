// Design space of gts tune: the gains formed from the pole groups' polynomials must be
// those of pole placement (control/pole_placement.hpp) on the decoded poles — two
// independent constructions of the characteristic polynomial.
#include <catch2/catch.hpp>

#include "control/pole_placement.hpp"
#include "model/errors.hpp"
#include "tune/design_space.hpp"

using namespace gts;

namespace {
PoleGroup real_group(int m, double lo, double hi) {
  PoleGroup g;
  g.kind = PoleGroup::Kind::real;
  g.multiplicity = m;
  g.rate = {lo, hi};
  return g;
}
PoleGroup complex_group(double wlo, double whi, double zlo, double zhi) {
  PoleGroup g;
  g.kind = PoleGroup::Kind::complex;
  g.omega_n = {wlo, whi};
  g.zeta = {zlo, zhi};
  return g;
}
}  // namespace

TEST_CASE("design gains equal pole placement of the decoded poles", "[tune][design]") {
  const DesignSpace two_pairs({complex_group(0.5, 10, 0.2, 3), complex_group(0.5, 10, 0.2, 3)},
                              {-1, 4});
  const DesignSpace mixed({real_group(2, 0.5, 8), complex_group(1, 6, 0.3, 0.9)}, {0, 3});
  const DesignSpace repeated({real_group(4, 1, 5)}, {1.30103, 1.30103});  // ϱ fixed at 20
  struct Case {
    const DesignSpace* s;
    std::vector<double> values;
  };
  const std::vector<Case> cases = {
      {&two_pairs, {2.7, 0.45, 5.9, 0.2, 0.3}},             // two complex pairs
      {&two_pairs, {1.985, 1.0236, 4.3226, 0.48, 0.2967}},  // ζ > 1: a pair of real poles
      {&two_pairs, {3.0, 1.0, 3.0, 1.0, 1.0}},  // ζ = 1: repeated poles -3 (the paper's)
      {&mixed, {2.5, 3.3, 0.7, 2.0}},
      {&repeated, {3.0, 1.30103}},
  };
  for (const auto& c : cases) {
    const Design d = c.s->decode(c.values);
    REQUIRE(d.poles.size() == 4);
    const StateFeedbackGains g = place_poles(d.poles);
    for (int i = 0; i < 4; ++i) CHECK(d.k[i] == Approx(g.k[i]).epsilon(1e-10));
    CHECK(d.k_g == Approx(g.k_g).epsilon(1e-10));
    CHECK(d.rho == Approx(std::pow(10.0, c.values.back())).epsilon(1e-14));
  }
  // The paper's design: poles -3 ×4 give k = [81, 108, 54, 12] (Sec. IV).
  const Design paper = two_pairs.decode({3.0, 1.0, 3.0, 1.0, std::log10(20.0)});
  CHECK(paper.k[0] == Approx(81));
  CHECK(paper.k[1] == Approx(108));
  CHECK(paper.k[2] == Approx(54));
  CHECK(paper.k[3] == Approx(12));
}

TEST_CASE("design space: fixed variables, unit box round trip, bad input", "[tune][design]") {
  const DesignSpace s({real_group(2, 0.5, 8), complex_group(2, 2, 0.3, 0.9)}, {0, 3});
  REQUIRE(s.variables().size() == 4);
  CHECK(s.num_free() == 3);  // ω_n fixed at 2
  const std::vector<double> v = {1.5, 2.0, 0.6, 1.7};
  const std::vector<double> back = s.values_from_unit(s.unit_from_values(v));
  for (size_t i = 0; i < v.size(); ++i) CHECK(back[i] == Approx(v[i]).epsilon(1e-14));
  // Gains from the unit box agree with those from the values.
  Eigen::Vector4d k;
  double rho = 0;
  const std::vector<double> u = s.unit_from_values(v);
  s.gains<double>(u.data(), k, rho);
  const Design d = s.decode(v);
  for (int i = 0; i < 4; ++i) CHECK(k[i] == Approx(d.k[i]).epsilon(1e-14));
  CHECK(rho == Approx(std::pow(10.0, 1.7)));
  CHECK_THROWS_AS(DesignSpace({real_group(3, 1, 2)}, {0, 1}), InputError);   // 3 poles
  CHECK_THROWS_AS(DesignSpace({real_group(4, -1, 2)}, {0, 1}), InputError);  // a ≤ 0
  CHECK_THROWS_AS(DesignSpace({real_group(4, 2, 1)}, {0, 1}), InputError);   // lo > hi
  CHECK_THROWS_WITH(DesignSpace({complex_group(1, 2, 0.5, 0.6)}, {0, 1}, "tune.yaml: design"),
                    Catch::Contains("2 poles") && Catch::Contains("exactly 4"));
}
