#include "dataset_input.hpp"

#include <memory>

#include "lanegeo/io/detection_reader.hpp"
#include "lanegeo/io/tum.hpp"

namespace lanegeo::cli {

DatasetInput openDatasetInput(const std::string& directory) {
  DatasetInput in;
  in.dataset = io::openDataset(directory);
  in.map = io::loadDatasetMap(in.dataset);
  in.odometry = io::readTum(in.dataset.odometry_path);
  if (in.dataset.groundtruth_path) in.groundtruth = io::readTum(*in.dataset.groundtruth_path);
  return in;
}

eval::FrameSource detectionSource(const io::Dataset& dataset) {
  auto reader = std::make_shared<io::DetectionReader>(io::openDetections(dataset));
  return [reader](io::DetectionFrame& frame) { return reader->next(frame); };
}

}  // namespace lanegeo::cli
