// Opening a dataset directory: validated dataset.yaml, absolute paths of its files.
#pragma once

#include <optional>
#include <string>

#include "lanegeo/io/dataset_info.hpp"
#include "lanegeo/io/detection_reader.hpp"
#include "lanegeo/io/map_loader.hpp"

namespace lanegeo::io {

struct Dataset {
  std::string directory;    // as given
  DatasetInfo info;         // from dataset.yaml
  std::string map_path;     // directory / info.map, and so on
  std::string odometry_path;
  std::string detections_path;
  std::optional<std::string> groundtruth_path;
};

/// Checks that `directory` is a directory with a valid dataset.yaml whose files exist as
/// regular files inside it. Throws IoError naming the directory or file and the reason.
Dataset openDataset(const std::string& directory);

/// The dataset's map with its projection (other options from `base`).
MapData loadDatasetMap(const Dataset& dataset, MapLoadOptions base = {});

/// A streaming reader of the dataset's detections.
DetectionReader openDetections(const Dataset& dataset);

}  // namespace lanegeo::io
