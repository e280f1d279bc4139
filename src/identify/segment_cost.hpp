#pragma once
// Residuals of one multiple-shooting segment, templated on the scalar (double or
// ceres::Jet; used with ceres::AutoDiffCostFunction in multiple_shooting.cpp).
//
// A log is cut into segments of consecutive samples first … first+count−1. The segment's
// parameter blocks are its initial state x_s = [θ_l, ω_l, θ_m, ω_m](t_first), the next
// segment's initial state x_{s+1} (when there is one) and the free plant parameters.
// From x_s the open-loop plant (14) is integrated sample to sample under the logged torque
// (open_loop.hpp); the residuals are
//   measurements, each sample k:  w_m (θ_m(t_k) − θ_m,k),  w_l (θ_l(t_k) + δ − θ_l,k)
//                                 [w_ωm (ω_m − ω_m,k), w_ωl (ω_l − ω_l,k) if logged]
//   continuity (when has_next):   W (x_{s+1} − x(t_{first+count}))
// (δ = plant.delta: the load encoder's offset, output equation of issue 16; the logged torque
// u drives the model as K_t·u + tau_bias, open_loop.hpp), with w = 1/σ of the channel and W a
// square root of Q⁻¹ (WᵀW = Q⁻¹), Q the covariance of the segment-end state error that the logged
// torque's noise produces over the segment (plus a floor). An optional robust loss acts per
// measurement residual r (in noise std units) through the square-root transform r̃ =
// sign(r)·sqrt(2ϕ(r)), so that Σ r̃² = Σ 2ϕ(r):
//   Huber(c):  ϕ = r²/2 (|r| ≤ c),  c|r| − c²/2 (else);   Cauchy(c): ϕ = (c²/2) ln(1 + r²/c²).
#include <Eigen/Core>
#include <array>
#include <cmath>

#include "identify/experiment.hpp"
#include "identify/identify_options.hpp"
#include "identify/open_loop.hpp"
#include "model/plant.hpp"
#include "model/scalar.hpp"

namespace gts {

// Shared by every segment of one fit.
struct SegmentContext {
  PlantParams fixed;                           // values of the fixed parameters
  std::array<int, kNumAllPlantParams> slot{};  // position in the free vector, or −1
  PlantModel model;                            // smooth T_s (3) with ϱ, or hard (2)
  // Hard model (2) integrated by the event-located, mode-locked RK4 (sim/rk4_events.hpp):
  // differentiable in the parameters and states (model.kind is then ignored).
  bool events = false;
  InputHold hold = InputHold::zoh;
  LossType loss = LossType::none;
  double loss_scale = 3.0;
};

struct SegmentSpec {
  const ExperimentLog* log = nullptr;
  int first = 0;          // first sample
  int count = 0;          // samples measured by this segment
  bool has_next = false;  // continuity residuals against the next segment's state
  int n_sub = 1;          // RK4 sub-steps per log interval
  double w_theta_m = 0, w_theta_l = 0, w_omega_m = 0, w_omega_l = 0;  // 1/σ (0: unused)
  Eigen::Matrix4d W = Eigen::Matrix4d::Identity();                    // continuity weight

