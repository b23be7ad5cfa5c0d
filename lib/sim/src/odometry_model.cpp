#include "lanegeo/sim/odometry_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "lanegeo/sim/gauss_markov.hpp"

namespace lanegeo::sim {
namespace {
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

void requireNonNegative(double v, const char* field) {
  if (!(v >= 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(std::string("OdometryNoiseConfig.") + field + ": must be finite and >= 0, got " +
                                std::to_string(v));
  }
}
void requirePositive(double v, const char* field) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(std::string("OdometryNoiseConfig.") + field + ": must be finite and > 0, got " +
                                std::to_string(v));
  }
}
// A Gauss-Markov process sampled at knots every `period_s` (period 0: at every query time)
// and linearly interpolated between knots.
class KnottedProcess {
 public:
  KnottedProcess(double sigma, double tau_s, double period_s) : gm_(sigma, tau_s), period_s_(period_s) {}
  void start(double t, Rng& rng) {
    gm_.start(rng);
    t0_ = t;
    v0_ = gm_.value();
    t1_ = t + period_s_;
    v1_ = period_s_ > 0.0 ? gm_.step(period_s_, rng) : v0_;
  }
  double at(double t, Rng& rng) {
    if (period_s_ <= 0.0) {  // step to t directly
      v0_ = gm_.step(t - t0_, rng);
      t0_ = t;
      return v0_;
    }
    for (int k = 0; k < 1000000 && t > t1_; ++k) {  // bounded: one knot per period
      t0_ = t1_;
      v0_ = v1_;
      t1_ += period_s_;
      v1_ = gm_.step(period_s_, rng);
    }
    const double f = std::clamp((t - t0_) / period_s_, 0.0, 1.0);
    return v0_ + f * (v1_ - v0_);
  }

 private:
  GaussMarkovProcess gm_;
  double period_s_;
  double t0_ = 0.0, t1_ = 0.0, v0_ = 0.0, v1_ = 0.0;
};
}  // namespace

std::vector<core::StampedPose> simulateOdometry(const std::vector<core::StampedPose>& groundtruth,
                                                const OdometryNoiseConfig& config, Rng& rng) {
  requireNonNegative(config.bias_translation_sigma_m, "bias_translation_sigma_m");
  requireNonNegative(config.bias_heading_sigma_deg, "bias_heading_sigma_deg");
  requireNonNegative(config.local_translation_noise_fraction, "local_translation_noise_fraction");
  requireNonNegative(config.local_heading_noise_deg_per_frame, "local_heading_noise_deg_per_frame");
  requirePositive(config.bias_translation_correlation_time_s, "bias_translation_correlation_time_s");
  requirePositive(config.bias_heading_correlation_time_s, "bias_heading_correlation_time_s");
  requirePositive(config.local_correlation_time_s, "local_correlation_time_s");
  requireNonNegative(config.bias_update_period_s, "bias_update_period_s");

  const double period = config.bias_update_period_s;
  KnottedProcess bx(config.bias_translation_sigma_m, config.bias_translation_correlation_time_s, period);
  KnottedProcess by(config.bias_translation_sigma_m, config.bias_translation_correlation_time_s, period);
  KnottedProcess bth(config.bias_heading_sigma_deg * kDegToRad, config.bias_heading_correlation_time_s, period);
  std::vector<core::StampedPose> odometry;
  odometry.reserve(groundtruth.size());
  if (groundtruth.empty()) return odometry;
  const double t_first = groundtruth.front().stamp;
  bx.start(t_first, rng);
  by.start(t_first, rng);
  bth.start(t_first, rng);
  double bias_x = bx.at(t_first, rng), bias_y = by.at(t_first, rng), bias_th = bth.at(t_first, rng);
  Eigen::Vector2d local = Eigen::Vector2d::Zero();  // r_i, world frame
  double local_yaw = 0.0;                           // r_theta,i
  const double sigma_yaw = config.local_heading_noise_deg_per_frame * kDegToRad;
  for (std::size_t i = 0; i < groundtruth.size(); ++i) {
    const core::Pose2& gt = groundtruth[i].pose;
    if (i > 0) {
      const double dt = groundtruth[i].stamp - groundtruth[i - 1].stamp;
      bias_x = bx.at(groundtruth[i].stamp, rng);
      bias_y = by.at(groundtruth[i].stamp, rng);
      bias_th = bth.at(groundtruth[i].stamp, rng);
      const double leak = std::exp(-std::max(0.0, dt) / config.local_correlation_time_s);
      const double d = (gt.translation() - groundtruth[i - 1].pose.translation()).norm();
      const double sigma_t = config.local_translation_noise_fraction * d;
      const Eigen::Vector2d n_vehicle = rng.normal2(sigma_t);
      local = leak * local + gt.rotation() * n_vehicle;
      local_yaw = leak * local_yaw + rng.normal(sigma_yaw);
    }
    core::StampedPose out;
    out.stamp = groundtruth[i].stamp;
    out.pose.x = gt.x + bias_x + local.x();
    out.pose.y = gt.y + bias_y + local.y();
    out.pose.yaw = core::normalizeAngle(gt.yaw + bias_th + local_yaw);
    odometry.push_back(out);
  }
  return odometry;
}

double positionRmse(const std::vector<core::StampedPose>& a, const std::vector<core::StampedPose>& b) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("positionRmse: pose lists differ in length (" + std::to_string(a.size()) +
                                " vs " + std::to_string(b.size()) + ")");
  }
  if (a.empty()) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sum += (a[i].pose.translation() - b[i].pose.translation()).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(a.size()));
}

}  // namespace lanegeo::sim
