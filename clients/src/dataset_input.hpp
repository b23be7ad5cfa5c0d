// A dataset directory opened for the offline commands: metadata, map, odometry and (if
// present) ground truth in memory, detections streamed from the file on demand.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lanegeo/core/marking.hpp"
#include "lanegeo/eval/offline_runner.hpp"
#include "lanegeo/io/dataset.hpp"

namespace lanegeo::cli {

struct DatasetInput {
  io::Dataset dataset;
  io::MapData map;
  std::vector<core::StampedPose> odometry;
  std::optional<std::vector<core::StampedPose>> groundtruth;
};

/// Opens and reads everything but the detections. Throws io::IoError naming the file (and
/// line) on a bad dataset.
DatasetInput openDatasetInput(const std::string& directory);

/// A fresh streaming source over the dataset's detections.jsonl (throws io::IoError with
/// file:line on a bad line while reading).
eval::FrameSource detectionSource(const io::Dataset& dataset);

}  // namespace lanegeo::cli
