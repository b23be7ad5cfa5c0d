// The fleet service's DDS participant, one FleetEdge: discovery of vehicles (a remote
// writer of LaneMarkingArray on rt/<ns>/lane_markings), per-vehicle readers and writers
// created and deleted on demand, the fleet's load_map server and /diagnostics writer.
#pragma once

#include <memory>

#include "lanegeo/service/fleet_edge.hpp"
#include "lanegeo/service/service_config.hpp"

namespace lanegeo::service {

/// The namespace of a discovered writer's topic when it is a vehicle's lane_markings
/// ("rt/car17/lane_markings" -> "/car17"), "" otherwise (also for a malformed namespace).
std::string vehicleNamespaceOf(const std::string& topic_name);

/// The DDS fleet edge (FleetService's default). Throws dds::DdsError.
std::unique_ptr<FleetEdge> makeDdsFleetEdge(const ServiceConfig& config, FleetCallbacks callbacks);

}  // namespace lanegeo::service
