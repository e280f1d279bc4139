#pragma once
// One trial step of RODAS4, the L-stable, stiffly accurate Rosenbrock method of order 4(3) of
// Hairer & Wanner (Solving ODEs II, §IV.7; the coefficients of their code rodas.f, METH = 1),
// for the stiff phases of integrate_dopri5's switching mode (sim/dopri5.hpp).
//
// With E = I/(γh) − J (J = ∂f/∂x at the step start, f_t = ∂f/∂t), stages i = 1..6 solve
//   E u_i = f(t + c_i h, x + Σ_{j<i} a_ij u_j) + Σ_{j<i} (c_ij / h) u_j + d_i h f_t,
// and, stiffly accurate, x + Σ a_5j u_j + u_5 is the embedded 3rd-order solution and
// y1 = that + u_6 the 4th-order one: u_6 is the local error estimate. The continuous
// extension of order 3 is
//   x(t + s h) = (1 − s) x + s (y1 + (1 − s)(w2 + s w3)),  w2 = Σ d2j u_j, w3 = Σ d3j u_j,
// which is the DOPRI5 dense form r1 + s(r2 + (1−s)(r3 + s(r4 + (1−s) r5))) with r1 = x,
// r2 = y1 − x, r3 = w2, r4 = w3, r5 = 0: every observer of the explicit path (output
// samples, θ_l polynomials, in-step torque peaks, event location) reads it unchanged.
//
// J and f_t are forward differences of the system's own right-hand side (the mode is locked
// over the step, so f is smooth there), once per step start; E is factorised by a fixed-size
// partial-pivoting LU. Nothing here allocates.
#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace gts {

namespace ro4 {
constexpr double gamma = 0.25;
constexpr double c2 = 0.386, c3 = 0.21, c4 = 0.63;
constexpr double d1 = 0.25, d2 = -0.1043, d3 = 0.1035, d4 = -0.03620000000000023;
constexpr double a21 = 1.544;
constexpr double a31 = 0.9466785280815826, a32 = 0.2557011698983284;
constexpr double a41 = 3.314825187068521, a42 = 2.896124015972201, a43 = 0.9986419139977817;
constexpr double a51 = 1.221224509226641, a52 = 6.019134481288629, a53 = 12.53708332932087,
                 a54 = -0.687886036105895;
constexpr double c21 = -5.6688;
constexpr double c31 = -2.430093356833875, c32 = -0.2063599157091915;
constexpr double c41 = -0.1073529058151375, c42 = -9.594562251023355, c43 = -20.47028614809616;
constexpr double c51 = 7.496443313967647, c52 = -10.24680431464352, c53 = -33.99990352819905,
                 c54 = 11.7089089320616;
constexpr double c61 = 8.083246795921522, c62 = -7.981132988064893, c63 = -31.52159432874371,
                 c64 = 16.31930543123136, c65 = -6.058818238834054;
// Continuous extension.
constexpr double d21 = 10.12623508344586, d22 = -7.487995877610167, d23 = -34.80091861555747,
                 d24 = -7.992771707568823, d25 = 1.025137723295662;
constexpr double d31 = -0.6762803392801253, d32 = 6.087714651680015, d33 = 16.43084320892478,
                 d34 = 24.76722511418386, d35 = -6.594389125716872;
}  // namespace ro4

template <class State>
struct Rodas4Step {
  static constexpr int N = State::RowsAtCompileTime;
  using Matrix = Eigen::Matrix<double, N, N>;
  // Zero at the start (written before they are read; set so that the flattened integrator,
  // sim/dopri5.hpp, gives the compiler no uninitialised path to warn about).
  Matrix J = Matrix::Zero(), E = Matrix::Zero();
  State ft = State::Zero(), u1 = State::Zero(), u2 = State::Zero(), u3 = State::Zero(),
        u4 = State::Zero(), u5 = State::Zero(), u6 = State::Zero(), ys = State::Zero(),
        fs = State::Zero(), xp = State::Zero();
  Eigen::PartialPivLU<Matrix> lu{N};  // fixed size: storage inside the object
  bool jacobian_valid = false;        // J, ft belong to the current step start

  // J and f_t at (t, x) with f0 = f(t, x), by forward differences of size √ε·max(|·|, 1e-5)
  // (N + 1 evaluations of f).
  template <class F>
  void jacobian(F& f, double t, const State& x, const State& f0) {
    const double root = std::sqrt(2.220446049250313e-16);
    xp = x;
    for (int j = 0; j < N; ++j) {
      const double dx = root * std::max(1e-5, std::abs(x[j]));
      xp[j] = x[j] + dx;
      f(t, xp, fs);
      J.col(j) = (fs - f0) / (xp[j] - x[j]);
      xp[j] = x[j];
    }
    const double dt = root * std::max(1e-5, std::abs(t));
    f(t + dt, x, fs);
    ft = (fs - f0) / ((t + dt) - t);
    jacobian_valid = true;
  }

  // The stages from (t, x), f0 = f(t, x), step h; y1 is the 4th-order solution and err its
  // difference to the embedded one (u_6). Five evaluations of f. False: E is singular.
  template <class F>
  bool trial(F& f, double t, const State& x, const State& f0, double h, State& y1, State& err) {
    using namespace ro4;
    E = -J;
    E.diagonal().array() += 1.0 / (gamma * h);
    lu.compute(E);
    if (!(std::abs(lu.determinant()) > 0) || !std::isfinite(lu.determinant())) return false;
    const double ih = 1.0 / h;
    u1 = lu.solve(f0 + (h * d1) * ft);
    ys = x + a21 * u1;
    f(t + c2 * h, ys, fs);
    u2 = lu.solve(fs + (ih * c21) * u1 + (h * d2) * ft);
    ys = x + a31 * u1 + a32 * u2;
    f(t + c3 * h, ys, fs);
    u3 = lu.solve(fs + ih * (c31 * u1 + c32 * u2) + (h * d3) * ft);
    ys = x + a41 * u1 + a42 * u2 + a43 * u3;
    f(t + c4 * h, ys, fs);
    u4 = lu.solve(fs + ih * (c41 * u1 + c42 * u2 + c43 * u3) + (h * d4) * ft);
    ys = x + a51 * u1 + a52 * u2 + a53 * u3 + a54 * u4;
    f(t + h, ys, fs);
    u5 = lu.solve(fs + ih * (c51 * u1 + c52 * u2 + c53 * u3 + c54 * u4));
    ys += u5;  // the embedded solution (order 3)
    f(t + h, ys, fs);
    u6 = lu.solve(fs + ih * (c61 * u1 + c62 * u2 + c63 * u3 + c64 * u4 + c65 * u5));
    y1 = ys + u6;
    err = u6;
    return true;
  }

  // The continuous extension in the DOPRI5 dense form (see the header).
  template <class Dense>
  void dense(double t, double h, const State& x, const State& y1, Dense& d) const {
    using namespace ro4;
    d.t0 = t;
    d.h = h;
    d.r1 = x;
    d.r2 = y1 - x;
    d.r3 = d21 * u1 + d22 * u2 + d23 * u3 + d24 * u4 + d25 * u5;
    d.r4 = d31 * u1 + d32 * u2 + d33 * u3 + d34 * u4 + d35 * u5;
    d.r5.setZero();
  }
};

}  // namespace gts
