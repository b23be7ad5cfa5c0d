// The fleet service's DDS participant, one FleetEdge: discovery of vehicles (a remote
// writer of LaneMarkingArray on rt/<ns>/lane_markings, as service.topics and --remap
// name it), per-vehicle readers and writers
// created and deleted on demand, the fleet's load_map server and /diagnostics writer.
#pragma once

#include <memory>

#include "lanegeo/service/fleet_edge.hpp"
#include "lanegeo/service/service_config.hpp"
#include "lanegeo/service/topic_names.hpp"  // vehicleNamespaceOf

namespace lanegeo::service {

/// The DDS fleet edge (FleetService's default). Throws dds::DdsError.
std::unique_ptr<FleetEdge> makeDdsFleetEdge(const ServiceConfig& config, FleetCallbacks callbacks);

}  // namespace lanegeo::service
