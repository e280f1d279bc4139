#include "analysis/l1_norm.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

namespace gts {

Eigen::MatrixXd expm(const Eigen::MatrixXd& M) { return M.exp(); }

namespace {

// The grid, the Lyapunov tail certificate and the root finder shared by both routines.
class ResponseWalker {
 public:
  ResponseWalker(const Eigen::MatrixXd& A, const Eigen::VectorXd& c, const L1Options& o)
      : A_(A), c_(c) {
    const Eigen::Index n = A.rows();
    Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
    double rho = 0.0, re_max = -std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < n; ++i) {
      rho = std::max(rho, std::abs(es.eigenvalues()[i]));
      re_max = std::max(re_max, es.eigenvalues()[i].real());
    }
    hurwitz_ = re_max < 0.0;
    if (!hurwitz_) return;
    dt_ = o.grid_fraction / rho;
    Phi_ = expm(A * dt_);
    cA_ = A.transpose() * c;
    cAA_ = A.transpose() * cA_;
    cAinv_ = A.transpose().fullPivLu().solve(c);
    // Lyapunov AᵀP + PA = -I via the Kronecker form (n ≤ ~10 here).
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n * n, n * n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) {
        K.block(i * n, j * n, n, n) += (i == j ? 1.0 : 0.0) * A.transpose();
        K.block(i * n, j * n, n, n) += A(j, i) * I;
      }
    Eigen::VectorXd rhs = -Eigen::Map<const Eigen::VectorXd>(I.data(), n * n);
    Eigen::VectorXd vp = K.fullPivLu().solve(rhs);
    P_ = Eigen::Map<Eigen::MatrixXd>(vp.data(), n, n);
    P_ = 0.5 * (P_ + P_.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> se(P_);
    lam_max_ = se.eigenvalues().maxCoeff();
    c_Pinv_c_ = c.dot(P_.ldlt().solve(c));
  }
  bool hurwitz() const { return hurwitz_; }
  double dt() const { return dt_; }
  const Eigen::MatrixXd& Phi() const { return Phi_; }
  double h(const Eigen::VectorXd& w) const { return c_.dot(w); }
  double hd(const Eigen::VectorXd& w) const { return cA_.dot(w); }
  double hdd(const Eigen::VectorXd& w) const { return cAA_.dot(w); }
  // ∫ h over a segment with end states wa, wb: cᵀA⁻¹(wb - wa).
  double integral(const Eigen::VectorXd& wa, const Eigen::VectorXd& wb) const {
    return cAinv_.dot(wb - wa);
  }
  // sup_{t ≥ T} |h| ≤ √(cᵀP⁻¹c) √V(T);  ∫_T^∞ |h| ≤ 2 λ_max(P) · that.
  double sup_tail(const Eigen::VectorXd& w) const {
    return std::sqrt(std::max(0.0, c_Pinv_c_)) * std::sqrt(std::max(0.0, w.dot(P_ * w)));
  }
  double integral_tail(const Eigen::VectorXd& w) const { return 2.0 * lam_max_ * sup_tail(w); }
  Eigen::VectorXd advance(const Eigen::VectorXd& w, double tau) const { return expm(A_ * tau) * w; }
  // Root of f(τ) = g·e^{Aτ}w on [lo, hi] (f(lo), f(hi) of opposite signs), safeguarded Newton
  // with f' = (Aᵀg)·e^{Aτ}w.
  double root(const Eigen::VectorXd& w, const Eigen::VectorXd& g, const Eigen::VectorXd& gA,
              double lo, double hi) const {
    double flo = g.dot(advance(w, lo));
    double x = 0.5 * (lo + hi);
    for (int it = 0; it < 100; ++it) {
      const Eigen::VectorXd wx = advance(w, x);
      const double fx = g.dot(wx), dfx = gA.dot(wx);
      if (fx == 0.0) return x;
      if (std::signbit(fx) == std::signbit(flo)) {
        lo = x;
        flo = fx;
      } else {
        hi = x;
      }
      if (hi - lo <= 4 * std::numeric_limits<double>::epsilon() * std::max(hi, dt_)) break;
      double xn = dfx != 0.0 ? x - fx / dfx : 0.5 * (lo + hi);
      if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
      if (std::abs(xn - x) <= 1e-16 * std::max(x, dt_)) {
        x = xn;
        break;
      }
      x = xn;
    }
    return x;
  }

 private:
  Eigen::MatrixXd A_;

 public:
  Eigen::VectorXd c_, cA_, cAA_;

