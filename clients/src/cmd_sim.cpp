// `lanegeo sim`: simulates a drive (a named scenario, or a drive over a map file) with a
// noise profile and writes it as a dataset directory (shared/docs/dataset-format.md).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "lanegeo/io/dataset_info.hpp"
#include "lanegeo/io/detection_writer.hpp"
#include "lanegeo/io/io_error.hpp"
#include "lanegeo/io/map_loader.hpp"
#include "lanegeo/io/map_writer.hpp"
#include "lanegeo/io/tum.hpp"
#include "lanegeo/sim/drive_simulator.hpp"
#include "lanegeo/sim/noise_profiles.hpp"
#include "lanegeo/sim/scenarios.hpp"
#include "sim_inputs.hpp"

namespace lanegeo::cli {
namespace {

struct SimOptions {
  std::string scenario;
  std::uint64_t seed = sim::kDefaultScenarioSeed;
  std::string out_dir;
  MapDriveOptions map_drive;
  bool length_given = false;  // --km / --speed-kmh on the command line: they also cut or
  bool speed_given = false;   //   slow down a named scenario
};

/// Writes `drive` as a dataset: map.osm (local projection: local_x/local_y, lat/lon from
/// `origin`), odometry.tum, groundtruth.tum, detections.jsonl, dataset.yaml.
void writeDataset(const sim::SimulatedDrive& drive, const std::string& name,
                  const io::GeoPoint& origin, const std::string& dir) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  io::DatasetInfo info;
  info.name = name;
  info.map = "map.osm";
  info.projection = {io::Projection::Type::Local, origin};
  info.odometry = "odometry.tum";
  info.detections = "detections.jsonl";
  info.groundtruth = "groundtruth.tum";
  info.frame_rate_hz = 10.0;
  const fs::path d(dir);
  io::writeMap((d / info.map).string(), drive.map, {info.projection, io::MapFormat::Osm});
  io::writeTum((d / info.odometry).string(), drive.odometry);
  io::writeTum((d / *info.groundtruth).string(), drive.groundtruth);
  io::DetectionWriter detections((d / info.detections).string());
  for (const auto& f : drive.detections) detections.write(f);
  detections.close();
  io::writeDatasetInfo((d / "dataset.yaml").string(), info);  // last: marks it complete
}

void runSim(const SimOptions& o) {
  if (o.scenario.empty() == o.map_drive.map_path.empty()) {
    std::cerr << "lanegeo sim: give either a SCENARIO (" << scenarioList()
              << ") or --map FILE\n";
    throw CliExit{2};
  }
  sim::SimulatedDrive drive;
  std::string name;
  io::GeoPoint origin = kGeneratedNetworkOrigin;
  try {
    if (!o.scenario.empty()) {
      const std::string scenario = withNoiseProfile(o.scenario, o.map_drive.noise);
      sim::ScenarioOptions options;
      if (o.length_given) options.length_km = o.map_drive.length_km;
      if (o.speed_given) options.speed_limit_kmh = o.map_drive.speed_limit_kmh;
      drive = sim::simulateScenario(scenario, o.seed, options);
      name = scenario + "-" + std::to_string(o.seed);
    } else {
      drive = simulateOverMap(o.map_drive, o.seed);
      origin = o.map_drive.origin;
      name = std::filesystem::path(o.map_drive.map_path).stem().string() + "-" +
             std::to_string(o.seed);
    }
  } catch (const io::IoError& e) {
    std::cerr << "lanegeo sim: " << e.what() << "\n";
    throw CliExit{2};
  } catch (const std::invalid_argument& e) {
    std::cerr << "lanegeo sim: " << e.what() << "\n";
    throw CliExit{2};
  }
  writeDataset(drive, name, origin, o.out_dir);
  for (const auto& w : drive.warnings) std::cerr << "lanegeo sim: warning: " << w << "\n";
  std::cout << "wrote " << o.out_dir << ": " << name << ", " << drive.groundtruth.size()
            << " frames, " << drive.driven_length_m / 1000.0 << " km driven, "
            << std::lround(100.0 * drive.marked_length_m / std::max(1.0, drive.driven_length_m))
            << " % of it along painted markings"
            << (drive.stopped_early ? " (stopped early: the lane graph ended)" : "") << "\n";
}

}  // namespace

void addSimCommand(CLI::App& app) {
  auto opts = std::make_shared<SimOptions>();
  auto* cmd = app.add_subcommand(
      "sim", "Simulate a drive and write it as a dataset directory (dataset-format.md)");
  cmd->add_option("scenario", opts->scenario, "Scenario: " + scenarioList());
  cmd->add_option("--seed", opts->seed, "Random seed (deterministic output per seed)");
  cmd->add_option("--out", opts->out_dir, "Dataset directory to write")->required();
  cmd->add_option("--noise", opts->map_drive.noise,
                  "Noise profile: " + noiseProfileList() + " (same as a +NOISE suffix)")
      ->check(CLI::IsMember(sim::noiseProfileNames()))
      ->capture_default_str();
  addMapDriveOptions(*cmd, opts->map_drive);
  cmd->callback([opts, cmd] {
    opts->length_given = cmd->count("--km") > 0;
    opts->speed_given = cmd->count("--speed-kmh") > 0;
    runSim(*opts);
  });
}

}  // namespace lanegeo::cli