  int channels() const {
    return (w_theta_m > 0) + (w_theta_l > 0) + (w_omega_m > 0) + (w_omega_l > 0);
  }
  int num_residuals() const { return count * channels() + (has_next ? 4 : 0); }
};

template <class T>
T& plant_param_ref(PlantParamsT<T>& p, int i) {
  switch (i) {
    case 0:
      return p.J_m;
    case 1:
      return p.J_l;
    case 2:
      return p.c_m;
    case 3:
      return p.c_l;
    case 4:
      return p.N0;
    case 5:
      return p.k_l;
    case 6:
      return p.k_r;
    case 7:
      return p.alpha_l;
    case 8:
      return p.alpha_r;
    case 9:
      return p.T_cm;
    case 10:
      return p.T_cl;
    case 11:
      return p.coulomb_speed;
    case 12:
      return p.delta;
    case 13:
      return p.K_t;
    default:
      return p.tau_bias;
  }
}

// The plant with the free parameters taken from `theta`.
template <class T>
PlantParamsT<T> assemble_params(const SegmentContext& c, const T* theta) {
  PlantParamsT<T> p = c.fixed.template cast<T>();
  for (int i = 0; i < kNumAllPlantParams; ++i)
    if (c.slot[i] >= 0) plant_param_ref(p, i) = theta[c.slot[i]];
  return p;
}

template <class T>
T robustify(const T& r, LossType loss, double c) {
  using std::log;
  using std::sqrt;
  if (loss == LossType::none) return r;
  const bool neg = r < T(0.0);
  const T a = neg ? -r : r;
  if (loss == LossType::huber) {
    if (a <= T(c)) return r;
    const T v = sqrt(T(2.0 * c) * a - T(c * c));
    return neg ? -v : v;
  }
  if (a < T(1e-8 * c)) return r;  // ϕ ≈ r²/2: the transform is the identity to O(r³)
  const T v = T(c) * sqrt(log(T(1.0) + (a * a) / T(c * c)));
  return neg ? -v : v;
}

// Residuals of segment `s` (see the header comment). `x_next` may be null when
// !s.has_next. `robust` = false skips the loss transform. When `outputs` is not null it
// receives the model's [θ_l, ω_l, θ_m, ω_m] at each of the segment's samples (4·count
// values), and `x_end` the state at t_{first+count} (when has_next). Returns false when the
// state became non-finite.
template <class T>
bool segment_residuals(const SegmentContext& c, const SegmentSpec& s, const T* x0, const T* x_next,
                       const T* theta, T* res, bool robust = true, T* outputs = nullptr,
                       T* x_end = nullptr) {
  const ExperimentLog& L = *s.log;
  const PlantParamsT<T> p = assemble_params(c, theta);
  PlantState<T> x;
  x << x0[0], x0[1], x0[2], x0[3];
  Contact mode =
      contact_of(value_of(T(x[2] - p.N0 * x[0])), value_of(p.alpha_l), value_of(p.alpha_r));
  const LossType loss = robust ? c.loss : LossType::none;
  int r = 0;
  for (int j = 0; j < s.count; ++j) {
    const int k = s.first + j;
    if (outputs)
      for (int q = 0; q < 4; ++q) outputs[4 * j + q] = x[q];
    if (s.w_theta_m > 0)
      res[r++] = robustify(T(s.w_theta_m) * (x[2] - L.theta_m[k]), loss, c.loss_scale);
    if (s.w_theta_l > 0)
      res[r++] = robustify(T(s.w_theta_l) * (x[0] + p.delta - L.theta_l[k]), loss, c.loss_scale);
    if (s.w_omega_m > 0)
      res[r++] = robustify(T(s.w_omega_m) * (x[3] - L.omega_m[k]), loss, c.loss_scale);
    if (s.w_omega_l > 0)
      res[r++] = robustify(T(s.w_omega_l) * (x[1] - L.omega_l[k]), loss, c.loss_scale);
    if (j + 1 < s.count || s.has_next) {
      if (c.events)
        advance_interval_events(x, mode, p, torque_piece(L.t, L.tau, k, c.hold),
                                L.t[k + 1] - L.t[k], s.n_sub);
      else
        advance_interval(x, p, c.model, torque_piece(L.t, L.tau, k, c.hold), L.t[k + 1] - L.t[k],
                         s.n_sub);
    }
  }
  if (s.has_next) {
    PlantState<T> d;
    d << x_next[0] - x[0], x_next[1] - x[1], x_next[2] - x[2], x_next[3] - x[3];
    for (int a = 0; a < 4; ++a) {
      T acc(0.0);
      for (int b = 0; b < 4; ++b) acc += T(s.W(a, b)) * d[b];
      res[r++] = acc;
    }
    if (x_end)
      for (int q = 0; q < 4; ++q) x_end[q] = x[q];
  }
  using std::isfinite;
  for (int q = 0; q < 4; ++q)
    if (!isfinite(value_of(x[q]))) return false;
  return true;
}

// Cost functors for ceres::AutoDiffCostFunction<…, ceres::DYNAMIC, 4, 4, P> and <…, 4, P>.
struct SegmentCost {
  const SegmentContext* ctx;
  SegmentSpec spec;
  template <class T>
  bool operator()(const T* x0, const T* x_next, const T* theta, T* res) const {
    return segment_residuals(*ctx, spec, x0, x_next, theta, res);
  }
};
struct LastSegmentCost {
  const SegmentContext* ctx;
  SegmentSpec spec;
  template <class T>
  bool operator()(const T* x0, const T* theta, T* res) const {
    return segment_residuals(*ctx, spec, x0, static_cast<const T*>(nullptr), theta, res);
  }
};

}  // namespace gts
