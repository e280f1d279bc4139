#include "identify/multiple_shooting.hpp"

#include <cmath>

#include "identify/segment_cost_function.hpp"

namespace gts {

namespace {

template <int P>
ceres::CostFunction* make_cost(const SegmentContext* ctx, const SegmentSpec& s) {
  if (s.has_next) return new ContinuedSegmentCost<P>(ctx, s);
  return new ceres::AutoDiffCostFunction<LastSegmentCost, ceres::DYNAMIC, 4, P>(
      new LastSegmentCost{ctx, s}, s.num_residuals());
}

ceres::CostFunction* make_cost(const SegmentContext* ctx, const SegmentSpec& s, int P) {
  switch (P) {
    case 1:
      return make_cost<1>(ctx, s);
    case 2:
      return make_cost<2>(ctx, s);
    case 3:
      return make_cost<3>(ctx, s);
    case 4:
      return make_cost<4>(ctx, s);
    case 5:
      return make_cost<5>(ctx, s);
    case 6:
      return make_cost<6>(ctx, s);
    case 7:
      return make_cost<7>(ctx, s);
    case 8:
      return make_cost<8>(ctx, s);
    default:
      return make_cost<9>(ctx, s);
  }
}

}  // namespace

MultipleShooting::MultipleShooting(SegmentContext ctx, std::vector<SegmentSpec> segments,
                                   std::vector<double> theta0)
    : ctx_(std::move(ctx)),
      segs_(std::move(segments)),
      states_(4 * segs_.size(), 0.0),
      theta_(std::move(theta0)),
      lower_(theta_.size(), -HUGE_VAL),
      upper_(theta_.size(), HUGE_VAL) {}

void MultipleShooting::set_bounds(std::vector<double> lower, std::vector<double> upper) {
  lower_ = std::move(lower);
  upper_ = std::move(upper);
}

void MultipleShooting::build() {
  ceres::Problem::Options po;
  po.enable_fast_removal = false;
  problem_ = std::make_unique<ceres::Problem>(po);
  const int P = num_free();
  for (int s = 0; s < num_segments(); ++s) {
    ceres::CostFunction* cost = make_cost(&ctx_, segs_[s], P);
    if (segs_[s].has_next)
      problem_->AddResidualBlock(cost, nullptr, state(s), state(s + 1), theta_.data());
    else
      problem_->AddResidualBlock(cost, nullptr, state(s), theta_.data());
  }
  for (int i = 0; i < P; ++i) {
    if (std::isfinite(lower_[i])) problem_->SetParameterLowerBound(theta_.data(), i, lower_[i]);
    if (std::isfinite(upper_[i])) problem_->SetParameterUpperBound(theta_.data(), i, upper_[i]);
  }
}

std::vector<double*> MultipleShooting::parameter_blocks() {
  std::vector<double*> b;
  b.reserve(segs_.size() + 1);
  for (int s = 0; s < num_segments(); ++s) b.push_back(state(s));
  b.push_back(theta_.data());
  return b;
}

bool MultipleShooting::evaluate(double* cost, std::vector<double>* residuals,
                                ceres::CRSMatrix* jacobian) {
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = parameter_blocks();
  eo.apply_loss_function = true;
  eo.num_threads = 1;
  *cost = 0.0;
  return problem_->Evaluate(eo, cost, residuals, nullptr, jacobian) && std::isfinite(*cost);
}

ceres::Solver::Summary MultipleShooting::solve(const ceres::Solver::Options& options) {
  ceres::Solver::Summary summary;
  ceres::Solve(options, problem_.get(), &summary);
  return summary;
}

}  // namespace gts
