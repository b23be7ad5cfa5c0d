#include "lanegeo/sim/scenarios.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "lanegeo/sim/detection_model.hpp"
#include "lanegeo/sim/drive_simulator.hpp"
#include "lanegeo/sim/map_digitising.hpp"
#include "lanegeo/sim/network_generator.hpp"
#include "lanegeo/sim/noise_profiles.hpp"

namespace lanegeo::sim {
namespace {
enum class StartOn { Rural, Motorway, Anywhere };

struct ScenarioDef {
  const char* name;
  bool town, rural, motorway;
  double length_km;
  StartOn start;
};

// The paper's sessions: 1-2 town + rural (7.1 / 5.5 km), 3 urban (6.6 km), 4 rural (0.7 km).
constexpr ScenarioDef kScenarios[] = {
    {"town-rural", true, true, false, 7.0, StartOn::Rural},
    {"urban", true, false, false, 6.0, StartOn::Anywhere},
    {"rural", false, true, false, 0.7, StartOn::Rural},
    {"motorway", false, false, true, 5.0, StartOn::Motorway},
};

/// BASE[-STYLE][+NOISE] split into its parts (the style and noise may be empty).
struct ScenarioName {
  std::string base, style, noise;
};

ScenarioName splitName(const std::string& name) {
  ScenarioName n;
  const auto plus = name.find('+');
  n.base = name.substr(0, plus);
  if (plus != std::string::npos) n.noise = name.substr(plus + 1);
  for (const char* style : {"hd", "aerial"}) {
    const std::string suffix = std::string("-") + style;
    if (n.base.size() > suffix.size() &&
        n.base.compare(n.base.size() - suffix.size(), suffix.size(), suffix) == 0) {
      n.base.resize(n.base.size() - suffix.size());
      n.style = style;
      break;
    }
  }
  return n;
}

const ScenarioDef& find(const std::string& name) {
  for (const ScenarioDef& d : kScenarios) {
    if (name == d.name) return d;
  }
  std::string valid;
  for (const ScenarioDef& d : kScenarios) valid += (valid.empty() ? "" : ", ") + std::string(d.name);
  throw std::invalid_argument("unknown scenario '" + name + "'; valid scenarios: " + valid +
                              " (each with an optional -hd or -aerial and +NOISE suffix)");
}
}  // namespace

std::vector<std::string> scenarioNames() {
  std::vector<std::string> names;
  for (const ScenarioDef& d : kScenarios) names.emplace_back(d.name);
  return names;
}

std::string scenarioNameSyntax() {
  std::string names;
  for (const ScenarioDef& d : kScenarios) names += (names.empty() ? "" : ", ") + std::string(d.name);
  return names + "; add -hd (dashed lines whole, as Lanelet2) or -aerial (dash ends digitised, "
                 "0.1 m noise) and +envelope or +stress (noise profile), e.g. urban-hd+envelope";
}

ScenarioSetup scenarioSetup(const std::string& full_name) {
  const ScenarioName name = splitName(full_name);
  const ScenarioDef& d = find(name.base);
  ScenarioSetup s;
  if (name.style == "hd") s.network.map_painted_dashes = false;
  if (name.style == "aerial") s.network.map_end_noise_sigma_m = kAerialEndNoiseSigmaM;
  if (!name.noise.empty()) s.drive.noise = noiseProfile(name.noise);
  s.network.town.enabled = d.town;
  s.network.rural.enabled = d.rural;
  s.network.motorway.enabled = d.motorway;
  s.drive.route.length_km = d.length_km;
  return s;
}

SimulatedDrive simulateScenario(const std::string& name, std::uint64_t seed) {
  return simulateScenario(name, seed, ScenarioOptions{});
}

SimulatedDrive simulateScenario(const std::string& name, std::uint64_t seed,
                                const ScenarioOptions& options) {
  const ScenarioDef& d = find(splitName(name).base);
  ScenarioSetup setup = scenarioSetup(name);
  if (options.length_km > 0.0) setup.drive.route.length_km = options.length_km;
  GeneratedNetwork net = buildNetwork(setup.network, seed);
  setup.drive.dash_patterns = net.dash_patterns;
  setup.drive.lane_speed_limits_mps = net.lane_speed_limits_mps;
  if (options.speed_limit_kmh > 0.0) {
    const double cap_mps = options.speed_limit_kmh / 3.6;
    for (auto& [lane, limit] : setup.drive.lane_speed_limits_mps) limit = std::min(limit, cap_mps);
    setup.drive.speed.default_speed_limit_mps = std::min(setup.drive.speed.default_speed_limit_mps, cap_mps);
  }
  if (d.start == StartOn::Rural && !net.rural_lane_ids.empty()) {
    setup.drive.route.start_lane_id = net.rural_lane_ids.front();
  } else if (d.start == StartOn::Motorway && net.motorway_lane_ids.size() >= 3) {
    setup.drive.route.start_lane_id = net.motorway_lane_ids[2];  // middle lane, first carriageway
  }
  if (options.drive_seed > 0 && setup.network.map_painted_dashes) {
    throw std::invalid_argument("scenario '" + name + "': another drive over the same map (drive seed " +
                                std::to_string(options.drive_seed) + ") needs the -hd style (the map's dashes " +
                                "lie where the drive's seed paints them)");
  }
  SimulatedDrive drive = simulateDrive(net.map, setup.drive, options.drive_seed > 0 ? options.drive_seed : seed);
  drive.name = name;
  if (setup.network.map_painted_dashes) {  // the same seed: the dashes the detections show
    const DetectionSimulator detector(drive.map, setup.drive.dash_patterns,
                                      setup.drive.noise.detections, seed);
    io::MapData painted = detector.mapWithPaintedDashes();
    drive.map = withHandDigitisedMarkings(std::move(painted), DigitisingConfig{setup.network.map_end_noise_sigma_m}, seed);
  }
  return drive;
}

}  // namespace lanegeo::sim
