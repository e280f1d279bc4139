#pragma once
// Deadzone models of the paper, written once for double and ceres::Jet.
//
//   Dead[θ]  (2)  hard asymmetric deadzone
//   T_s[θ]   (3)  = (1/ϱ)[sp(ϱ k_r(θ-α_r)) - sp(-ϱ k_l(θ+α_l))],  sp(x) = ln(1+e^x)
//   ι(θ)     (16) = dT_s/dθ = k_r S(a) + k_l S(b),  a = ϱk_r(θ-α_r), b = -ϱk_l(θ+α_l)
//   λ(θ)          = dι/dθ  = ϱk_r² S(a)(1-S(a)) - ϱk_l² S(b)(1-S(b))
//   T'_s[θ]  (9)  cosh model for k_l = k_r = k (and (10) for α_l = α_r)
// with S the logistic function. All evaluations use the overflow-free forms
//   sp(x) = max(x,0) + log1p(e^{-|x|}),   S(x) = 1/(1+e^{-x}) or e^{x}/(1+e^{x}),
//   S(x)(1-S(x)) = e^{-|x|}/(1+e^{-|x|})²,  ln cosh x = |x| + log1p(e^{-2|x|}) - ln 2,
// so no NaN or inf arises for any finite θ and ϱ in [1e-3, 1e8].
#include <cmath>

#include "model/inline.hpp"
#include "model/plant_params.hpp"

