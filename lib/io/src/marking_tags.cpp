#include "lanegeo/io/marking_tags.hpp"

namespace lanegeo::io {

bool isMarkingWayType(const std::string& type) {
  return type == "line_thin" || type == "line_thick";
}

core::MarkingType markingTypeFromSubtype(const std::string& subtype,
                                         core::MarkingType mixed_double_line_type) {
  if (subtype == "solid" || subtype == "solid_solid") return core::MarkingType::Solid;
  if (subtype == "dashed") return core::MarkingType::Dashed;
  if (subtype == "solid_dashed" || subtype == "dashed_solid") return mixed_double_line_type;
  return core::MarkingType::Unknown;
}

std::optional<std::string> subtypeFromMarkingType(core::MarkingType type) {
  switch (type) {
    case core::MarkingType::Solid:
      return std::string("solid");
    case core::MarkingType::Dashed:
      return std::string("dashed");
    case core::MarkingType::Unknown:
      break;
  }
  return std::nullopt;
}

bool isDrivableLaneletSubtype(const std::string& subtype) {
  return subtype == "road" || subtype == "highway" || subtype == "play_street";
}

bool isTwoWayValue(const std::string& one_way) {
  return one_way == "no" || one_way == "false";
}

}  // namespace lanegeo::io
