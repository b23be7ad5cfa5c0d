// Drives over any lane map: route -> speed profile -> ground truth at frame_rate_hz ->
// odometry (biased prior) and detections (from the true pose).
#pragma once

#include <cstdint>

#include "lanegeo/io/map_data.hpp"
#include "lanegeo/sim/drive_config.hpp"
#include "lanegeo/sim/simulated_drive.hpp"

namespace lanegeo::sim {

/// Deterministic per seed: the same (map, config, seed) gives bit-identical output.
/// Throws std::invalid_argument when the map has no drivable lane, the start lane is not in
/// the map, or a config field is out of range (the message names the field).
SimulatedDrive simulateDrive(const io::MapData& map, const DriveConfig& config,
                             std::uint64_t seed);

/// Checks every field of `config`; throws std::invalid_argument naming the first bad one.
void validateDriveConfig(const DriveConfig& config);

}  // namespace lanegeo::sim
