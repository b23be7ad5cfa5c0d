// Repeated observations of one map feature (ours, not in the paper). A map end is drawn
// with some error (digitising: about 0.1 m on aerial imagery), and that error is the same
// every time the end is seen: at 50 km/h a dash end stays in view for about 2 s, 20 frames.
// Counted as 20 independent measurements, its error would be believed 20 times smaller than
// it is (the along-track σ came out 1.5-2x too small on aerial-style maps). The j-th frame
// in a row that matches the same map end therefore gets j·σ_map² of map variance in the
// published covariance (MarkingEndConfig::position_sigma_m): the information of a run of K
// frames grows like the harmonic number H_K (≈ ln K + 0.58), not like K.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace lanegeo::core {

class RepeatedObservations {
 public:
  /// `memory_s`: a feature not seen for longer starts a new run.
  explicit RepeatedObservations(double memory_s = 3.0) : memory_s_(memory_s) {}

  /// Forgets the runs that ended before stamp - memory_s (call once per frame; the loop is
  /// bounded by the features seen within the memory).
  void beginFrame(double stamp);
  /// Frames in the current run of the feature at `position` (world, exact map coordinates),
  /// this one included (1 for a first sighting). At most once per frame and feature.
  std::size_t observe(const Eigen::Vector2d& position, double stamp);
  void clear() { runs_.clear(); }
  std::size_t features() const { return runs_.size(); }

 private:
  struct Run {
    std::uint64_t key = 0;  // of the feature's position (bit-exact)
    std::size_t frames = 0;
    double last_stamp = 0.0;
  };
  double memory_s_;
  std::vector<Run> runs_;
};

}  // namespace lanegeo::core
