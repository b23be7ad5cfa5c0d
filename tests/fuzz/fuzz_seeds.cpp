// Seeds made at run time (run-fuzzers.sh): lanegeo-fuzz-seeds OUT_DIR [DATA_DIR]
//   OUT_DIR/fuzz_cdr_*/       CDR payloads of typical samples, as the DDS clients send them
//   OUT_DIR/fuzz_osm_map/, OUT_DIR/fuzz_geojson_map/  pieces of each shared map of DATA_DIR
// The shared maps stay where they are: nothing of them enters the repository.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "lanegeo/dds/convert.hpp"
#include "lanegeo/io/io_error.hpp"
#include "lanegeo/io/map_loader.hpp"
#include "lanegeo/io/map_writer.hpp"
#include "lanegeo_msgs/msg/LaneMarkingArrayPubSubTypes.h"
#include "lanegeo_msgs/srv/LoadMapPubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"

namespace fs = std::filesystem;

namespace {

template <class TypeSupport, class Msg>
void writeSample(const fs::path& file, Msg msg) {
  TypeSupport type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&msg)());
  if (!type.serialize(&msg, &payload)) throw std::runtime_error("cannot serialize " + file.string());
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(payload.data), payload.length);
}

void cdrSeeds(const fs::path& out) {
  using namespace lanegeo;
  nav_msgs::msg::Odometry odo;
  odo.header().stamp(dds::toTimeMsg(1700000000.1));
  odo.header().frame_id("map");
  odo.child_frame_id("base_link");
  odo.pose().pose().position().x(12.5);
  odo.pose().pose().position().y(-3.25);
  odo.pose().pose().orientation(dds::yawToQuaternion(0.3));
  writeSample<nav_msgs::msg::OdometryPubSubType>(out / "fuzz_cdr_odometry" / "odometry", odo);

  core::DetectionFrame frame;
  frame.stamp = 1700000000.1;
  core::DetectedMarking dashed;
  dashed.type = core::MarkingType::Dashed;
  dashed.points = {{4.1, 1.7}, {9.3, 1.8}};
  core::DetectedMarking solid;
  solid.type = core::MarkingType::Solid;
  solid.confidence = 0.5;
  solid.points = {{3.0, -1.8}, {8.0, -1.9}, {13.0, -1.9}};
  frame.markings = {dashed, solid};
  writeSample<lanegeo_msgs::msg::LaneMarkingArrayPubSubType>(out / "fuzz_cdr_lane_markings" / "two_markings",
                                                             dds::toMsg(frame));
  frame.markings.clear();
  writeSample<lanegeo_msgs::msg::LaneMarkingArrayPubSubType>(out / "fuzz_cdr_lane_markings" / "empty",
                                                             dds::toMsg(frame));

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const struct {
    const char* name;
    const char* url;
    const char* format;
    double lat, lon;
  } requests[] = {{"ok", "@/maps/ok.osm", "", nan, nan},
                  {"origin", "file://@/maps/in_link", "osm", 49.0, 8.4},
                  {"escape", "@/maps/out_dir/secret.osm", "geojson", nan, nan}};
  for (const auto& r : requests) {
    lanegeo_msgs::srv::LoadMap_Request request;
    request.map_url(r.url);
    request.format(r.format);
    request.origin_lat(r.lat);
    request.origin_lon(r.lon);
    writeSample<lanegeo_msgs::srv::LoadMap_RequestPubSubType>(out / "fuzz_cdr_load_map_request" / r.name, request);
  }
}

// Pieces of each shared map (kChunkMarkings markings and kChunkLanes lanes each, at most
// kMaxChunks per map), written by lanegeo's own map writers as OSM and as GeoJSON: real
// coordinates, tags and lanelet topology in inputs small enough to fuzz quickly.
constexpr std::size_t kChunkMarkings = 4, kChunkLanes = 2, kMaxChunks = 12;

void mapSeeds(const fs::path& out, const fs::path& data_dir) {
  using namespace lanegeo::io;
  std::error_code ec;
  if (!fs::is_directory(data_dir, ec)) return;
  fs::create_directories(out / "fuzz_osm_map");
  fs::create_directories(out / "fuzz_geojson_map");
  for (const auto& entry : fs::directory_iterator(data_dir)) {  // bounded by the directory
    if (entry.path().extension() != ".osm") continue;
    MapLoadOptions load;
    load.projection = {Projection::Type::Utm, {49.0, 8.4}};
    try {
      const MapData map = loadMap(entry.path().string(), load);
      for (std::size_t k = 0; k < kMaxChunks && k * kChunkMarkings < map.markings.size(); ++k) {
        MapData piece;
        const auto from = [&](const auto& v, std::size_t n) {
          const std::size_t b = std::min(v.size(), k * n), e = std::min(v.size(), b + n);
          return std::vector<typename std::decay_t<decltype(v)>::value_type>(v.begin() + static_cast<long>(b),
                                                                              v.begin() + static_cast<long>(e));
        };
        piece.markings = from(map.markings, kChunkMarkings);
        piece.lanes = from(map.lanes, kChunkLanes);
        const std::string stem = entry.path().stem().string() + "-" + std::to_string(k);
        MapWriteOptions write;
        write.projection = load.projection;
        write.format = MapFormat::Osm;
        writeMap((out / "fuzz_osm_map" / (stem + ".osm")).string(), piece, write);
        write.format = MapFormat::GeoJson;
        writeMap((out / "fuzz_geojson_map" / (stem + ".geojson")).string(), piece, write);
      }
    } catch (const IoError& e) {
      std::cerr << "lanegeo-fuzz-seeds: skipped: " << e.what() << "\n";
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: lanegeo-fuzz-seeds OUT_DIR [DATA_DIR]\n";
    return 2;
  }
  cdrSeeds(argv[1]);
  if (argc > 2) mapSeeds(argv[1], argv[2]);
  return 0;
}