namespace gts {

// Which piece of the hard deadzone (2) is active. Used to freeze the piece over an
// integrator step (mode-locked integration, see sim/dopri5.hpp).
enum class Contact : int { left = -1, gap = 0, right = 1 };

template <class T>
Contact contact_of(const T& theta, double alpha_l, double alpha_r) {
  if (theta >= T(alpha_r)) return Contact::right;
  if (theta <= T(-alpha_l)) return Contact::left;
  return Contact::gap;
}

// Hard deadzone (2).
template <class T, class P>
T dead_hard(const T& theta, const PlantParamsT<P>& p) {
  if (theta >= p.alpha_r) return p.k_r * (theta - p.alpha_r);
  if (theta <= -p.alpha_l) return p.k_l * (theta + p.alpha_l);
  return T(0.0);
}

// The linear piece `mode` of (2), extended to every θ (mode-locked right-hand sides).
template <class T, class P>
GTS_ALWAYS_INLINE T dead_piece(const T& theta, const PlantParamsT<P>& p, Contact mode) {
  switch (mode) {
    case Contact::right:
      return p.k_r * (theta - p.alpha_r);
    case Contact::left:
      return p.k_l * (theta + p.alpha_l);
    default:
      return T(0.0);
  }
}

namespace detail {
// ln(1+e^x)/ϱ, with the linear part `lin_over_rho` = x/ϱ supplied exactly by the caller so
// that large x lose no precision. Each branch is the exact function (not a kink plus a
// |x| term), so a dual number (ceres::Jet) gets the right derivative S(x) everywhere,
// including x = 0 where d|x|/dx has no meaning: x/ϱ + ln(1+e^{-x})/ϱ for x > 0,
// ln(1+e^{x})/ϱ for x ≤ 0.
// Past |x| = 746 the exponential is 0 in double (e^{-745.2} is half the least subnormal) and
// log1p(0) = 0, so it is not taken: the same numbers (for Jets, up to the sign of a zero),
// without libm's slow underflow path (a tenth of a stiff-gear fit's samples at large ϱ).
template <class T>
GTS_ALWAYS_INLINE T softplus_over_rho(const T& x, const T& lin_over_rho, const T& rho) {
  using std::exp;
  using std::log1p;
  constexpr double kExpIsZero = 746.0;
  if (x > T(0.0)) return x > T(kExpIsZero) ? lin_over_rho : lin_over_rho + log1p(exp(-x)) / rho;
  if (x < T(-kExpIsZero)) return T(0.0);
  return log1p(exp(x)) / rho;
}
template <class T>
T logistic(const T& x) {
  using std::exp;
  if (x >= T(0.0)) return T(1.0) / (T(1.0) + exp(-x));
  const T e = exp(x);
  return e / (T(1.0) + e);
}
// S(x)(1-S(x)), the derivative of the logistic function.
template <class T>
T logistic_slope(const T& x) {
  using std::abs;
  using std::exp;
  const T e = exp(-abs(x));
  return e / ((T(1.0) + e) * (T(1.0) + e));
}
template <class T>
T log_cosh(const T& x) {
  using std::abs;
  using std::exp;
  using std::log1p;
  const T ax = abs(x);
  return ax + log1p(exp(T(-2.0) * ax)) - T(0.69314718055994530942);
}
}  // namespace detail

// Smooth asymmetric deadzone T_s (3).
template <class T, class P, class R>
GTS_ALWAYS_INLINE T dead_smooth(const T& theta, const PlantParamsT<P>& p, const R& rho_in) {
  const T rho(rho_in);
  const T dr = theta - p.alpha_r;     // θ - α_r
  const T dl = -(theta + p.alpha_l);  // -(θ + α_l)
  return detail::softplus_over_rho<T>(rho * p.k_r * dr, p.k_r * dr, rho) -
         detail::softplus_over_rho<T>(rho * p.k_l * dl, p.k_l * dl, rho);
}

// ι = dT_s/dθ (16).
template <class T, class P, class R>
T iota(const T& theta, const PlantParamsT<P>& p, const R& rho) {
  const T a = rho * p.k_r * (theta - p.alpha_r);
  const T b = -rho * p.k_l * (theta + p.alpha_l);
  return p.k_r * detail::logistic(a) + p.k_l * detail::logistic(b);
}

// λ = dι/dθ = d²T_s/dθ² (the λ defined below (16)).
template <class T, class P, class R>
T lambda(const T& theta, const PlantParamsT<P>& p, const R& rho) {
  const T a = rho * p.k_r * (theta - p.alpha_r);
  const T b = -rho * p.k_l * (theta + p.alpha_l);
  return rho * p.k_r * p.k_r * detail::logistic_slope(a) -
         rho * p.k_l * p.k_l * detail::logistic_slope(b);
}

// T_s, ι and λ together, as the FL law needs them: two exponentials and two log1p
// instead of six and two. With x ∈ {a, b} and e = e^{-|x|} (taken on the branch of x's
// sign, so dual numbers get exact derivatives at x = 0):
//   sp(x)/ϱ = [x > 0]·x/ϱ + log1p(e)/ϱ,  S(x) = 1/(1+e) (x > 0) or e/(1+e),
//   S(x)(1 - S(x)) = e/(1+e)².
// Same values as dead_smooth, iota and lambda (tests/test_deadzone.cpp checks it).
template <class T>
struct SmoothDeadzone {
  T Ts, iota, lambda;
};

// The invariants of T_s, ι and λ for one plant and ϱ: ϱ, 1/ϱ, ϱk_r, ϱk_l, ϱk_r², ϱk_l². Callers
// that evaluate the law at every right-hand side compute them once (sim/closed_loop.hpp);
// smooth_deadzone forms the same products in the same order, so the numbers do not change.
template <class T>
struct SoftDegree {
  T rho, inv_rho, rho_kr, rho_kl, rho_kr2, rho_kl2;
};

template <class T, class P, class R>
SoftDegree<T> soft_degree(const PlantParamsT<P>& p, const R& rho_in) {
  SoftDegree<T> s;
  s.rho = T(rho_in);
  s.inv_rho = T(1.0) / s.rho;
  s.rho_kr = s.rho * p.k_r;
  s.rho_kl = s.rho * p.k_l;
  s.rho_kr2 = s.rho_kr * p.k_r;
  s.rho_kl2 = s.rho_kl * p.k_l;
  return s;
}

template <class T, class P>
GTS_ALWAYS_INLINE SmoothDeadzone<T> smooth_deadzone(const T& theta, const PlantParamsT<P>& p,
                                                    const SoftDegree<T>& sd) {
  using std::exp;
  using std::log1p;
  const T dr = theta - p.alpha_r;     // θ - α_r
  const T dl = -(theta + p.alpha_l);  // -(θ + α_l)
  const T a = sd.rho_kr * dr;
  const T b = sd.rho_kl * dl;
  const bool a_pos = a > T(0.0), b_pos = b > T(0.0);
  const T ea = a_pos ? exp(-a) : exp(a);
  const T eb = b_pos ? exp(-b) : exp(b);
  const T one(1.0);
  const T ia = one / (one + ea), ib = one / (one + eb);
  SmoothDeadzone<T> s;
  const T spa = log1p(ea) * sd.inv_rho, spb = log1p(eb) * sd.inv_rho;
  s.Ts = (a_pos ? p.k_r * dr + spa : spa) - (b_pos ? p.k_l * dl + spb : spb);
  s.iota = p.k_r * (a_pos ? ia : ea * ia) + p.k_l * (b_pos ? ib : eb * ib);
  s.lambda = sd.rho_kr2 * ea * ia * ia - sd.rho_kl2 * eb * ib * ib;
  return s;
}

template <class T, class P, class R>
GTS_ALWAYS_INLINE SmoothDeadzone<T> smooth_deadzone(const T& theta, const PlantParamsT<P>& p,
                                                    const R& rho) {
  return smooth_deadzone(theta, p, soft_degree<T>(p, rho));
}

// Softening error η = Dead - T_s (6).
template <class T, class P, class R>
T softening_error(const T& theta, const PlantParamsT<P>& p, const R& rho) {
  return dead_hard(theta, p) - dead_smooth(theta, p, rho);
}

// Cosh model (9) of [23], for equal rigidities k (k_r is used; callers ensure k_l = k_r):
//   T'_s = k(θ + (α_l-α_r)/2) + k/(2ϱ) ln[cosh(ϱ(θ-α_r)) / cosh(ϱ(θ+α_l))].
// With α_l = α_r it is the symmetric model (10).
template <class T>
T dead_cosh(const T& theta, double k, double alpha_l, double alpha_r, double rho) {
  return k * (theta + 0.5 * (alpha_l - alpha_r)) +
         k / (2.0 * rho) *
             (detail::log_cosh(T(rho * (theta - alpha_r))) -
              detail::log_cosh(T(rho * (theta + alpha_l))));
}

// Symmetric cosh model (10): (9) with α_l = α_r = α.
template <class T>
T dead_cosh_symmetric(const T& theta, double k, double alpha, double rho) {
  return dead_cosh(theta, k, alpha, alpha, rho);
}

}  // namespace gts
