// Dynamic covariance adjustment (paper Sec. V).
//   Eq. 9:  Σ_i = Ψ(ΔT_{i-W}, ..., ΔT_i): each correction ΔT_j applied to the origin of the
//           sensor frame gives the pose p_j = (x_j, y_j, θ_j); Σ_i is their sample
//           covariance (denominator n - 1). Lanegeo's Ψ raises each diagonal entry to at
//           least its floor (adding a non-negative diagonal keeps Σ_i positive
//           semi-definite), and returns the initial covariance while fewer than
//           min_samples corrections are known.
//   Eq. 10: f(d) = R(θ) d + t maps a detection d from the sensor frame.
//   Eq. 11: J = ∂f/∂(x, y, θ) = [1 0 -x_d sinθ - y_d cosθ;  0 1  x_d cosθ - y_d sinθ].
//           (The paper prints +y_d sinθ in the last entry; the derivative of
//           x_d sinθ + y_d cosθ is x_d cosθ - y_d sinθ, which is what is used here and
//           what the finite-difference test checks.)
//   Eq. 12: Σ_ik = J Σ_i Jᵀ, and Ω_ik = Σ_ik⁻¹ after adding the detector noise σ_d² I.
//   World frame: ΔT = (Δx, Δy, Δθ) is a correction in the frame of the predicted pose
//           x̄ = (t̄, θ̄) (Eq. 9's sensor frame), so the detection lands at
//           w = t̄ + R(θ̄) f(d) with f of Eq. 10 at ΔT: ∂w/∂ΔT = R(θ̄) J and
//           Σ_ik(world) = R(θ̄) J Σ_i Jᵀ R(θ̄)ᵀ + σ_d² I. The rotation is θ̄'s, not the
//           corrected θ̄ + Δθ: J already holds the Δθ part (evaluated at θ = Δθ).
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "lanegeo/core/se2.hpp"
#include "lanegeo/core/slot_ring.hpp"

namespace lanegeo::core {

struct CovarianceConfig {
  bool enabled = true;              // false: every landmark gets fixed_sigma_m
  // W of Eq. 9 (frames). 10 frames = 1 s at 10 Hz: long enough for a meaningful spread
  // (≥ 3 DoF need ≥ 4 samples), short enough that one aliasing jump stops inflating Σ
  // after a second, which is also roughly one sliding-window length.
  std::size_t window_frames = 10;
  std::size_t min_samples = 3;      // below: Σ_i = initial covariance
  double floor_sigma_xy_m = 0.03;   // floor of the x and y standard deviation (m)
  double floor_sigma_yaw_rad = 0.003;  // floor of the yaw standard deviation (rad)
  double initial_sigma_xy_m = 0.5;     // while the window fills (m)
  double initial_sigma_yaw_rad = 0.02; // while the window fills (rad)
  double detection_sigma_m = 0.05;     // detector point noise added to Σ_ik (m)
  double fixed_sigma_m = 0.10;         // landmark sigma when adjustment is disabled (m)
  // Map error of a short map marking (a dash, a short piece of line: at most
  // LaneMapConfig::max_dash_length_m long, placed by its two clicked ends), in the published
  // covariance only: such a marking drawn off by this much (m, across it) is off by the same
  // for every point and frame matched to it, one offset per marking in the window
  // (GraphLandmark::map_offset_sigma_m). A long line is drawn along its length (many
  // vertices), its error not one offset: none. 0.08 m: about the middle of a dash whose
  // ends are digitised with 0.1 m (0.1 / √2 = 0.07), measured on the multi-seed regression,
  // 0.07-0.10 (README.md, "the sandwich"). 0: none.
  double map_line_sigma_m = 0.08;
};

/// The last W corrections ΔT and their covariance Ψ (Eq. 9).
class CorrectionWindow {
 public:
  void push(const Pose2& correction, std::size_t window_frames);
  void clear() { corrections_.clear(); }
  std::size_t size() const { return corrections_.size(); }
  const SlotRing<Pose2>& corrections() const { return corrections_; }  // oldest first
  /// Eq. 9 with floor and fill value as described above (sensor frame, x y θ order).
  Eigen::Matrix3d covariance(const CovarianceConfig& config) const;

 private:
  SlotRing<Pose2> corrections_;  // no allocation per push once full
};

/// Eq. 11 at detection d (sensor frame, m) and yaw θ (rad).
Eigen::Matrix<double, 2, 3> detectionJacobian(const Eigen::Vector2d& d, double theta);

/// Eq. 12 plus detector noise: J Σ Jᵀ + σ_d² I (sensor frame, m²).
Eigen::Matrix2d propagateCovariance(const Eigen::Vector2d& d, double theta,
                                    const Eigen::Matrix3d& sigma_i, double detection_sigma_m);

/// Σ_ik in the world frame (m²) of detection d (sensor frame, m) when the predicted pose has
/// yaw `predicted_yaw` (rad) and the association's correction is `correction` (ΔT in the
/// predicted pose's frame, Σ_i its covariance): R(θ̄) (J Σ_i Jᵀ) R(θ̄)ᵀ + σ_d² I, J at Δθ.
Eigen::Matrix2d worldLandmarkCovariance(double predicted_yaw, const Pose2& correction,
                                        const Eigen::Vector2d& d, const Eigen::Matrix3d& sigma_i,
                                        double detection_sigma_m);

}  // namespace lanegeo::core
