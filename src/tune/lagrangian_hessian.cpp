#include "tune/lagrangian_hessian.hpp"

#include <algorithm>
#include <cmath>

#include "model/parallel.hpp"

namespace gts {

bool lagrangian_value(const SmoothNlp& nlp, const double* x, double sigma, const double* lambda,
                      double& value) {
  double f = 0.0;
  std::vector<double> g(static_cast<size_t>(nlp.m()));
  if (!nlp.eval(x, f, g.data())) return false;
  double l = sigma * f;
  for (int r = 0; r < nlp.m(); ++r) l += lambda[r] * g[size_t(r)];
  value = l;
  return std::isfinite(l);
}

bool lagrangian_gradient(const SmoothNlp& nlp, const double* x, double sigma, const double* lambda,
                         double* grad) {
  const int n = nlp.n(), m = nlp.m();
  double f = 0.0;
  std::vector<double> g(static_cast<size_t>(m)), jac(static_cast<size_t>(m) * size_t(n));
  if (!nlp.eval_derivatives(x, f, grad, g.data(), jac.data())) return false;
  for (int i = 0; i < n; ++i) grad[i] *= sigma;
  for (int r = 0; r < m; ++r) {
    const double l = lambda[r];
    if (l == 0.0) continue;
    const double* row = jac.data() + size_t(r) * size_t(n);
    for (int i = 0; i < n; ++i) grad[i] += l * row[i];
  }
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(grad[i])) return false;
  return true;
}

bool lagrangian_hessian_fd(const SmoothNlp& nlp, const double* x, double sigma,
                           const double* lambda, double* hessian_lower, double rel_step) {
  const int n = nlp.n();
  const size_t nn = size_t(n);
  // The 2n gradient runs x ± h_j e_j are independent: on the cores (model/parallel.hpp), run
  // k = 2j (+) or 2j + 1 (−) into its own row of `g`, so the columns below do not depend on
  // the thread count.
  // The points x_j ± h_j, each rounded to a representable double once (`point`: + then −).
  std::vector<double> full(nn * nn), g(2 * nn * nn), point(2 * nn);
  std::vector<char> ok(2 * nn, 0);
  for (int j = 0; j < n; ++j) {
    const double h = rel_step * std::max(1.0, std::abs(x[j]));
    volatile double xp = x[j] + h, xm = x[j] - h;  // representable points
    point[2 * size_t(j)] = xp;
    point[2 * size_t(j) + 1] = xm;
  }
  parallel_for(2 * nn, [&](size_t k) {
    std::vector<double> xs(x, x + n);
    xs[k / 2] = point[k];
    ok[k] = lagrangian_gradient(nlp, xs.data(), sigma, lambda, g.data() + k * nn);
  });
  for (size_t k = 0; k < 2 * nn; ++k)
    if (!ok[k]) return false;
  for (int j = 0; j < n; ++j) {
    const double* gp = g.data() + size_t(2 * j) * nn;
    const double* gm = gp + nn;
    for (int i = 0; i < n; ++i)
      full[size_t(i) * nn + size_t(j)] =
          (gp[size_t(i)] - gm[size_t(i)]) / (point[2 * size_t(j)] - point[2 * size_t(j) + 1]);
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j)
      hessian_lower[size_t(i) * size_t(i + 1) / 2 + size_t(j)] =
          0.5 * (full[size_t(i) * nn + size_t(j)] + full[size_t(j) * nn + size_t(i)]);
  return true;
}

}  // namespace gts
