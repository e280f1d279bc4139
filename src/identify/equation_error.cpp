#include "identify/equation_error.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "identify/signal_estimates.hpp"

namespace gts {

namespace {

struct Derived {
  std::vector<double> wm, am, wl, al, theta, tau;
  std::vector<double> fm, fl;  // Coulomb friction torques at the given T_cm, T_cl (plant.hpp)
};

// The extension of issue 16 at its given values: θ_l = logged θ_l − δ, τ = K_t·u + tau_bias,
// and the (regularised) Coulomb friction torques from the estimated speeds.
Derived derive(const ExperimentLog& log, const PlantParams& given, int w) {
  const double N0 = given.N0;
  Derived d;
  local_derivatives(log.t, log.theta_m, w, &d.wm, &d.am);
  local_derivatives(log.t, log.theta_l, w, &d.wl, &d.al);
  if (log.has_omega_m()) d.wm = log.omega_m;
  if (log.has_omega_l()) d.wl = log.omega_l;
  d.theta.resize(log.size());
  for (size_t k = 0; k < log.size(); ++k)
    d.theta[k] = log.theta_m[k] - N0 * (log.theta_l[k] - given.delta);
  d.tau.resize(log.size());
  d.fm.resize(log.size());
  d.fl.resize(log.size());
  for (size_t k = 0; k < log.size(); ++k) {
    d.tau[k] = given.K_t * log.tau[k] + given.tau_bias;
    d.fm[k] = given.T_cm * std::tanh(d.wm[k] / given.coulomb_speed);
    d.fl[k] = given.T_cl * std::tanh(d.wl[k] / given.coulomb_speed);
  }
  return d;
}

// Slope and intercept of y ≈ a x + b; false when degenerate.
bool line_fit(const std::vector<double>& x, const std::vector<double>& y, double* a, double* b) {
  const size_t n = x.size();
  if (n < 20) return false;
  double mx = 0, my = 0;
  for (size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
  mx /= double(n);
  my /= double(n);
  double sxx = 0, sxy = 0;
  for (size_t i = 0; i < n; ++i) sxx += (x[i] - mx) * (x[i] - mx), sxy += (x[i] - mx) * (y[i] - my);
  if (!(sxx > 0)) return false;
  *a = sxy / sxx;
  *b = my - *a * mx;
  return std::isfinite(*a) && std::isfinite(*b);
}

// Least squares of the summed equation τ = J_m ω̇_m + c_m ω_m + (J_l ω̇_l + c_l ω_l)/N0 for
// the parameters `unk` (plant indices among J_m 0, J_l 1, c_m 2, c_l 3), the others at their
// given values, on the samples edge … n−1−edge of each log: coefficients in the order of
// `unk` and the mean squared residual with them (over n samples).
struct SummedFit {
  Eigen::VectorXd c;
  double mean_square = HUGE_VAL;
  long n = 0;
};

SummedFit summed_fit(const std::vector<Derived>& der, const PlantParams& given,
                     const std::array<bool, kNumAllPlantParams>& free, const std::vector<int>& unk,
                     size_t edge) {
  const int nu = int(unk.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nu, nu);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(nu);
  auto sample = [&](const Derived& d, size_t k, Eigen::VectorXd& phi) {
    // regressor columns in the order J_m, J_l, c_m, c_l (plant_param_names order)
    const double col[4] = {d.am[k], d.al[k] / given.N0, d.wm[k], d.wl[k] / given.N0};
    double rhs = d.tau[k] - d.fm[k] - d.fl[k] / given.N0;
    for (int i = 0; i < 4; ++i)
      if (!free[i]) rhs -= plant_param(given, i) * col[i];
    for (int j = 0; j < nu; ++j) phi[j] = col[unk[j]];
    return rhs;
  };
  Eigen::VectorXd phi(nu);
  for (const auto& d : der)
    for (size_t k = edge; k + edge < d.tau.size(); ++k) {
      const double rhs = sample(d, k, phi);
      A += phi * phi.transpose();
      r += phi * rhs;
    }
  SummedFit f;
  f.c = nu > 0 ? Eigen::VectorXd(A.ldlt().solve(r)) : Eigen::VectorXd();
  double ss = 0;
  for (const auto& d : der)
    for (size_t k = edge; k + edge < d.tau.size(); ++k) {
      const double e = sample(d, k, phi) - (nu > 0 ? phi.dot(f.c) : 0.0);
      ss += e * e;
      ++f.n;
    }
  if (f.n > 0) f.mean_square = ss / double(f.n);
  return f;
}

}  // namespace

EquationErrorFit equation_error_fit(const std::vector<ExperimentLog>& logs,
                                    const PlantParams& given,
                                    const std::array<bool, kNumAllPlantParams>& free) {
  EquationErrorFit fit;
  fit.plant = given;
  std::ostringstream note;
  PlantParams& p = fit.plant;
  // Derivative window: the one (of ±5 … ±160 samples) with the smallest RMS residual of the
  // summed equation (noise amplification vs filter lag), the free ones among J_m, J_l, c_m,
  // c_l fitted for each window (at the given values a wrong guess of them dominates the
  // residual, and the widest window won whatever the data: J_m 4 % off on a noise-free log).
  const int iJm = 0, iJl = 1, icm = 2, icl = 3;
  std::vector<int> unk;
  for (int i : {iJm, icm, iJl, icl})
    if (free[i]) unk.push_back(i);
  double best = HUGE_VAL;
  int best_w = 5;
  for (int w : {5, 10, 20, 40, 80, 160}) {
    std::vector<Derived> dw;
    for (const auto& log : logs)
      if (int(log.size()) >= 4 * w + 20) dw.push_back(derive(log, given, w));
    const SummedFit f = summed_fit(dw, given, free, unk, size_t(w));
    if (f.n > 0 && f.mean_square < best) best = f.mean_square, best_w = w;
  }
  std::vector<Derived> der;
  for (const auto& log : logs) der.push_back(derive(log, given, best_w));

  // 1) Inertias and frictions from the summed equation (edges of each log skipped).
  if (!unk.empty()) {
    const int nu = int(unk.size());
    const Eigen::VectorXd c = summed_fit(der, given, free, unk, 10).c;
    for (int j = 0; j < nu; ++j) {
      const bool positive = unk[j] == iJm || unk[j] == iJl;
      if (std::isfinite(c[j]) && (positive ? c[j] > 0 : c[j] >= 0)) {
        plant_param(p, unk[j]) = c[j];
        fit.estimated[unk[j]] = true;
      } else {
        note << plant_param_names()[unk[j]] << ": equation-error value " << c[j]
             << " is not physical, kept " << plant_param(given, unk[j]) << "; ";
      }
    }
  }

  // 2) Transmission torque and the two flanks.
  const int ikl = 5, ikr = 6, ial = 7, iar = 8;
  if (free[ikl] || free[ikr] || free[ial] || free[iar]) {
    std::vector<double> th, D;
    double dmax = 0;
    for (const auto& d : der) {
      for (size_t k = 10; k + 10 < d.tau.size(); ++k) {
        const double Dm = d.tau[k] - p.J_m * d.am[k] - p.c_m * d.wm[k] - d.fm[k];
        const double Dl = (p.J_l * d.al[k] + p.c_l * d.wl[k] + d.fl[k]) / p.N0;
        th.push_back(d.theta[k]);
        D.push_back(0.5 * (Dm + Dl));
      }
    }
    // δ = 10 % of the 99th percentile of |D̂| (robust to derivative noise spikes).
    std::vector<double> a(D.size());
    for (size_t i = 0; i < D.size(); ++i) a[i] = std::abs(D[i]);
    if (!a.empty()) {
      std::nth_element(a.begin(), a.begin() + long(0.99 * double(a.size() - 1)), a.end());
      dmax = a[size_t(0.99 * double(a.size() - 1))];
    }
    const double delta = 0.1 * dmax;
    for (int side : {+1, -1}) {
      std::vector<double> xs, ys;
      for (size_t i = 0; i < th.size(); ++i)
        if (side * D[i] > delta) xs.push_back(th[i]), ys.push_back(D[i]);
      double a = 0, b = 0;
      const int ik = side > 0 ? ikr : ikl, ia = side > 0 ? iar : ial;
      if (line_fit(xs, ys, &a, &b) && a > 0) {
        const double al = side > 0 ? -b / a : b / a;
        if (free[ik]) plant_param(p, ik) = a, fit.estimated[ik] = true;
        if (free[ia] && al > 0) plant_param(p, ia) = al, fit.estimated[ia] = true;
        if (free[ia] && !(al > 0))
          note << plant_param_names()[ia] << ": equation-error value " << al
               << " ≤ 0, kept the given value; ";
      } else if (free[ik] || free[ia]) {
        note << (side > 0 ? "right" : "left") << " flank: " << xs.size()
             << " samples in contact, no equation-error estimate of " << plant_param_names()[ik]
             << ", " << plant_param_names()[ia] << "; ";
      }
    }
  }
  fit.note = note.str();
  return fit;
}

}  // namespace gts
