// The fleet shards' own samples (idl/lanegeo_fleet) to and from core types: a vehicle's
// track snapshot as lanegeo_fleet/VehicleState. No maths beyond copying.
#pragma once

#include <string>

#include "lanegeo/core/track_snapshot.hpp"
#include "lanegeo_fleet/msg/VehicleState.h"

namespace lanegeo::dds {

/// The newest VehicleState_Constants::MAX_CORRECTIONS corrections are kept. Throws
/// std::invalid_argument when `vehicle` or `shard` is longer than the type's bound (128,
/// 64 characters), or the snapshot is not valid.
lanegeo_fleet::msg::VehicleState toVehicleStateMsg(const std::string& vehicle, const std::string& shard,
                                                   const core::TrackSnapshot& track);
/// `valid` is set; whether the values are usable is core::trackSnapshotProblem's call (a
/// sample from the network may hold anything). Corrections: whole triples only.
core::TrackSnapshot fromVehicleStateMsg(const lanegeo_fleet::msg::VehicleState& msg);

}  // namespace lanegeo::dds
