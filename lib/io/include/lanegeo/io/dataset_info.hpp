// dataset.yaml: the metadata of one drive (dataset-format.md, "dataset.yaml").
#pragma once

#include <optional>
#include <string>

#include "lanegeo/io/projection.hpp"

namespace lanegeo::io {

inline constexpr const char* kDatasetFormat = "lanegeo-dataset/1";

struct DatasetInfo {
  std::string format = kDatasetFormat;  // must be "lanegeo-dataset/1"
  std::string name;                     // required, non-empty
  std::string map = "map.osm";          // file names relative to the dataset directory
  Projection projection;
  std::string odometry = "odometry.tum";
  std::string detections = "detections.jsonl";
  std::optional<std::string> groundtruth;  // optional
  double frame_rate_hz = 10.0;             // informative, > 0
};

/// Reads and validates dataset.yaml (format, required keys, types, relative file names
/// that stay inside the dataset directory). Throws IoError naming the file and key.
DatasetInfo readDatasetInfo(const std::string& path);

/// Validates (as the reader would) and writes dataset.yaml.
void writeDatasetInfo(const std::string& path, const DatasetInfo& info);

/// Throws IoError(file, key, ...) unless `name` is a relative path without `..`
/// components (it must not leave the dataset directory).
void validateDatasetFileName(const std::string& name, const std::string& file,
                             const std::string& key);

}  // namespace lanegeo::io
