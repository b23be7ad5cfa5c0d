// Lane-marking detections as a camera pipeline would report them, generated from the TRUE
// pose: the painted parts of the map markings inside the visible area, sampled about every
// point_spacing_m with Gaussian point noise, whole markings dropped, occlusion gaps, false
// positives (free ones and copies of real ones shifted sideways) and empty frames.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "lanegeo/io/detection_frame.hpp"
#include "lanegeo/io/map_data.hpp"
#include "lanegeo/sim/dash_pattern.hpp"
#include "lanegeo/sim/noise_config.hpp"
#include "lanegeo/sim/rng.hpp"

namespace lanegeo::sim {

enum class DropoutState : std::uint8_t;  // detector_envelope.hpp

/// A painted stretch of one map marking, by arc length along its polyline.
struct VisiblePiece {
  std::size_t marking_index = 0;  // into map.markings
  double s_begin_m = 0.0;
  double s_end_m = 0.0;
};

class DetectionSimulator {
 public:
  /// Keeps a reference to `map` (must outlive the simulator). Dash phases (where along a dashed
  /// line the first dash starts) are drawn once per marking from (seed, RngStream::DashPhase).
  /// Throws std::invalid_argument for an invalid config (naming the field).
  DetectionSimulator(const io::MapData& map, const DashPatternTable& dashes,
                     const DetectionNoiseConfig& config, std::uint64_t seed);

  /// Noise-free: painted parts inside x in [min_x, max_x], |y| <= max_abs_y at `true_pose`,
  /// ordered by marking index then arc length.
  std::vector<VisiblePiece> visiblePieces(const core::Pose2& true_pose) const;

  /// One frame of detections (vehicle frame), with all the noise of the config. With
  /// persistent dropouts (marking_drop_mean_run_frames > 1) every call advances the
  /// per-marking dropout chains: call it once per frame, in time order, from one thread.
  io::DetectionFrame detect(double stamp, const core::Pose2& true_pose, Rng& rng) const;

  /// The drive's empty-frame probability (drawn once when the config gives a range).
  double emptyFrameProbability() const { return empty_probability_; }

  double dashPhase(std::size_t marking_index) const { return phase_m_[marking_index]; }

  /// The map as extracted from aerial imagery: every Dashed marking replaced by one marking
  /// per painted dash (the very dashes `detect` reports, same phase; ids after the map's
  /// largest), other markings and the lanes unchanged. A dash's two ends are then landmarks
  /// along the road, which a continuous dashed line (as Lanelet2 draws it) does not give.
  io::MapData mapWithPaintedDashes() const;

 private:
  struct SegmentRef {
    std::uint32_t marking;
    std::uint32_t segment;
  };
  core::Polyline2 sample(std::size_t marking, double s0, double s1, const core::Pose2& pose) const;

  const io::MapData& map_;
  DetectionNoiseConfig config_;
  std::vector<std::vector<double>> cum_;  // per marking: arc lengths of its points
  std::vector<DashPattern> pattern_;      // per marking (dashed ones)
  std::vector<double> phase_m_;           // per marking
  double empty_probability_ = 0.0;
  mutable std::vector<DropoutState> dropout_;  // per marking: the dropout chain (see detect)
  double cell_m_ = 20.0;
  std::unordered_map<std::int64_t, std::vector<SegmentRef>> cells_;
};

}  // namespace lanegeo::sim
