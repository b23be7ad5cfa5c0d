#include "lanegeo/core/covariance.hpp"

#include <algorithm>
#include <cmath>

namespace lanegeo::core {

void CorrectionWindow::push(const Pose2& correction, std::size_t window_frames) {
  const std::size_t n = std::max<std::size_t>(window_frames, 1);
  corrections_.reserve(n + 1);
  corrections_.pushSlot() = correction;
  while (corrections_.size() > n) corrections_.popFront();
}

Eigen::Matrix3d CorrectionWindow::covariance(const CovarianceConfig& config) const {
  const double f_xy = config.floor_sigma_xy_m * config.floor_sigma_xy_m;
  const double f_yaw = config.floor_sigma_yaw_rad * config.floor_sigma_yaw_rad;
  if (corrections_.size() < std::max<std::size_t>(config.min_samples, 2)) {
    const double i_xy = config.initial_sigma_xy_m * config.initial_sigma_xy_m;
    const double i_yaw = config.initial_sigma_yaw_rad * config.initial_sigma_yaw_rad;
    return Eigen::Vector3d(std::max(i_xy, f_xy), std::max(i_xy, f_xy), std::max(i_yaw, f_yaw))
        .asDiagonal();
  }
  // Eq. 9: p_j = origin ⊕ ΔT_j = ΔT_j in the sensor frame; sample covariance of the p_j.
  const double n = static_cast<double>(corrections_.size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  // Yaws are small corrections, but average them around the first one to stay wrap-safe.
  const double yaw_ref = corrections_.front().yaw;
  for (const Pose2& c : corrections_)
    mean += Eigen::Vector3d(c.x, c.y, normalizeAngle(c.yaw - yaw_ref));
  mean /= n;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Pose2& c : corrections_) {
    const Eigen::Vector3d e = Eigen::Vector3d(c.x, c.y, normalizeAngle(c.yaw - yaw_ref)) - mean;
    cov += e * e.transpose();
  }
  cov /= (n - 1.0);
  cov(0, 0) = std::max(cov(0, 0), f_xy);
  cov(1, 1) = std::max(cov(1, 1), f_xy);
  cov(2, 2) = std::max(cov(2, 2), f_yaw);
  return cov;
}

Eigen::Matrix<double, 2, 3> detectionJacobian(const Eigen::Vector2d& d, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix<double, 2, 3> j;
  j << 1.0, 0.0, -d.x() * s - d.y() * c,  // Eq. 11, row of f^x
      0.0, 1.0, d.x() * c - d.y() * s;    // Eq. 11, row of f^y (derivative corrected)
  return j;
}

Eigen::Matrix2d propagateCovariance(const Eigen::Vector2d& d, double theta,
                                    const Eigen::Matrix3d& sigma_i, double detection_sigma_m) {
  const Eigen::Matrix<double, 2, 3> j = detectionJacobian(d, theta);
  return j * sigma_i * j.transpose() +  // Eq. 12
         detection_sigma_m * detection_sigma_m * Eigen::Matrix2d::Identity();
}

Eigen::Matrix2d worldLandmarkCovariance(double predicted_yaw, const Pose2& correction,
                                        const Eigen::Vector2d& d, const Eigen::Matrix3d& sigma_i,
                                        double detection_sigma_m) {
  const Eigen::Matrix2d rot = Pose2{0.0, 0.0, predicted_yaw}.rotation();  // R(θ̄)
  // σ_d² I is invariant under rotation: rotating the whole of propagateCovariance is exact.
  return rot * propagateCovariance(d, correction.yaw, sigma_i, detection_sigma_m) * rot.transpose();
}

}  // namespace lanegeo::core
