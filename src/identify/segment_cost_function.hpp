#pragma once
// The Ceres cost of a segment with a successor (segment_cost.hpp), with the Jets carrying
// 4 + P derivatives instead of 4 + 4 + P: the continuity residual W (x_{s+1} − x_end) is linear
// in the next segment's state x_{s+1}, so its derivative there is W itself, and only the
// measurement residuals and x_end = x(t_{first+count}) — functions of x_s and θ — go through
// automatic differentiation. The continuity rows are then formed from x_end and its Jacobian
// in the same operations, in the same order, as the Jet arithmetic of segment_residuals, so
// residuals and Jacobians are the same numbers as AutoDiffCostFunction<SegmentCost>'s
// (tests/test_identify_segment_cost.cpp) at about 2/3 of the Jet width (issue 15, goal 4).
#include <ceres/ceres.h>

#include <memory>
#include <vector>

#include "identify/segment_cost.hpp"

namespace gts {

// The measurement residuals followed by x_end (4 values), of x_s and θ.
struct SegmentMeasureAndEnd {
  const SegmentContext* ctx;
  SegmentSpec spec;  // has_next
  template <class T>
  bool operator()(const T* x0, const T* theta, T* out) const {
    T x_end[4];
    // x_next = x0 only fills segment_residuals' continuity rows, overwritten by x_end.
    if (!segment_residuals(*ctx, spec, x0, x0, theta, out, true, static_cast<T*>(nullptr), x_end))
      return false;
    const int m = spec.num_residuals() - 4;
    for (int q = 0; q < 4; ++q) out[m + q] = x_end[q];
    return true;
  }
};

template <int P>
class ContinuedSegmentCost final : public ceres::CostFunction {
 public:
  ContinuedSegmentCost(const SegmentContext* ctx, const SegmentSpec& s)
      : inner_(new SegmentMeasureAndEnd{ctx, s}, s.num_residuals()),
        W_(s.W),
        m_(s.num_residuals() - 4) {
    set_num_residuals(s.num_residuals());
    *mutable_parameter_block_sizes() = {4, 4, P};
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* xn = parameters[1];
    const int n = m_ + 4;
    std::vector<double> out(static_cast<size_t>(n)), j0, jt;
    const double* inner_parameters[2] = {parameters[0], parameters[2]};
    double* inner_jacobians[2] = {nullptr, nullptr};
    const bool want = jacobians != nullptr;
    if (want) {
      j0.resize(size_t(n) * 4);
      jt.resize(size_t(n) * P);
      inner_jacobians[0] = j0.data();
      inner_jacobians[1] = jt.data();
    }
    if (!inner_.Evaluate(inner_parameters, out.data(), want ? inner_jacobians : nullptr))
      return false;
    const double* xe = out.data() + m_;
    for (int i = 0; i < m_; ++i) residuals[i] = out[size_t(i)];
    for (int a = 0; a < 4; ++a) {  // W (x_{s+1} − x_end), as segment_residuals sums it
      double acc = 0.0;
      for (int b = 0; b < 4; ++b) acc += W_(a, b) * (xn[b] - xe[b]);
      residuals[m_ + a] = acc;
    }
    if (!want) return true;
    // Row-major blocks: measurement rows from the inner Jacobian, continuity rows
    // −W dx_end/d(x_s, θ) and W for x_{s+1}.
    auto rows = [&](double* J, const std::vector<double>& inner, int cols) {
      if (!J) return;
      for (int i = 0; i < m_; ++i)
        for (int c = 0; c < cols; ++c) J[i * cols + c] = inner[size_t(i * cols + c)];
      for (int a = 0; a < 4; ++a)
        for (int c = 0; c < cols; ++c) {
          double acc = 0.0;
          for (int b = 0; b < 4; ++b) acc += W_(a, b) * (0.0 - inner[size_t((m_ + b) * cols + c)]);
          J[(m_ + a) * cols + c] = acc;
        }
    };
    rows(jacobians[0], j0, 4);
    rows(jacobians[2], jt, P);
    if (double* J = jacobians[1]) {
      for (int i = 0; i < m_ * 4; ++i) J[i] = 0.0;
      for (int a = 0; a < 4; ++a)
        for (int c = 0; c < 4; ++c) J[(m_ + a) * 4 + c] = W_(a, c);
    }
    return true;
  }

 private:
  ceres::AutoDiffCostFunction<SegmentMeasureAndEnd, ceres::DYNAMIC, 4, P> inner_;
  Eigen::Matrix4d W_;
  int m_;
};

}  // namespace gts
