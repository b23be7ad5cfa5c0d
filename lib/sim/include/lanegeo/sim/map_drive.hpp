// A drive over a loaded lane map (a Lanelet2 or GeoJSON file read by lib/io), as
// `lanegeo sim --map` and the regressions over the shared maps make it: one speed limit on
// every lane, one dash pattern, a noise profile, and optionally the aerial-style map.
#pragma once

#include <cstdint>
#include <string>

#include "lanegeo/io/map_data.hpp"
#include "lanegeo/sim/simulated_drive.hpp"

namespace lanegeo::sim {

struct MapDriveSpec {
  double length_km = 2.0;         // length of the drive (km)
  bool motorway_dashes = false;   // 6 m / 12 m dashes instead of the urban 3 m / 6 m
  double speed_limit_kmh = 50.0;  // on every lane (e.g. 22 for a slow drive)
  std::string noise = "default";  // noise profile (noise_profiles.hpp)
  // The drive's map as annotated on aerial imagery: every painted dash its own marking (the
  // dashes the detections show), ends digitised with kAerialEndNoiseSigmaM of noise.
  bool aerial = false;
};

/// Throws std::invalid_argument for a bad spec (unknown noise profile, bad numbers) or a map
/// with no drivable lane.
SimulatedDrive simulateMapDrive(const io::MapData& map, const MapDriveSpec& spec, std::uint64_t seed);

}  // namespace lanegeo::sim
