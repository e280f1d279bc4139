#pragma once
// Classical fixed-step Runge–Kutta 4, templated on the scalar (double or ceres::Jet) and
// on the state size. No allocation: fixed-size Eigen vectors only.
#include <Eigen/Core>

namespace gts {

// One step x(t) → x(t + h) of ẋ = f(t, x). `f(t, x, dx)` writes dx.
template <class T, int N, class F>
void rk4_step(F& f, double t, Eigen::Matrix<T, N, 1>& x, double h) {
  Eigen::Matrix<T, N, 1> k1, k2, k3, k4, tmp;
  f(t, x, k1);
  tmp = x + (0.5 * h) * k1;
  f(t + 0.5 * h, tmp, k2);
  tmp = x + (0.5 * h) * k2;
  f(t + 0.5 * h, tmp, k3);
  tmp = x + h * k3;
  f(t + h, tmp, k4);
  x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// n steps of size h from t0; `after_step(i, t, x)` is called after step i (1-based).
template <class T, int N, class F, class After>
void rk4_integrate(F& f, double t0, Eigen::Matrix<T, N, 1>& x, double h, long n,
                   After&& after_step) {
  for (long i = 1; i <= n; ++i) {
    rk4_step<T, N>(f, t0 + double(i - 1) * h, x, h);
    after_step(i, t0 + double(i) * h, x);
  }
}

}  // namespace gts