 private:
  Eigen::MatrixXd Phi_, P_;
  Eigen::VectorXd cAinv_;
  bool hurwitz_ = false;
  double dt_ = 0.0, lam_max_ = 0.0, c_Pinv_c_ = 0.0;
};

// Zeros of h inside the cell [0, Δ] from state w (h(0)=ha, h(Δ)=hb, h'(0)=da, h'(Δ)=db).
void cell_zeros(const ResponseWalker& rw, const Eigen::VectorXd& w, double ha, double hb, double da,
                double db, std::vector<double>& out) {
  const double dt = rw.dt();
  out.clear();
  if (ha * hb < 0.0) {
    out.push_back(rw.root(w, rw.c_, rw.cA_, 0.0, dt));
  } else if (ha * hb > 0.0 && da * db < 0.0) {
    // An extremum inside: if its value has the other sign, there are two zeros.
    const double te = rw.root(w, rw.cA_, rw.cAA_, 0.0, dt);
    const double he = rw.h(rw.advance(w, te));
    if (he * ha < 0.0) {
      out.push_back(rw.root(w, rw.c_, rw.cA_, 0.0, te));
      out.push_back(rw.root(w, rw.c_, rw.cA_, te, dt));
    }
  } else if (hb == 0.0) {
    out.push_back(dt);
  }
}

}  // namespace

L1Result l1_norm_impulse(const Eigen::MatrixXd& A, const Eigen::VectorXd& v,
                         const Eigen::VectorXd& c, const L1Options& o) {
  L1Result r;
  const ResponseWalker rw(A, c, o);
  if (!rw.hurwitz()) {
    r.status = Status::infeasible;
    r.message = "A is not Hurwitz: the L1 norm is infinite";
    r.value = std::numeric_limits<double>::infinity();
    return r;
  }
  const double dt = rw.dt();
  Eigen::VectorXd w = v, wn(v.size()), seg_start = v;
  double ha = rw.h(w), da = rw.hd(w);
  std::vector<double> zeros;
  long k = 0;
  for (; k < o.max_cells; ++k) {
    const double open = std::abs(rw.integral(seg_start, w));
    const double tail = rw.integral_tail(w);
    if (tail <= o.rel_tol * (r.value + open) || tail < 1e-300) {
      r.value += open;
      r.tail_bound = tail;
      r.horizon = double(k) * dt;
      return r;
    }
    wn.noalias() = rw.Phi() * w;
    const double hb = rw.h(wn), db = rw.hd(wn);
    cell_zeros(rw, w, ha, hb, da, db, zeros);
    for (double tz : zeros) {
      const Eigen::VectorXd wz = tz == dt ? wn : rw.advance(w, tz);
      r.value += std::abs(rw.integral(seg_start, wz));
      seg_start = wz;
      ++r.sign_changes;
    }
    w.swap(wn);
    ha = hb;
    da = db;
  }
  r.value += std::abs(rw.integral(seg_start, w));
  r.tail_bound = rw.integral_tail(w);
  r.horizon = double(k) * dt;
  r.status = Status::not_converged;
  std::ostringstream os;
  os << "L1 norm: tail bound " << r.tail_bound << " still above rel_tol after " << k
     << " grid cells (T = " << r.horizon << " s)";
  r.message = os.str();
  return r;
}

SupResult sup_abs_response(const Eigen::MatrixXd& A, const Eigen::VectorXd& v,
                           const Eigen::VectorXd& c, const L1Options& o) {
  SupResult r;
  const ResponseWalker rw(A, c, o);
  if (!rw.hurwitz()) {
    r.status = Status::infeasible;
    r.message = "A is not Hurwitz: the response is unbounded";
    r.value = std::numeric_limits<double>::infinity();
    return r;
  }
  const double dt = rw.dt();
  Eigen::VectorXd w = v, wn(v.size());
  double da = rw.hd(w);
  r.value = std::abs(rw.h(w));
  r.t_at = 0.0;
  long k = 0;
  for (; k < o.max_cells; ++k) {
    const double tail = rw.sup_tail(w);
    if (tail <= o.rel_tol * r.value || tail < 1e-300) {
      r.tail_bound = tail;
      return r;
    }
    wn.noalias() = rw.Phi() * w;
    const double hb = rw.h(wn), db = rw.hd(wn);
    if (da * db < 0.0) {
      const double te = rw.root(w, rw.cA_, rw.cAA_, 0.0, dt);
      const double he = std::abs(rw.h(rw.advance(w, te)));
      if (he > r.value) {
        r.value = he;
        r.t_at = double(k) * dt + te;
      }
    }
    if (std::abs(hb) > r.value) {
      r.value = std::abs(hb);
      r.t_at = double(k + 1) * dt;
    }
    w.swap(wn);
    da = db;
  }
  r.tail_bound = rw.sup_tail(w);
  r.status = Status::not_converged;
  r.message = "sup of response: tail bound still above rel_tol at the cell budget";
  return r;
}

}  // namespace gts
