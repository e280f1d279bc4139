#pragma once
// The multiple-shooting output-error problem as a ceres::Problem (Ceres is used only in
// src/identify). Parameter blocks: one 4-vector per segment (its initial state) and one
// vector of the free plant parameters shared by every segment of every log. Residual
// blocks: one per segment (segment_cost.hpp), AutoDiffCostFunction with ceres::Jet.
#include <ceres/ceres.h>

#include <memory>
#include <vector>

#include "identify/segment_cost.hpp"

namespace gts {

class MultipleShooting {
 public:
  // `segments` must be grouped by log, in time order; segment s with has_next continues
  // into segment s+1. `theta0` are the free parameters' initial values.
  MultipleShooting(SegmentContext ctx, std::vector<SegmentSpec> segments,
                   std::vector<double> theta0);

  SegmentContext& context() { return ctx_; }
  std::vector<SegmentSpec>& segments() { return segs_; }
  const std::vector<SegmentSpec>& segments() const { return segs_; }
  double* state(int s) { return &states_[4 * size_t(s)]; }
  const double* state(int s) const { return &states_[4 * size_t(s)]; }
  std::vector<double>& theta() { return theta_; }
  const std::vector<double>& theta() const { return theta_; }
  int num_free() const { return int(theta_.size()); }
  int num_segments() const { return int(segs_.size()); }
  int num_parameters() const { return 4 * num_segments() + num_free(); }

  // Bounds on the free parameters (±inf: none).
  void set_bounds(std::vector<double> lower, std::vector<double> upper);

  // (Re)creates the ceres::Problem from the current context, specs and weights (the
  // parameter values are kept).
  void build();
  ceres::Problem& problem() { return *problem_; }

  // Parameter blocks in the order states[0..S), theta (for Evaluate and Covariance).
  std::vector<double*> parameter_blocks();

  // Total cost ½‖r‖², and optionally the residuals and the Jacobian (columns in the order
  // of parameter_blocks()). False when a segment could not be evaluated (its state or
  // residuals turned non-finite): *cost, residuals and jacobian are then meaningless.
  bool evaluate(double* cost, std::vector<double>* residuals, ceres::CRSMatrix* jacobian);

  ceres::Solver::Summary solve(const ceres::Solver::Options& options);

 private:
  SegmentContext ctx_;
  std::vector<SegmentSpec> segs_;
  std::vector<double> states_;
  std::vector<double> theta_;
  std::vector<double> lower_, upper_;
  std::unique_ptr<ceres::Problem> problem_;
};

}  // namespace gts
