// The window graph's robust losses that Ceres does not have (window_graph.hpp).
#pragma once

#include <ceres/loss_function.h>

namespace lanegeo::core {

/// Dynamic covariance scaling (Agarwal et al. 2013) as a Ceres loss on s = ‖r‖²:
/// the residual is scaled by min(1, 2Φ / (Φ + s)); the M-estimator whose IRLS weight ρ'(s)
/// equals that scale squared is ρ(s) = s for s ≤ Φ, 3Φ - 4Φ² / (Φ + s) above.
class DcsLoss final : public ceres::LossFunction {
 public:
  explicit DcsLoss(double phi) : phi_(phi) {}
  void Evaluate(double s, double rho[3]) const override;

 private:
  double phi_;
};

/// ρ(s) = w s with a weight the caller changes between solves (GNC-TLS outer loop).
class WeightedLoss final : public ceres::LossFunction {
 public:
  explicit WeightedLoss(const double* weight) : weight_(weight) {}
  void Evaluate(double s, double rho[3]) const override {
    rho[0] = *weight_ * s;
    rho[1] = *weight_;
    rho[2] = 0.0;
  }

 private:
  const double* weight_;
};

}  // namespace lanegeo::core
