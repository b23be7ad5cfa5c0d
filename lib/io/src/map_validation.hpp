// Checks a MapData before writing: the written file must load back (internal header).
#pragma once

#include <string>

#include "lanegeo/io/map_data.hpp"

namespace lanegeo::io::detail {

/// Throws IoError(path, "marking <id>" / "lane <id>", reason) for duplicate ids, polylines
/// with fewer than 2 points and non-finite coordinates.
void validateMapForWriting(const MapData& map, const std::string& path);

}  // namespace lanegeo::io::detail
