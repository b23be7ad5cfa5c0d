#include "dds_replay_input.hpp"

#include <memory>

#include "lanegeo/io/dataset.hpp"
#include "lanegeo/io/tum.hpp"
#include "lanegeo/sim/scenarios.hpp"
#include "sim_inputs.hpp"

namespace lanegeo::cli {

ReplayInput replayInputOf(std::shared_ptr<const sim::SimulatedDrive> drive, const std::string& name) {
  ReplayInput input;
  input.name = name;
  input.odometry.reserve(drive->odometry.size());
  for (const auto& pose : drive->odometry) input.odometry.push_back(io::tumRecordOf(pose));
  auto index = std::make_shared<std::size_t>(0);
  input.next_frame = [drive, index](io::DetectionFrame& frame) {
    if (*index >= drive->detections.size()) return false;
    frame = drive->detections[(*index)++];
    return true;
  };
  return input;
}

ReplayInput openReplayInput(const std::string& spec) {
  ReplayInput input;
  if (const auto scenario = parseScenarioSpec(spec)) {
    return replayInputOf(std::make_shared<const sim::SimulatedDrive>(
                             sim::simulateScenario(scenario->scenario, scenario->seed)),
                         spec);
  }
  const io::Dataset dataset = io::openDataset(spec);
  input.name = dataset.info.name;
  input.odometry = io::readTumRecords(dataset.odometry_path);
  auto reader = std::make_shared<io::DetectionReader>(io::openDetections(dataset));
  input.next_frame = [reader](io::DetectionFrame& frame) { return reader->next(frame); };
  return input;
}

}  // namespace lanegeo::cli
