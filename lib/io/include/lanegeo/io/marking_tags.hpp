// Which OSM/GeoJSON tags make a lane marking, and the rule from Lanelet2 subtypes to
// core::MarkingType (three values: Unknown, Solid, Dashed).
//
// Rule: `solid` and `solid_solid` -> Solid; `dashed` -> Dashed; the mixed double lines
// `solid_dashed` / `dashed_solid` -> MapLoadOptions::mixed_double_line_type (default
// Solid: the continuous paint of the pair is what a detector sees as an unbroken line);
// missing or any other subtype -> Unknown.
#pragma once

#include <optional>
#include <string>

#include "lanegeo/core/marking.hpp"

namespace lanegeo::io {

/// True for `line_thin` and `line_thick`, the Lanelet2 types of painted lane markings.
bool isMarkingWayType(const std::string& type);

/// Lanelet2 subtype -> MarkingType by the rule above; empty subtype -> Unknown.
core::MarkingType markingTypeFromSubtype(const std::string& subtype,
                                         core::MarkingType mixed_double_line_type);

/// MarkingType -> the subtype a writer emits ("solid", "dashed"; Unknown -> nullopt, i.e.
/// the way is written as `line_thin` without subtype and reads back as Unknown).
std::optional<std::string> subtypeFromMarkingType(core::MarkingType type);

/// Lanelet subtypes drivable by cars: road, highway, play_street.
bool isDrivableLaneletSubtype(const std::string& subtype);

/// Lanelet2 `one_way` values meaning two-way: "no", "false" (-> Lane::bidirectional).
bool isTwoWayValue(const std::string& one_way);

}  // namespace lanegeo::io
