#include "lanegeo/io/dataset.hpp"

#include <filesystem>

#include "lanegeo/io/io_error.hpp"

namespace lanegeo::io {
namespace {

namespace fs = std::filesystem;

/// directory / name, checked to be a regular file that resolves inside the directory (a
/// symlink pointing out of it is refused like a `..` in the name).
std::string resolve(const fs::path& directory, const std::string& name, const std::string& yaml,
                    const std::string& key) {
  validateDatasetFileName(name, yaml, key);
  const fs::path path = directory / name;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw IoError(yaml, key, "file '" + path.string() + "' does not exist or is not a file");
  }
  const fs::path real_dir = fs::weakly_canonical(directory, ec);
  const fs::path real_file = fs::weakly_canonical(path, ec);
  const auto mismatch = std::mismatch(real_dir.begin(), real_dir.end(), real_file.begin(),
                                      real_file.end());
  if (ec || mismatch.first != real_dir.end()) {
    throw IoError(yaml, key, "'" + name + "' resolves outside the dataset directory");
  }
  return path.string();
}

}  // namespace

Dataset openDataset(const std::string& directory) {
  std::error_code ec;
  if (!fs::is_directory(directory, ec)) {
    throw IoError(directory, "", "not a dataset directory (does not exist or is not a directory)");
  }
  const fs::path dir(directory);
  const std::string yaml = (dir / "dataset.yaml").string();
  if (!fs::is_regular_file(yaml, ec)) throw IoError(directory, "", "no dataset.yaml in the directory");
  Dataset dataset;
  dataset.directory = directory;
  dataset.info = readDatasetInfo(yaml);
  dataset.map_path = resolve(dir, dataset.info.map, yaml, "map");
  try {
    mapFormatFromPath(dataset.map_path);
  } catch (const IoError& e) {
    throw IoError(yaml, "map", e.reason());
  }
  dataset.odometry_path = resolve(dir, dataset.info.odometry, yaml, "odometry");
  dataset.detections_path = resolve(dir, dataset.info.detections, yaml, "detections");
  if (dataset.info.groundtruth) {
    dataset.groundtruth_path = resolve(dir, *dataset.info.groundtruth, yaml, "groundtruth");
  }
  return dataset;
}

MapData loadDatasetMap(const Dataset& dataset, MapLoadOptions base) {
  base.projection = dataset.info.projection;
  return loadMap(dataset.map_path, base);
}

DetectionReader openDetections(const Dataset& dataset) {
  return DetectionReader(dataset.detections_path);
}

}  // namespace lanegeo::io
