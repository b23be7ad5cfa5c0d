#include "sim_inputs.hpp"

#include <stdexcept>

#include "lanegeo/io/map_loader.hpp"
#include "lanegeo/sim/map_drive.hpp"
#include "lanegeo/sim/noise_profiles.hpp"
#include "lanegeo/sim/scenarios.hpp"

namespace lanegeo::cli {
namespace {

io::GeoPoint parseOrigin(const std::string& text) {
  const auto comma = text.find(',');
  if (comma == std::string::npos)
    throw std::invalid_argument("--origin: expected LAT,LON, got '" + text + "'");
  try {
    std::size_t used_lat = 0, used_lon = 0;
    const std::string lat_text = text.substr(0, comma), lon_text = text.substr(comma + 1);
    const double lat = std::stod(lat_text, &used_lat);
    const double lon = std::stod(lon_text, &used_lon);
    if (used_lat != lat_text.size() || used_lon != lon_text.size())
      throw std::invalid_argument("trailing characters");
    return {lat, lon};
  } catch (const std::exception&) {
    throw std::invalid_argument("--origin: expected LAT,LON in degrees, got '" + text + "'");
  }
}

}  // namespace

void addMapDriveOptions(CLI::App& cmd, MapDriveOptions& o) {
  cmd.add_option("--map", o.map_path, "Drive over this map file (OSM/Lanelet2 or GeoJSON)");
  cmd.add_option_function<std::string>(
         "--origin", [&o](const std::string& s) { o.origin = parseOrigin(s); },
         "UTM origin LAT,LON of the map (default 49.0,8.4)")
      ->needs("--map");
  cmd.add_option("--km", o.length_km, "Length of the drive (km; a scenario: a cut of it)")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--dashes", o.dashes, "Dash pattern of dashed markings on --map")
      ->check(CLI::IsMember({"urban", "motorway"}))
      ->needs("--map");
  cmd.add_option("--speed-kmh", o.speed_limit_kmh,
                 "Speed limit on every lane of --map (a scenario: the cap on its lanes)")
      ->check(CLI::PositiveNumber);
  cmd.add_flag("--aerial", o.aerial,
               "Map of the drive as annotated on aerial imagery: every dash its own marking, "
               "ends digitised with 0.1 m noise (default: the map as loaded)")
      ->needs("--map");
}

sim::SimulatedDrive simulateOverMap(const MapDriveOptions& o, std::uint64_t seed) {
  return simulateOverMap(loadDriveMap(o), o, seed);
}

io::MapData loadDriveMap(const MapDriveOptions& o) {
  io::MapLoadOptions load;
  load.projection = {io::Projection::Type::Utm, o.origin};
  return io::loadMap(o.map_path, load);
}

sim::SimulatedDrive simulateOverMap(const io::MapData& map, const MapDriveOptions& o, std::uint64_t seed) {
  sim::MapDriveSpec spec;
  spec.length_km = o.length_km;
  spec.motorway_dashes = o.dashes == "motorway";
  spec.speed_limit_kmh = o.speed_limit_kmh;
  spec.noise = o.noise;
  spec.aerial = o.aerial;
  return sim::simulateMapDrive(map, spec, seed);
}

std::optional<ScenarioSpec> parseScenarioSpec(const std::string& spec) {
  const std::string prefix = "sim:";
  if (spec.rfind(prefix, 0) != 0) return std::nullopt;
  ScenarioSpec out;
  out.seed = sim::kDefaultScenarioSeed;
  const std::string rest = spec.substr(prefix.size());
  const auto colon = rest.find(':');
  out.scenario = rest.substr(0, colon);
  if (colon != std::string::npos) {
    const std::string seed_text = rest.substr(colon + 1);
    if (seed_text.empty() || seed_text.find_first_not_of("0123456789") != std::string::npos)
      throw std::invalid_argument("'" + spec + "': the seed must be a non-negative integer");
    out.seed = std::stoull(seed_text);
  }
  return out;
}

std::string scenarioList() { return sim::scenarioNameSyntax(); }

std::string noiseProfileList() {
  std::string s;
  for (const auto& n : sim::noiseProfileNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string withNoiseProfile(const std::string& scenario, const std::string& noise) {
  if (noise == "default") return scenario;
  const auto plus = scenario.find('+');
  if (plus != std::string::npos) {
    if (scenario.substr(plus + 1) == noise) return scenario;
    throw std::invalid_argument("'" + scenario + "' already names a noise profile; --noise " +
                                noise + " contradicts it");
  }
  return scenario + "+" + noise;
}

}  // namespace lanegeo::cli
