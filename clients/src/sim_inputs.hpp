// Simulated inputs shared by `lanegeo sim` and `lanegeo eval`: drives over a map file, and
// the `sim:SCENARIO[:SEED]` dataset specs.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "lanegeo/io/projection.hpp"
#include "lanegeo/sim/simulated_drive.hpp"

namespace lanegeo::cli {

/// World origin written into the datasets of generated networks (their map is in local
/// metres; the origin only gives the lat/lon written next to local_x/local_y).
inline constexpr io::GeoPoint kGeneratedNetworkOrigin{49.0, 8.4};

struct MapDriveOptions {
  std::string map_path;                  // empty: no map drive
  io::GeoPoint origin{49.0, 8.4};        // UTM origin of the map's projection
  double length_km = 2.0;                // length of the drive
  std::string dashes = "urban";          // physical dashes of Dashed markings: urban | motorway
  double speed_limit_kmh = 50.0;         // on every lane (e.g. 22 for a slow drive)
  std::string noise = "default";         // noise profile (noise_profiles.hpp)
  bool aerial = false;                   // map as annotated on aerial imagery (see below)
};

/// Registers --map, --origin LAT,LON, --km, --dashes, --speed-kmh, --aerial on `cmd`.
void addMapDriveOptions(CLI::App& cmd, MapDriveOptions& options);

/// Loads the map (UTM projection at the origin) and simulates a drive over its lanes with
/// the noise profile `options.noise`. With `aerial` the drive's map is the aerial-style one:
/// every painted dash its own marking (the dashes the detections show), ends digitised with
/// sim::kAerialEndNoiseSigmaM of noise.
/// Throws io::IoError for a bad map, std::invalid_argument for bad options.
sim::SimulatedDrive simulateOverMap(const MapDriveOptions& options, std::uint64_t seed);
/// The same in two steps: the map once (io::IoError), then drives over it (many vehicles).
io::MapData loadDriveMap(const MapDriveOptions& options);
sim::SimulatedDrive simulateOverMap(const io::MapData& map, const MapDriveOptions& options, std::uint64_t seed);

/// "sim:SCENARIO[:SEED]" → {scenario, seed}; nullopt when `spec` does not start with
/// "sim:". Throws std::invalid_argument for a bad seed.
struct ScenarioSpec {
  std::string scenario;
  std::uint64_t seed = 0;
};
std::optional<ScenarioSpec> parseScenarioSpec(const std::string& spec);

/// "town-rural, urban, ...; add -hd ..." for help texts and errors.
std::string scenarioList();

/// "default, envelope, stress" for help texts.
std::string noiseProfileList();

/// `scenario` with the noise profile `noise` as its +NOISE suffix ("default": unchanged).
/// Throws std::invalid_argument when the name already has another profile.
std::string withNoiseProfile(const std::string& scenario, const std::string& noise);

}  // namespace lanegeo::cli
