// WindowGraph's Ceres problem and its solve (window_graph.hpp, graph.solver ceres: the
// previous solver, kept for the benchmark's ratio). The problem is built anew
// for every solve, from blocks each frame keeps while it is in the window (Frame::Blocks):
// its factors do not change once the frame is added, only the poses they act on.
#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "lanegeo/core/line_set_residual.hpp"
#include "lanegeo/core/residuals.hpp"
#include "lanegeo/core/window_graph.hpp"
#include "window_factors.hpp"

namespace lanegeo::core {

namespace {

// `point_to_line` is the graph's setting; a marking end is point-to-point regardless.
ceres::CostFunction* landmarkCost(const GraphLandmark& lm, bool point_to_line) {
  if (point_to_line && !lm.point_to_point)
    return new PointToLineResidual(lm.detection, lm.landmark, lm.normal,
                                   lineSigma(lm.normal.normalized(), lm.covariance));
  return new PointToPointResidual(lm.detection, lm.landmark, lm.covariance);
}

// The marking ends of a frame go into its EndSetResidual (compress_line_landmarks); its
// point-to-line landmarks without a loss into its LineSet (detail::inLineSet, addFrame).
bool inEndSet(const GraphLandmark& lm, const WindowGraphConfig& c) {
  return c.compress_line_landmarks && lm.point_to_point;
}

}  // namespace

void WindowGraph::buildBlocks(std::size_t k) {
  Frame& f = frames_[k];
  Blocks& b = f.blocks;
  b.absolute.reset(PosePriorResidual::create(toVector(f.odometry), detail::absolutePriorInfo(config_)));
  if (k >= 1)
    b.odometry_in.reset(OdometryResidual::wrap(detail::odometryFactor(frames_[k - 1].odometry, f.odometry, config_)));
  if (k >= 1)
    if (const auto nh = detail::nonholonomicFactor(frames_[k - 1].stamp, f.stamp, config_))
      b.sideways_in.reset(NonholonomicResidual::wrap(*nh));
  if (k >= 2)
    if (const auto m = detail::motionFactor(frames_[k - 2].stamp, frames_[k - 1].stamp, f.stamp, config_))
      b.motion_in.reset(MotionPriorResidual::wrap(*m));
  auto ends = std::make_shared<EndSetResidual>(config_.end_cauchy_scale_sigma);
  for (const GraphLandmark& lm : f.landmarks) {
    if (inEndSet(lm, config_)) {
      ends->add(lm.detection, lm.landmark, lm.covariance);
    } else if (!detail::inLineSet(lm, config_)) {  // the set's: in f.lines (addFrame)
      b.single.emplace_back(landmarkCost(lm, config_.point_to_line));
    }
  }
  if (f.lines.valid) b.lines = std::make_shared<LineSetResidual>(f.lines.s, f.lines.origin);
  if (ends->size() > 0) b.ends = std::move(ends);
  b.built = true;
}

void WindowGraph::addWindowFactors(ceres::Problem& problem) {
  gauge_.reset(PosePriorResidual::create(prior_mean_, prior_info_));
  problem.AddResidualBlock(gauge_.get(), nullptr, frames_[0].x.data());
  for (std::size_t k = 0; k < frames_.size(); ++k) {
    Frame& f = frames_[k];
    if (!f.blocks.built) buildBlocks(k);
    double* xk = f.x.data();
    problem.AddResidualBlock(f.blocks.absolute.get(), nullptr, xk);
    if (f.blocks.lines) problem.AddResidualBlock(f.blocks.lines.get(), nullptr, xk);
    if (f.blocks.ends) problem.AddResidualBlock(f.blocks.ends.get(), nullptr, xk);
    std::size_t single = 0;
    for (GraphLandmark& lm : f.landmarks) {
      if (inEndSet(lm, config_) || detail::inLineSet(lm, config_)) continue;
      // The problem does not own the losses (solveOnce): they live in losses_ until it is gone.
      problem.AddResidualBlock(f.blocks.single[single++].get(), losses_.losses.emplace_back(lm, config_).get(), xk);
    }
    // The odometry from frame k-1 and the motion prior over k-2..k, while those are here.
    if (k >= 1 && f.blocks.odometry_in)
      problem.AddResidualBlock(f.blocks.odometry_in.get(), nullptr, frames_[k - 1].x.data(), xk);
    if (k >= 1 && f.blocks.sideways_in)
      problem.AddResidualBlock(f.blocks.sideways_in.get(), nullptr, frames_[k - 1].x.data(), xk);
    if (k >= 2 && f.blocks.motion_in)
      problem.AddResidualBlock(f.blocks.motion_in.get(), nullptr, frames_[k - 2].x.data(), frames_[k - 1].x.data(),
                               xk);
  }
}

double WindowGraph::solveCeres(int* iterations, bool* usable) {
  std::size_t landmarks = 0;
  for (const Frame& f : frames_) landmarks += f.landmarks.size();
  losses_.losses.clear();
  losses_.losses.reserve(landmarks);  // no reallocation while the problem points into it
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // the frames keep them
  ceres::Problem problem(po);
  addWindowFactors(problem);
  ceres::Solver::Options options;
  // Measured (lanegeo_bench_core, 2026-12-17, one run alternating): with each frame's
  // landmarks in two blocks (LineSet, EndSetResidual) the window has ≈ 20 rows per frame on
  // 3 columns each, and SPARSE_NORMAL_CHOLESKY (Eigen's sparse Cholesky) takes 21 % fewer
  // instructions per drive than DENSE_NORMAL_CHOLESKY, whose dense Jacobian is zeroed,
  // scaled and multiplied over all 3N columns for every row (README, issue 13).
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  options.max_num_iterations = std::max(1, config_.max_iterations);
  if (config_.max_solver_time_s > 0.0) options.max_solver_time_in_seconds = config_.max_solver_time_s;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  *iterations += static_cast<int>(summary.iterations.size());
  *usable = summary.IsSolutionUsable();
  return summary.final_cost;
}

}  // namespace lanegeo::core
