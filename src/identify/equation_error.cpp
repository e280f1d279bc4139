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
};

Derived derive(const ExperimentLog& log, double N0, int w) {
  Derived d;
  local_derivatives(log.t, log.theta_m, w, &d.wm, &d.am);
  local_derivatives(log.t, log.theta_l, w, &d.wl, &d.al);
  if (log.has_omega_m()) d.wm = log.omega_m;
  if (log.has_omega_l()) d.wl = log.omega_l;
  d.theta.resize(log.size());
  for (size_t k = 0; k < log.size(); ++k) d.theta[k] = log.theta_m[k] - N0 * log.theta_l[k];
  d.tau = log.tau;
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

}  // namespace

EquationErrorFit equation_error_fit(const std::vector<ExperimentLog>& logs,
                                    const PlantParams& given,
                                    const std::array<bool, kNumPlantParams>& free) {
  EquationErrorFit fit;
  fit.plant = given;
  std::ostringstream note;
  PlantParams& p = fit.plant;
  // Derivative window: the one (of ±5 … ±160 samples) with the smallest RMS residual of the
  // summed equation at the given parameters (noise amplification vs filter lag).
  std::vector<Derived> der;
  double best = HUGE_VAL;
  int best_w = 5;
  for (int w : {5, 10, 20, 40, 80, 160}) {
    double ss = 0;
    long n = 0;
    for (const auto& log : logs) {
      if (int(log.size()) < 4 * w + 20) continue;
      const Derived d = derive(log, given.N0, w);
      for (size_t k = size_t(w); k + size_t(w) < d.tau.size(); ++k) {
        const double e = d.tau[k] - given.J_m * d.am[k] - given.c_m * d.wm[k] -
                         (given.J_l * d.al[k] + given.c_l * d.wl[k]) / given.N0;
        ss += e * e;
        ++n;
      }
    }
    if (n > 0 && ss / double(n) < best) best = ss / double(n), best_w = w;
  }
  for (const auto& log : logs) der.push_back(derive(log, given.N0, best_w));

  // 1) Inertias and frictions from the summed equation (edges of each log skipped).
  const int iJm = 0, iJl = 1, icm = 2, icl = 3;
  std::vector<int> unk;
  for (int i : {iJm, icm, iJl, icl})
    if (free[i]) unk.push_back(i);
  if (!unk.empty()) {
    const int nu = int(unk.size());
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nu, nu);
    Eigen::VectorXd r = Eigen::VectorXd::Zero(nu);
    for (const auto& d : der) {
      for (size_t k = 10; k + 10 < d.tau.size(); ++k) {
        const double col[4] = {d.am[k], d.al[k] / given.N0, d.wm[k], d.wl[k] / given.N0};
        // regressor columns in the order J_m, J_l, c_m, c_l (plant_param_names order)
        double rhs = d.tau[k];
        for (int i : {iJm, iJl, icm, icl})
          if (!free[i]) rhs -= plant_param(given, i) * col[i];
        Eigen::VectorXd phi(nu);
        for (int j = 0; j < nu; ++j) phi[j] = col[unk[j]];
        A += phi * phi.transpose();
        r += phi * rhs;
      }
    }
    const Eigen::VectorXd c = A.ldlt().solve(r);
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
        const double Dm = d.tau[k] - p.J_m * d.am[k] - p.c_m * d.wm[k];
        const double Dl = (p.J_l * d.al[k] + p.c_l * d.wl[k]) / p.N0;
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
