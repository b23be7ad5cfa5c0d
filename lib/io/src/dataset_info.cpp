#include "lanegeo/io/dataset_info.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "lanegeo/io/io_error.hpp"
#include "parse_number.hpp"

namespace lanegeo::io {
namespace {

std::string requireString(const YAML::Node& root, const char* key, const std::string& file) {
  const YAML::Node node = root[key];
  if (!node) throw IoError(file, key, "missing required key");
  if (!node.IsScalar()) throw IoError(file, key, "expected a string");
  return node.as<std::string>();
}

double requireNumber(const YAML::Node& node, const std::string& key, const std::string& file) {
  if (!node) throw IoError(file, key, "missing required key");
  const auto value = node.IsScalar() ? detail::parseFiniteDouble(node.Scalar()) : std::nullopt;
  if (!value) throw IoError(file, key, "bad number '" + (node.IsScalar() ? node.Scalar() : "") + "'");
  return *value;
}

}  // namespace

void validateDatasetFileName(const std::string& name, const std::string& file,
                             const std::string& key) {
  if (name.empty()) throw IoError(file, key, "empty file name");
  const std::filesystem::path p(name);
  if (p.is_absolute() || p.has_root_name() || p.has_root_directory()) {
    throw IoError(file, key, "'" + name + "' is an absolute path; dataset files must be "
                                          "relative to the dataset directory");
  }
  for (const std::filesystem::path& part : p) {
    if (part == "..") {
      throw IoError(file, key, "'" + name + "' contains '..'; dataset files must stay "
                                            "inside the dataset directory");
    }
  }
}

DatasetInfo readDatasetInfo(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw IoError(path, "", "cannot open the file");
  } catch (const YAML::Exception& e) {
    throw IoError(path, e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0, "YAML",
                  e.msg);
  }
  if (!root.IsMap()) throw IoError(path, "", "expected a YAML mapping");
  DatasetInfo info;
  info.format = requireString(root, "format", path);
  if (info.format != kDatasetFormat) {
    throw IoError(path, "format", "unsupported format '" + info.format + "' (expected " +
                                      std::string(kDatasetFormat) + ")");
  }
  info.name = requireString(root, "name", path);
  if (info.name.empty()) throw IoError(path, "name", "empty name");
  info.map = requireString(root, "map", path);
  info.odometry = requireString(root, "odometry", path);
  info.detections = requireString(root, "detections", path);
  validateDatasetFileName(info.map, path, "map");
  validateDatasetFileName(info.odometry, path, "odometry");
  validateDatasetFileName(info.detections, path, "detections");
  if (root["groundtruth"] && !root["groundtruth"].IsNull()) {
    info.groundtruth = requireString(root, "groundtruth", path);
    validateDatasetFileName(*info.groundtruth, path, "groundtruth");
  }
  const YAML::Node projection = root["projection"];
  if (!projection || !projection.IsMap()) {
    throw IoError(path, "projection", "missing or not a mapping {type, origin}");
  }
  info.projection.type = parseProjectionType(requireString(projection, "type", path), path,
                                             "projection.type");
  const YAML::Node origin = projection["origin"];
  if (origin && !origin.IsMap()) throw IoError(path, "projection.origin", "expected {lat, lon}");
  if (info.projection.type == Projection::Type::Utm && !origin) {
    throw IoError(path, "projection.origin", "missing (required for utm)");
  }
  if (origin) {
    info.projection.origin.lat_deg = requireNumber(origin["lat"], "projection.origin.lat", path);
    info.projection.origin.lon_deg = requireNumber(origin["lon"], "projection.origin.lon", path);
    if (std::abs(info.projection.origin.lat_deg) > 84.0 ||
        std::abs(info.projection.origin.lon_deg) > 180.0) {
      throw IoError(path, "projection.origin", "lat/lon out of the UTM range");
    }
  }
  if (root["frame_rate_hz"]) {
    info.frame_rate_hz = requireNumber(root["frame_rate_hz"], "frame_rate_hz", path);
    if (!(info.frame_rate_hz > 0.0)) throw IoError(path, "frame_rate_hz", "must be > 0");
  }
  return info;
}

void writeDatasetInfo(const std::string& path, const DatasetInfo& info) {
  if (info.format != kDatasetFormat) throw IoError(path, "format", "must be " + std::string(kDatasetFormat));
  if (info.name.empty()) throw IoError(path, "name", "empty name");
  validateDatasetFileName(info.map, path, "map");
  validateDatasetFileName(info.odometry, path, "odometry");
  validateDatasetFileName(info.detections, path, "detections");
  if (info.groundtruth) validateDatasetFileName(*info.groundtruth, path, "groundtruth");
  if (!(info.frame_rate_hz > 0.0) || !std::isfinite(info.frame_rate_hz)) {
    throw IoError(path, "frame_rate_hz", "must be a finite number > 0");
  }
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << info.format;
  out << YAML::Key << "name" << YAML::Value << info.name;
  out << YAML::Key << "map" << YAML::Value << info.map;
  out << YAML::Key << "projection" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "type" << YAML::Value << projectionTypeName(info.projection.type);
  out << YAML::Key << "origin" << YAML::Value << YAML::Flow << YAML::BeginMap;
  // Shortest text that reads back as the same double ("8.4", not "8.4000000000000004").
  const auto shortest = [](double v) {
    std::string t;
    detail::appendShortest(t, v);
    return t;
  };
  out << YAML::Key << "lat" << YAML::Value << shortest(info.projection.origin.lat_deg);
  out << YAML::Key << "lon" << YAML::Value << shortest(info.projection.origin.lon_deg);
  out << YAML::EndMap << YAML::EndMap;
  out << YAML::Key << "odometry" << YAML::Value << info.odometry;
  out << YAML::Key << "detections" << YAML::Value << info.detections;
  if (info.groundtruth) out << YAML::Key << "groundtruth" << YAML::Value << *info.groundtruth;
  out << YAML::Key << "frame_rate_hz" << YAML::Value << shortest(info.frame_rate_hz);
  out << YAML::EndMap;
  std::ofstream file(path);
  if (!file) throw IoError(path, "", "cannot open the file for writing");
  file << out.c_str() << "\n";
  file.close();
  if (file.fail()) throw IoError(path, "", "write error");
}

}  // namespace lanegeo::io
