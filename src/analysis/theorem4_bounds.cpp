#include "analysis/theorem4_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "control/fl_law.hpp"
#include "control/pole_placement.hpp"
#include "model/errors.hpp"

namespace gts {

SofteningIngredients softening_ingredients(const PlantParams& p, double rho,
                                           const ThetaGridOptions& grid) {
  SofteningIngredients s;
  s.rho = rho;
  s.eta = softening_error_sup(p, rho, grid);
  s.iota = iota_range(p, rho, grid);
  s.sigma = sigma_sup(p, rho, s.eta, grid);
  s.lemma1 = lemma1_bound(p, rho, s.eta, s.iota, s.sigma);
  s.bound8 = paper_bound_8(p, rho);
  return s;
}

ClosedLoopNorms closed_loop_norms(const Eigen::Vector4d& k, const L1Options& o) {
  ClosedLoopNorms n;
  n.k = k;
  const Eigen::MatrixXd Ac = closed_loop_matrix(k);
  const Eigen::VectorXd b = chain_b(), c = chain_c();
  n.Hb = l1_norm_impulse(Ac, b, c, o);
  n.sHb = l1_norm_impulse(Ac, b, Ac.transpose() * c, o);
  for (int i = 0; i < 4; ++i) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(4);
    e[i] = 1.0;
    n.H[i] = l1_norm_impulse(Ac, e, c, o);
  }
  auto take = [&](const L1Result& r, const char* what) {
    if (n.status == Status::ok && r.status != Status::ok) {
      n.status = r.status;
      n.message = std::string(what) + ": " + r.message;
    }
  };
  take(n.Hb, "L1 norm of cᵀ(sI-A_c)⁻¹b");
  take(n.sHb, "L1 norm of s cᵀ(sI-A_c)⁻¹b");
  for (int i = 0; i < 4; ++i) take(n.H[i], "L1 norm of [cᵀ(sI-A_c)⁻¹]_i");
  return n;
}

Theorem4Bound combine_bound(const PlantParams& p, const ControllerSpec& spec,
                            const SofteningIngredients& soft, const ClosedLoopNorms& norms,
                            const PlantState<double>& x0, double r_inf_norm,
                            const Theorem4Options& o) {
  Theorem4Bound b;
  b.rho = spec.rho;
  b.k = spec.gains.k;
  b.k_g = spec.gains.k_g;
  b.r_inf_norm = r_inf_norm;
  b.status = norms.status;
  b.message = norms.message;
  if (spec.type != ControllerType::fl) {
    b.applicable = false;
    b.not_applicable_reason = std::string("controller type ") + to_string(spec.type) +
                              ": Theorem 4 covers the feedback-linearising law (type fl)";
  } else if (std::isfinite(spec.torque_limit)) {
    b.applicable = false;
    b.not_applicable_reason = "torque limit: a saturated law does not give ż = A z + b u + σ";
  } else if (spec.sample_time > 0) {
    b.applicable = false;
    b.not_applicable_reason = "sampled-data (ZOH) law: (18) holds only in continuous time";
  }
  const double kmin = std::min(p.k_l, p.k_r);
  b.law_may_be_singular = !(soft.iota.inf > spec.iota_min * kmin);

  const double inflate = 1.0 + o.safety;
  b.sup_eta = soft.eta.sup_abs * inflate + soft.eta.tail_bound;
  b.iota_inf = soft.iota.inf;
  b.iota_sup = soft.iota.sup;
  // σ_i ∝ η (or η·g with |g| ≤ G): the tail beyond the search adds at most factor·tail.
  const double tail_e2 = p.N0 * soft.eta.tail_bound / p.J_l;
  const double factors[4] = {0.0, 1.0, p.c_l / p.J_l, soft.lemma1.g_max};
  for (int i = 0; i < 4; ++i) b.sigma_sup[i] = soft.sigma.entry[i] * inflate + factors[i] * tail_e2;
  b.sigma_norm_sup = soft.sigma.norm * inflate;

  b.l1_Hb = norms.Hb.upper();
  b.l1_sHb = norms.sHb.upper();
  for (int i = 0; i < 4; ++i) b.l1_H[i] = norms.H[i].upper();

  b.z0 = fl_coordinates(x0, p, spec.rho).z;
  const Eigen::MatrixXd Ac = closed_loop_matrix(spec.gains.k);
  const SupResult fr =
      sup_abs_response(Ac, Eigen::VectorXd(b.z0), Eigen::VectorXd(chain_c()), o.l1);
  if (b.status == Status::ok && fr.status != Status::ok) {
    b.status = fr.status;
    b.message = "free response: " + fr.message;
  }
  b.free_response_sup = fr.upper() * inflate;

  b.forced_bound = b.l1_Hb * std::abs(b.k_g) * r_inf_norm;
  b.deviation_bound = 0.0;
  for (int i = 1; i < 4; ++i) b.deviation_bound += b.l1_H[i] * b.sigma_sup[i];
  b.output_bound = b.forced_bound + b.free_response_sup + b.deviation_bound;

  b.paper_sigma_star = soft.lemma1.sigma_star_paper;
  b.paper_rho_in = b.l1_sHb * b.z0.cwiseAbs().maxCoeff();
  const double sum_H = b.l1_H[0] + b.l1_H[1] + b.l1_H[2] + b.l1_H[3];
  b.paper_bound_22 = b.forced_bound + sum_H * b.paper_sigma_star / spec.rho + b.paper_rho_in;
  b.paper_bound_22_abs_sigma =
      b.forced_bound + sum_H * std::abs(b.paper_sigma_star) / spec.rho + b.paper_rho_in;
  return b;
}

double reference_sup_norm(const Reference& r, double t_final) {
  switch (r.type) {
    case Reference::Type::step:
      return r.time > 0 ? std::max(std::abs(r.initial), std::abs(r.value)) : std::abs(r.value);
    case Reference::Type::square:
    case Reference::Type::sine:
      return std::abs(r.offset) + std::abs(r.amplitude);
    case Reference::Type::ramp:
      return std::max(std::abs(r.offset),
                      std::abs(r.offset + r.slope * std::max(0.0, t_final - r.time)));
    case Reference::Type::pwl: {
      double m = 0.0;
      for (double v : r.pwl_r) m = std::max(m, std::abs(v));
      return m;
    }
  }
  return 0.0;
}

Theorem4Bound evaluate_bound(const PlantParams& p, const ControllerSpec& spec,
                             const PlantState<double>& x0, double r_inf_norm,
                             const Theorem4Options& o) {
  validate(p, "plant");
  if (!(spec.rho > 0) || !std::isfinite(spec.rho)) {
    std::ostringstream os;
    os.precision(17);
    os << "controller.rho = " << spec.rho << ": soft degree must be finite and > 0";
    throw InputError(os.str());
  }
  if (!x0.allFinite()) throw InputError("initial_state: must be finite");
  if (!(r_inf_norm >= 0) || !std::isfinite(r_inf_norm)) {
    std::ostringstream os;
    os << "reference: ‖r‖∞ = " << r_inf_norm << " must be finite and ≥ 0";
    throw InputError(os.str());
  }
  const SofteningIngredients soft = softening_ingredients(p, spec.rho, o.grid);
  const ClosedLoopNorms norms = closed_loop_norms(spec.gains.k, o.l1);
  return combine_bound(p, spec, soft, norms, x0, r_inf_norm, o);
}

}  // namespace gts
