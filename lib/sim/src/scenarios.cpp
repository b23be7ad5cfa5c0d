#include "lanegeo/sim/scenarios.hpp"

#include <stdexcept>
#include <utility>

#include "lanegeo/sim/detection_model.hpp"
#include "lanegeo/sim/drive_simulator.hpp"
#include "lanegeo/sim/network_generator.hpp"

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

const ScenarioDef& find(const std::string& name) {
  for (const ScenarioDef& d : kScenarios) {
    if (name == d.name) return d;
  }
  std::string valid;
  for (const ScenarioDef& d : kScenarios) valid += (valid.empty() ? "" : ", ") + std::string(d.name);
  throw std::invalid_argument("unknown scenario '" + name + "'; valid scenarios: " + valid);
}
}  // namespace

std::vector<std::string> scenarioNames() {
  std::vector<std::string> names;
  for (const ScenarioDef& d : kScenarios) names.emplace_back(d.name);
  return names;
}

ScenarioSetup scenarioSetup(const std::string& name) {
  const ScenarioDef& d = find(name);
  ScenarioSetup s;
  s.network.town.enabled = d.town;
  s.network.rural.enabled = d.rural;
  s.network.motorway.enabled = d.motorway;
  s.drive.route.length_km = d.length_km;
  return s;
}

SimulatedDrive simulateScenario(const std::string& name, std::uint64_t seed) {
  const ScenarioDef& d = find(name);
  ScenarioSetup setup = scenarioSetup(name);
  GeneratedNetwork net = buildNetwork(setup.network, seed);
  setup.drive.dash_patterns = net.dash_patterns;
  setup.drive.lane_speed_limits_mps = net.lane_speed_limits_mps;
  if (d.start == StartOn::Rural && !net.rural_lane_ids.empty()) {
    setup.drive.route.start_lane_id = net.rural_lane_ids.front();
  } else if (d.start == StartOn::Motorway && net.motorway_lane_ids.size() >= 3) {
    setup.drive.route.start_lane_id = net.motorway_lane_ids[2];  // middle lane, first carriageway
  }
  SimulatedDrive drive = simulateDrive(net.map, setup.drive, seed);
  drive.name = name;
  if (setup.network.map_painted_dashes) {  // the same seed: the dashes the detections show
    const DetectionSimulator detector(drive.map, setup.drive.dash_patterns,
                                      setup.drive.noise.detections, seed);
    io::MapData painted = detector.mapWithPaintedDashes();
    drive.map = std::move(painted);
  }
  return drive;
}

}  // namespace lanegeo::sim
