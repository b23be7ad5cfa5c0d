#include "map_validation.hpp"

#include <unordered_set>

#include "lanegeo/io/io_error.hpp"

namespace lanegeo::io::detail {
namespace {

void checkLine(const core::Polyline2& line, const std::string& path, const std::string& where) {
  if (line.size() < 2) throw IoError(path, where, "polyline with fewer than 2 points");
  for (const Eigen::Vector2d& p : line) {
    if (!p.allFinite()) throw IoError(path, where, "non-finite coordinate");
  }
}

}  // namespace

void validateMapForWriting(const MapData& map, const std::string& path) {
  std::unordered_set<std::uint64_t> ids;
  for (const core::MapMarking& m : map.markings) {
    const std::string where = "marking " + std::to_string(m.id);
    if (!ids.insert(m.id).second) throw IoError(path, where, "duplicate marking id");
    checkLine(m.points, path, where);
  }
  ids.clear();
  for (const Lane& lane : map.lanes) {
    const std::string where = "lane " + std::to_string(lane.id);
    if (!ids.insert(lane.id).second) throw IoError(path, where, "duplicate lane id");
    checkLine(lane.left, path, where + " left");
    checkLine(lane.right, path, where + " right");
    checkLine(lane.centre, path, where + " centre");
  }
}

}  // namespace lanegeo::io::detail
