// The shards' DDS channel of a FleetNode: this shard's announcement on lanegeo/fleet/shards
// (AUTOMATIC liveliness, lease service.fleet.shard_lease_s), the reader that turns the
// other shards' announcements, lost liveliness and unmatched writers into on_shard_alive /
// on_shard_gone, and the vehicles' snapshots on lanegeo/fleet/state (keyed by vehicle,
// TRANSIENT_LOCAL, KEEP_LAST 1, RELIABLE), and the shard's summary on lanegeo/fleet/status.
// Private to lanegeo_service.
#pragma once

#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include <map>
#include <memory>
#include <mutex>

#include "lanegeo/dds/participant.hpp"
#include "lanegeo/service/fleet_edge.hpp"
#include "lanegeo/service/service_config.hpp"

namespace lanegeo::service {

inline constexpr const char* kShardsTopic = "lanegeo/fleet/shards";
inline constexpr const char* kStateTopic = "lanegeo/fleet/state";
inline constexpr const char* kFleetStatusTopic = "lanegeo/fleet/status";

/// The announcement's writer: written once, kept for late readers; its liveliness is the
/// shard's.
eprosima::fastdds::dds::DataWriterQos shardWriterQos(double lease_s);
/// The snapshot writer and reader: `instances` vehicles at most, one sample each.
eprosima::fastdds::dds::DataWriterQos stateWriterQos(std::size_t instances);
eprosima::fastdds::dds::DataReaderQos stateReaderQos(std::size_t instances);
/// lanegeo/fleet/status: RELIABLE, VOLATILE, KEEP_LAST 1 (per shard: keyed).
eprosima::fastdds::dds::DataWriterQos fleetStatusWriterQos();

/// Maps announcement writers (by GUID) to shard ids and reports the shards' comings and
/// goings. Never blocks: one short lock of its own.
class ShardListener : public eprosima::fastdds::dds::DataReaderListener {
 public:
  ShardListener(std::function<void(const std::string&)> alive, std::function<void(const std::string&)> gone)
      : alive_(std::move(alive)), gone_(std::move(gone)) {}
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader* reader,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& status) override;
  void on_subscription_matched(eprosima::fastdds::dds::DataReader* reader,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override;

 private:
  void report(const eprosima::fastrtps::rtps::InstanceHandle_t& writer, bool alive);

  std::function<void(const std::string&)> alive_, gone_;
  std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GUID_t, std::string> shard_of_writer_;
};

class ShardChannel {
 public:
  /// Creates the entities on `p` (under `mutex`, the node's entity lock) and announces the
  /// shard. Throws dds::DdsError.
  ShardChannel(dds::Participant& p, std::mutex& mutex, const ServiceConfig& config, const FleetCallbacks& cb);
  void publish(const VehicleSnapshot& snapshot);
  /// This shard's summary on lanegeo/fleet/status (keyed by shard, KEEP_LAST 1, RELIABLE).
  void publish(const ShardStatusReport& status);

 private:
  ShardListener shard_listener_;
  std::unique_ptr<eprosima::fastdds::dds::DataReaderListener> state_listener_;
  eprosima::fastdds::dds::DataWriter* state_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* status_writer_ = nullptr;
  std::string shard_id_;
};

}  // namespace lanegeo::service
