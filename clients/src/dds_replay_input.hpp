// The inputs `lanegeo replay` and `lanegeo bench dds` publish: a dataset directory
// (dataset-format.md; detections streamed from the file) or a `sim:SCENARIO[:SEED]` drive.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lanegeo/core/se2.hpp"
#include "lanegeo/io/detection_frame.hpp"
#include "lanegeo/io/tum.hpp"
#include "lanegeo/sim/simulated_drive.hpp"

namespace lanegeo::cli {

struct ReplayInput {
  std::string name;                          // dataset name or the sim spec
  std::vector<io::TumRecord> odometry;       // the prior, time-ordered, as read
  std::function<bool(io::DetectionFrame&)> next_frame;  // false at the end
};

/// Opens `spec`: "sim:SCENARIO[:SEED]" simulates the scenario, anything else is a dataset
/// directory. Throws io::IoError (bad dataset, naming file and line) or
/// std::invalid_argument (bad spec).
ReplayInput openReplayInput(const std::string& spec);
/// A simulated drive already in memory, streamed from it (lanegeo fleet-sim: one per vehicle).
ReplayInput replayInputOf(std::shared_ptr<const sim::SimulatedDrive> drive, const std::string& name);

}  // namespace lanegeo::cli
