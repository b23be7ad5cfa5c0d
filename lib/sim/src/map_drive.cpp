#include "lanegeo/sim/map_drive.hpp"

#include <cmath>
#include <stdexcept>

#include "lanegeo/sim/detection_model.hpp"
#include "lanegeo/sim/drive_simulator.hpp"
#include "lanegeo/sim/map_digitising.hpp"
#include "lanegeo/sim/noise_profiles.hpp"
#include "lanegeo/sim/scenarios.hpp"

namespace lanegeo::sim {

SimulatedDrive simulateMapDrive(const io::MapData& map, const MapDriveSpec& spec, std::uint64_t seed) {
  if (!(spec.speed_limit_kmh > 0.0) || !std::isfinite(spec.speed_limit_kmh))
    throw std::invalid_argument("map drive: speed_limit_kmh must be > 0, got " + std::to_string(spec.speed_limit_kmh));
  DriveConfig drive;
  drive.route.length_km = spec.length_km;
  drive.dash_patterns.fallback = spec.motorway_dashes ? kMotorwayDashes : kUrbanDashes;
  drive.speed.default_speed_limit_mps = spec.speed_limit_kmh / 3.6;
  drive.noise = noiseProfile(spec.noise);
  SimulatedDrive out = simulateDrive(map, drive, seed);
  if (spec.aerial) {  // the same seed: the dashes the detections show
    const DetectionSimulator detector(out.map, drive.dash_patterns, drive.noise.detections, seed);
    out.map = withHandDigitisedMarkings(detector.mapWithPaintedDashes(), DigitisingConfig{kAerialEndNoiseSigmaM}, seed);
  }
  for (const auto& w : map.warnings) out.warnings.push_back("map: " + w);
  return out;
}

}  // namespace lanegeo::sim
