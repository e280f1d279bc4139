#pragma once
// Theorem 4 (22): bounds on the output of the FL closed loop (24)
//   ż = A_c z + b k_g r + σ(t),  y = cᵀz,  z(0) = z0 = (15)(x0),
// evaluated as printed and in a corrected, rigorous form. The library entry point for
// `gts verify` and for `gts tune` (one call per design): evaluate_bound().
//
// Corrected statement (what is proved here). Split y = y_lin + y_σ with y_lin the response
// of the linear loop from z0 to r (y_lin = y_r + y_free, y_r = cᵀ(sI-A_c)⁻¹ b k_g r,
// y_free = cᵀ e^{A_c t} z0) and y_σ = Σ_i h_i * σ_i, h_i the impulse response of
// H_i = [cᵀ(sI-A_c)⁻¹]_i. By Young's inequality for each entry and σ_1 ≡ 0,
//   |y(t) - y_lin(t)| ≤ Σ_{i=2..4} ‖H_i‖₁ sup_θ|σ_i(θ)|                     (deviation_bound)
//   |y(t)| ≤ ‖H_b‖₁ |k_g| ‖r‖∞ + sup_t |cᵀ e^{A_c t} z0| + deviation_bound  (output_bound)
// for every t ≥ 0, with σ_i(θ) the toolkit's derived σ (modelling_error.hpp), sup over all
// θ ∈ ℝ: so the bounds hold for every trajectory, whatever θ it visits. They assume the
// derived law in continuous time without torque limit (otherwise not applicable), and
// ι > 0 along the trajectory (always true mathematically; numerically the law is
// singular where ι < iota_min·k_m, flagged by law_may_be_singular). Since every σ_i is a
// fixed multiple of η or of η·g(ι) and sup|η| < ln2/ϱ, deviation_bound = O(1/ϱ).
//
// As printed, (22) reads ‖y‖∞ ≤ ‖cᵀ(sI - A_c) b‖₁ ‖k_g r‖∞ + (1/ϱ)‖cᵀ(sI - A_c)‖₁ σ* + ρ_in,
// ρ_in = ‖s cᵀ(sI-A_c)⁻¹ b‖₁ z0. It is evaluated with the minimal readings that make it a
// number: (sI - A_c)⁻¹ for (sI - A_c); ‖cᵀ(sI-A_c)⁻¹‖₁ = Σ_i ‖H_i‖₁; z0 → ‖z0‖∞; σ* of
// Lemma 1 as printed (negative), and also with |σ*| (bound_22_abs_sigma).
#include <Eigen/Core>
#include <array>
#include <string>

#include "analysis/iota_range.hpp"
#include "analysis/l1_norm.hpp"
#include "analysis/modelling_error.hpp"
#include "analysis/softening_error_sup.hpp"
#include "control/controller.hpp"
#include "model/plant.hpp"
#include "sim/reference.hpp"

namespace gts {

struct Theorem4Options {
  L1Options l1;           // accuracy of the L1 norms and of sup|y_free|
  ThetaGridOptions grid;  // the θ searches (sup|η|, ι range, sup|σ_i|)
  double safety = 1e-9;   // relative inflation of the computed sups (search accuracy) [-]
};

// Ingredients that depend on the plant and ϱ only (cache them across pole sets).
struct SofteningIngredients {
  double rho = 0.0;
  SofteningErrorSup eta;
  IotaRange iota;
  SigmaSup sigma;
  Lemma1Bound lemma1;
  PaperBound8 bound8;
};
SofteningIngredients softening_ingredients(const PlantParams& p, double rho,
                                           const ThetaGridOptions& grid = {});

// Ingredients that depend on the gains only: L1 norms of H_b, s·H_b and each H_i.
struct ClosedLoopNorms {
  Status status = Status::ok;
  std::string message;
  Eigen::Vector4d k = Eigen::Vector4d::Zero();
  L1Result Hb, sHb;
  std::array<L1Result, 4> H;
};
ClosedLoopNorms closed_loop_norms(const Eigen::Vector4d& k, const L1Options& o = {});

struct Theorem4Bound {
  Status status = Status::ok;  // ok, or the failure of an L1 computation
  std::string message;
  bool applicable = true;  // derived FL law, continuous time, no torque limit
  std::string not_applicable_reason;
  bool law_may_be_singular = false;  // inf ι < iota_min·k_m: the law is singular somewhere

  // Design.
  double rho = 0.0;
  Eigen::Vector4d k = Eigen::Vector4d::Zero();
  double k_g = 0.0;
  double r_inf_norm = 0.0;  // ‖r‖∞                                             [rad]
  Eigen::Vector4d z0 = Eigen::Vector4d::Zero();  // (15) at x0

  // Ingredients.
  double sup_eta = 0.0;  // sup_θ |η|                                        [N·m]
  double iota_inf = 0.0, iota_sup = 0.0;  //                               [N·m/rad]
  std::array<double, 4> sigma_sup{};      // sup_θ |σ_i(θ)| (σ_1 = 0)
  double sigma_norm_sup = 0.0;            // sup_θ ‖σ(θ)‖
  double l1_Hb = 0.0;   // ‖cᵀ(sI-A_c)⁻¹ b‖₁ (rigorous upper value)         [s⁴]
  double l1_sHb = 0.0;  // ‖s cᵀ(sI-A_c)⁻¹ b‖₁
  std::array<double, 4> l1_H{};    // ‖[cᵀ(sI-A_c)⁻¹]_i‖₁
  double free_response_sup = 0.0;  // sup_t |cᵀ e^{A_c t} z0|                       [rad]

  // Corrected bounds (rigorous).
  double forced_bound = 0.0;  // ‖H_b‖₁ |k_g| ‖r‖∞                                [rad]
  double deviation_bound = 0.0;  // sup_t |y - y_lin| ≤ Σ ‖H_i‖₁ sup|σ_i|            [rad]
  double output_bound = 0.0;     // sup_t |y| ≤ forced + free + deviation            [rad]

  // As printed.
  double paper_sigma_star = 0.0;          // σ* of Lemma 1 (negative as printed)
  double paper_rho_in = 0.0;              // ‖s H_b‖₁ ‖z0‖∞
  double paper_bound_22 = 0.0;            // (22) with σ* as printed                     [rad]
  double paper_bound_22_abs_sigma = 0.0;  // (22) with |σ*|                          [rad]
};

// Combine cached ingredients (no validation; evaluate_bound validates).
Theorem4Bound combine_bound(const PlantParams& p, const ControllerSpec& spec,
                            const SofteningIngredients& soft, const ClosedLoopNorms& norms,
                            const PlantState<double>& x0, double r_inf_norm,
                            const Theorem4Options& o = {});

// ‖r‖∞ of a reference over [0, t_final] (step: max(|initial|, |value|); square and sine:
// |offset| + |amplitude|; ramp: max(|offset|, |offset + slope·(t_final − time)|); pwl: max|r_i|).
double reference_sup_norm(const Reference& r, double t_final);

// The bound of one design: plant, controller (type fl with rho and gains), initial state and
// ‖r‖∞. Throws InputError for non-physical plants, ϱ ≤ 0, non-finite x0 or ‖r‖∞ < 0; a
// design the theorem does not cover is returned with applicable = false (and numbers).
Theorem4Bound evaluate_bound(const PlantParams& p, const ControllerSpec& spec,
                             const PlantState<double>& x0, double r_inf_norm,
                             const Theorem4Options& o = {});

}  // namespace gts
