#include "analysis/modelling_error.hpp"

#include <algorithm>
#include <cmath>

#include "control/fl_law.hpp"
#include "control/pole_placement.hpp"

namespace gts {

double sigma4_factor(double iota_value, const PlantParams& p) {
  return p.c_l * p.c_l / (p.J_l * p.J_l) - iota_value * (1.0 / p.J_m + p.N0 * p.N0 / p.J_l);
}

namespace {
// σ of (18) as derived and as printed, from η(θ) and ι(θ).
Eigen::Vector4d sigma_derived_of(double eta, double io, const PlantParams& p) {
  const double e2 = p.N0 * eta / p.J_l;
  return {0.0, e2, -p.c_l * e2 / p.J_l, e2 * sigma4_factor(io, p)};
}
Eigen::Vector4d sigma_paper_of(double eta, double io, const PlantParams& p) {
  const double e2 = p.N0 * eta / p.J_l;
  return {0.0, e2, -p.c_l * p.N0 * eta / (p.J_l * p.J_l),
          -p.N0 * io * eta / (p.J_l * p.J_m) +
              (p.c_l * p.c_l / (p.J_l * p.J_l) - p.N0 * io / p.J_l) * e2};
}
}  // namespace

Eigen::Vector4d sigma_derived(double theta, const PlantParams& p, double rho) {
  return sigma_derived_of(softening_error_stable(theta, p, rho), iota(theta, p, rho), p);
}

Eigen::Vector4d sigma_paper(double theta, const PlantParams& p, double rho) {
  return sigma_paper_of(softening_error_stable(theta, p, rho), iota(theta, p, rho), p);
}

Eigen::Matrix4d fl_jacobian(const PlantState<double>& x, const PlantParams& p, double rho) {
  const double th = x[2] - p.N0 * x[0];
  const double thd = x[3] - p.N0 * x[1];
  const double io = iota(th, p, rho), la = lambda(th, p, rho);
  Eigen::Matrix4d J = Eigen::Matrix4d::Zero();
  J(0, 0) = 1.0;
  J(1, 1) = 1.0;
  // z3 = (N0 T_s(θ) - c_l x2)/J_l
  J(2, 0) = -p.N0 * p.N0 * io / p.J_l;
  J(2, 1) = -p.c_l / p.J_l;
  J(2, 2) = p.N0 * io / p.J_l;
  // z4 = (N0 ι(θ) θ̇ - c_l z3)/J_l
  J(3, 0) = (-p.N0 * p.N0 * la * thd - p.c_l * J(2, 0)) / p.J_l;
  J(3, 1) = (-p.N0 * p.N0 * io - p.c_l * J(2, 1)) / p.J_l;
  J(3, 2) = (p.N0 * la * thd - p.c_l * J(2, 2)) / p.J_l;
  J(3, 3) = p.N0 * io / p.J_l;
  return J;
}

Eigen::Vector4d linearisation_residual(const PlantState<double>& x, double tau, double u,
                                       const PlantParams& p, double rho, const PlantModel& model) {
  const FlCoordinates<double> c = fl_coordinates(x, p, rho);
  const PlantState<double> xd = plant_rhs(x, tau, p, model);
  const Eigen::Vector4d zd = fl_jacobian(x, p, rho) * xd;
  return zd - chain_A() * c.z - chain_b() * u;
}

SigmaSup sigma_sup(const PlantParams& p, double rho, const SofteningErrorSup& eta,
                   const ThetaGridOptions& grid_opt) {
  SigmaSup s;
  // σ2 and σ3 are constant multiples of η: their sups follow from sup|η| exactly.
  s.entry[0] = 0.0;
  s.entry[1] = p.N0 * eta.sup_abs / p.J_l;
  s.entry[2] = p.c_l * p.N0 * eta.sup_abs / (p.J_l * p.J_l);
  s.theta_at[1] = s.theta_at[2] = eta.theta_sup_abs;
  // σ4 = (N0 η/J_l) g(ι(θ)) and ‖σ‖: 1-D global search over the three pieces.
  const ThetaGrid g = theta_grid(p, rho, grid_opt);
  const ThetaExtremum e4 =
      max_abs_on_grid([&](double th) { return sigma_derived(th, p, rho)[3]; }, g);
  s.entry[3] = std::abs(e4.value);
  s.theta_at[3] = e4.theta;
  const ThetaExtremum en =
      max_abs_on_grid([&](double th) { return sigma_derived(th, p, rho).norm(); }, g);
  s.norm = std::abs(en.value);
  s.theta_norm = en.theta;
  return s;
}

Lemma1Bound lemma1_bound(const PlantParams& p, double rho, const SofteningErrorSup& eta,
                         const IotaRange& io, const SigmaSup& sig) {
  Lemma1Bound b;
  const double km = std::min(p.k_l, p.k_r), kM = std::max(p.k_l, p.k_r);
  const double w = p.alpha_l + p.alpha_r;
  const double c2 = p.c_l * p.c_l / (p.J_l * p.J_l);
  const double f = kM / p.J_m + p.N0 * kM / p.J_l - p.c_l * p.c_l / p.J_l;
  b.sigma_star_paper = p.N0 / p.J_l * std::sqrt(1.0 + c2 + f * f) *
                       (std::log1p(std::exp(-rho * km * w)) - std::log(2.0));
  b.bound_paper = b.sigma_star_paper / rho;
  b.g_max = std::max(std::abs(sigma4_factor(io.inf, p)), std::abs(sigma4_factor(io.sup, p)));
  b.bound_corrected = p.N0 * eta.sup_abs / p.J_l * std::sqrt(1.0 + c2 + b.g_max * b.g_max);
  b.sup_norm_exact = sig.norm;
  return b;
}

SigmaAlongTrajectory sigma_along_trajectory(const SimulationProblem& pb, const Trajectory& tr) {
  SigmaAlongTrajectory s;
  const PlantParams& p = pb.plant;
  const double rho = pb.controller.rho;
  const Eigen::Vector4d k = pb.controller.gains.k;
  const double kg = pb.controller.gains.k_g;
  const PlantModel hard{DeadzoneKind::hard, rho};
  s.theta_min = std::numeric_limits<double>::infinity();
  s.theta_max = -std::numeric_limits<double>::infinity();
  const double iota_floor = pb.controller.iota_min * std::min(p.k_l, p.k_r);
  for (size_t i = 0; i < tr.t.size(); ++i) {
    const PlantState<double> x = tr.x[i].head<4>();
    const FlCoordinates<double> c = fl_coordinates(x, p, rho);
    // Where the law is singular the recorded τ is not the law's (it is 0): skip.
    if (!(c.iota > iota_floor)) continue;
    const double u = -k.dot(c.z) + kg * tr.ref[i];
    // linearisation_residual(x, τ, u) and σ of (18) both ways, each ingredient computed
    // once per sample (they were twice: half of gts verify's scenario time).
    const PlantState<double> xd = plant_rhs(x, tr.tau[i], p, hard);
    const Eigen::Vector4d zd = fl_jacobian(x, p, rho) * xd;
    const Eigen::Vector4d sm = zd - chain_A() * c.z - chain_b() * u;
    const double th = x[2] - p.N0 * x[0];
    s.theta_min = std::min(s.theta_min, th);
    s.theta_max = std::max(s.theta_max, th);
    const double eta = softening_error_stable(th, p, rho), io = iota(th, p, rho);
    const Eigen::Vector4d sd = sigma_derived_of(eta, io, p);
    s.zdot_scale = std::max(s.zdot_scale, zd.cwiseAbs().maxCoeff());
    s.sigma_scale = std::max(s.sigma_scale, sd.cwiseAbs().maxCoeff());
    for (int j = 0; j < 4; ++j) s.sup_abs[j] = std::max(s.sup_abs[j], std::abs(sm[j]));
    s.sup_norm = std::max(s.sup_norm, sm.norm());
    s.mismatch_derived = std::max(s.mismatch_derived, (sm - sd).cwiseAbs().maxCoeff());
    s.mismatch_paper =
        std::max(s.mismatch_paper, (sm - sigma_paper_of(eta, io, p)).cwiseAbs().maxCoeff());
    ++s.samples;
  }
  return s;
}

}  // namespace gts
