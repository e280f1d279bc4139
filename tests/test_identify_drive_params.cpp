// Identification of the drive parameters J_m, J_l, c_m, c_l (and N0) besides the backlash
// (issue 5: "each of the nine plant parameters fixed or free, with an initial guess and
// bounds (sensible defaults, e.g. from an equation-error fit)").
#include <catch2/catch.hpp>
#include <cmath>

#include <Eigen/Dense>

#include "identify/equation_error.hpp"
#include "support/identify_cases.hpp"

using namespace gts;
using gts::test::acceptance_sensors;
using gts::test::clean_sensors;
using gts::test::experiment;
using gts::test::paper_pd_sine;

namespace {

const std::vector<std::string> kDrive = {"J_m", "J_l", "c_m", "c_l"};
const std::vector<std::string> kAll8 = {"J_m", "J_l", "c_m", "c_l", "k_l", "k_r", "alpha_l", "alpha_r"};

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

TEST_CASE("identify drive: explore equation error", "[identify][drive]") {
  for (int noisy = 0; noisy < 2; ++noisy) {
    const ExperimentLog log = noisy ? experiment(paper_pd_sine(20.0), acceptance_sensors(1), "n")
                                    : experiment(paper_pd_sine(20.0), clean_sensors(), "c");
    for (int set = 0; set < 2; ++set) {
      const auto& names = set ? kAll8 : kDrive;
      std::array<bool, kNumPlantParams> free{};
      for (const auto& n : names) free[plant_param_index(n)] = true;
      const IdentifyOptions o = auto_options(names);
      const EquationErrorFit ee = equation_error_fit({log}, o.plant, free);
      std::ostringstream os;
      os << "noisy " << noisy << " set " << set << " note " << ee.note;
      for (const auto& n : names)
        os << " " << n << " " << (plant_param(ee.plant, plant_param_index(n)) / truth_of(n) - 1);
      WARN(os.str());
    }
  }
}

TEST_CASE("identify drive: explore output error", "[identify][drive]") {
  const ExperimentLog log = experiment(paper_pd_sine(20.0), acceptance_sensors(1), "n");
  for (int set = 0; set < 3; ++set) {
    std::vector<std::string> names = set == 0 ? kDrive : kAll8;
    IdentifyOptions o = auto_options(names);
    if (set == 2) {
      FreeParameter f;
      f.index = plant_param_index("N0");
      f.initial = 5.1;
      o.free.push_back(f);
      names.push_back("N0");
    }
    const IdentifyResult r = identify({log}, o);
    std::ostringstream os;
    os << "set " << set << " status " << to_string(r.status) << " " << r.message << " it "
       << r.iterations << " t " << r.wall_time << " ee " << r.equation_error_note << "\n";
    for (const auto& e : r.estimates)
      os << "  " << e.name << " init " << e.initial / truth_of(e.name) - 1 << " rel "
         << e.value / truth_of(e.name) - 1 << " z " << (e.value - truth_of(e.name)) / e.std
         << " relstd " << e.std / truth_of(e.name) << " model " << e.std_model / e.std << "\n";
    WARN(os.str());
  }
}
#include "identify/signal_estimates.hpp"
TEST_CASE("identify drive: explore windows", "[identify][drive]") {
  const ExperimentLog log = experiment(paper_pd_sine(20.0), clean_sensors(), "c");
  const PlantParams p;
  for (int w : {2, 3, 5, 10, 20, 40, 80, 160}) {
    std::vector<double> wm, am, wl, al;
    local_derivatives(log.t, log.theta_m, w, &wm, &am);
    local_derivatives(log.t, log.theta_l, w, &wl, &al);
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    Eigen::Vector4d r = Eigen::Vector4d::Zero();
    double ss = 0, st = 0;
    for (size_t k = 10; k + 10 < log.size(); ++k) {
      Eigen::Vector4d phi(am[k], al[k] / p.N0, wm[k], wl[k] / p.N0);
      A += phi * phi.transpose();
      r += phi * log.tau[k];
      const double e = log.tau[k] - p.J_m * am[k] - p.c_m * wm[k] - (p.J_l * al[k] + p.c_l * wl[k]) / p.N0;
      ss += e * e;
      st += log.tau[k] * log.tau[k];
    }
    const Eigen::Vector4d c = A.ldlt().solve(r);
    Eigen::JacobiSVD<Eigen::Matrix4d> svd(A);
    WARN("w " << w << " resid@truth " << std::sqrt(ss / st) << " J_m " << c[0] / p.J_m - 1 << " J_l "
              << c[1] / p.J_l - 1 << " c_m " << c[2] / p.c_m - 1 << " c_l " << c[3] / p.c_l - 1
              << " cond " << std::sqrt(svd.singularValues()[0] / svd.singularValues()[3]));
  }
}
