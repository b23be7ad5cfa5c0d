// Binds the method (core::Localizer with a preset or explicit config) to the offline
// runner: a FrameStep per run, each with its own Localizer and seeded engine, all sharing
// one immutable LaneMap per distinct map configuration.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "lanegeo/core/lane_map.hpp"
#include "lanegeo/core/localizer.hpp"
#include "lanegeo/eval/drive_evaluation.hpp"
#include "lanegeo/eval/offline_runner.hpp"

namespace lanegeo::eval {

/// The presets in the paper's column order (core::presetNames()).
std::vector<std::string> methodPresetNames();
/// "nn, dcsac, ..." for help texts and errors.
std::string methodPresetList();

/// The FrameRecord of one Localizer estimate (has_pose, pose, S_i, Φ_i, counts, ΔT*, state).
FrameRecord toFrameRecord(const core::Estimate& estimate);

class LocalizerSteps {
 public:
  /// Keeps a copy of the map's markings; the LaneMap is built on first use.
  explicit LocalizerSteps(std::vector<core::MapMarking> markings);

  /// A fresh step running `config` (engine seed 1 unless given). Throws
  /// std::invalid_argument for an invalid config.
  FrameStep make(const core::LocalizerConfig& config) const;
  FrameStep make(const core::LocalizerConfig& config, std::uint64_t seed) const;
  /// A fresh step running the preset `name` (optionally with another engine seed). Throws
  /// std::invalid_argument naming the known presets for an unknown name.
  FrameStep make(const std::string& preset) const;
  FrameStep make(const std::string& preset, std::uint64_t seed) const;
  /// make(preset) as a StepFactory for evaluateDrive (shares this object: keep it alive).
  StepFactory factory() const;

 private:
  std::shared_ptr<const core::LaneMap> mapFor(const core::LaneMapConfig& config) const;

  std::vector<core::MapMarking> markings_;
  mutable std::mutex mutex_;  // guards maps_ (steps may be made from several threads)
  mutable std::vector<std::pair<core::LaneMapConfig, std::shared_ptr<const core::LaneMap>>> maps_;
};

}  // namespace lanegeo::eval
