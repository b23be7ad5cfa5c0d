#include "shard_channel.hpp"

#include <unistd.h>

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "dds_listeners.hpp"
#include "lanegeo/dds/fleet_convert.hpp"
#include "lanegeo_fleet/msg/FleetStatusPubSubTypes.h"
#include "lanegeo_fleet/msg/ShardAnnouncementPubSubTypes.h"
#include "lanegeo_fleet/msg/VehicleStatePubSubTypes.h"

namespace lanegeo::service {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

template <class Qos>
Qos durableQos(Qos q) {
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = 1;
  return q;
}

template <class Qos>
Qos boundedInstances(Qos q, std::size_t instances) {
  q.resource_limits().max_instances = static_cast<std::int32_t>(instances);
  q.resource_limits().max_samples_per_instance = 1;
  q.resource_limits().max_samples = static_cast<std::int32_t>(instances);
  return q;
}

lanegeo_fleet::msg::FleetStatus toFleetStatusMsg(const ShardStatusReport& r) {
  lanegeo_fleet::msg::FleetStatus m;
  m.shard_id(r.shard_id);
  m.stamp(r.stamp);
  m.vehicles(r.vehicles);
  m.shards_live(r.shards_live);
  m.vehicles_admitted(r.vehicles_admitted);
  m.vehicles_retired(r.vehicles_retired);
  m.frames_processed(r.frames_processed);
  m.frames_per_s(r.frames_per_s);
  auto dropped = [&r](DropReason reason) { return r.dropped[static_cast<std::size_t>(reason)]; };
  m.dropped_queue_overflow(dropped(DropReason::QueueOverflow));
  m.dropped_no_odometry(dropped(DropReason::NoOdometry));
  m.dropped_odometry_not_covered(dropped(DropReason::OdometryNotCovered));
  m.dropped_odometry_too_old(dropped(DropReason::OdometryTooOld));
  m.dropped_odometry_gap(dropped(DropReason::OdometryGap));
  m.dropped_invalid_stamp(dropped(DropReason::InvalidStamp));
  m.dropped_out_of_order(dropped(DropReason::OutOfOrder));
  m.dropped_invalid_prior(dropped(DropReason::InvalidPrior));
  m.dropped_internal_error(dropped(DropReason::InternalError));
  m.latency_samples(static_cast<std::uint32_t>(r.latency.samples));
  m.latency_p50_ms(r.latency.p50_ms);
  m.latency_p99_ms(r.latency.p99_ms);
  m.processing_p50_ms(r.processing.p50_ms);
  m.processing_p99_ms(r.processing.p99_ms);
  m.handovers_warm(r.handovers_warm);
  m.handovers_cold(r.handovers_cold);
  m.handed_over(r.handed_over);
  return m;
}

}  // namespace

fdds::DataWriterQos fleetStatusWriterQos() {
  fdds::DataWriterQos q = durableQos(fdds::DataWriterQos(fdds::DATAWRITER_QOS_DEFAULT));
  q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;  // a summary is news, not state
  return q;
}

fdds::DataWriterQos shardWriterQos(double lease_s) {
  fdds::DataWriterQos q = durableQos(fdds::DataWriterQos(fdds::DATAWRITER_QOS_DEFAULT));
  // AUTOMATIC: the participant asserts the writer's liveliness every third of the lease,
  // so a process that dies (kill -9 included) is seen dead by the others one lease later.
  q.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
  q.liveliness().lease_duration = eprosima::fastrtps::Duration_t(lease_s);
  q.liveliness().announcement_period = eprosima::fastrtps::Duration_t(lease_s / 3.0);
  return q;
}

fdds::DataWriterQos stateWriterQos(std::size_t instances) {
  return boundedInstances(durableQos(fdds::DataWriterQos(fdds::DATAWRITER_QOS_DEFAULT)), instances);
}

fdds::DataReaderQos stateReaderQos(std::size_t instances) {
  return boundedInstances(durableQos(fdds::DataReaderQos(fdds::DATAREADER_QOS_DEFAULT)), instances);
}

void ShardListener::on_data_available(fdds::DataReader* reader) {
  lanegeo_fleet::msg::ShardAnnouncement msg;
  fdds::SampleInfo info;
  for (int i = 0; i < kMaxTakesPerCallback; ++i) {
    if (reader->take_next_sample(&msg, &info) != ReturnCode_t::RETCODE_OK) return;
    if (info.valid_data) {
      const std::string id = msg.shard_id().c_str();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        shard_of_writer_[rtps::iHandle2GUID(info.publication_handle)] = id;
      }
      alive_(id);
    } else if (info.instance_state != fdds::ALIVE_INSTANCE_STATE) {
      report(info.publication_handle, false);  // disposed or no writers: the shard left
    }
  }
}

void ShardListener::on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& s) {
  // The lease of one announcement writer expired (not_alive grew) or came back.
  if (s.not_alive_count_change > 0) report(s.last_publication_handle, false);
  else if (s.alive_count_change > 0) report(s.last_publication_handle, true);
}

void ShardListener::on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) {
  if (s.current_count_change < 0) report(s.last_publication_handle, false);  // a shard's writer left
}

void ShardListener::report(const rtps::InstanceHandle_t& writer, bool alive) {
  std::string id;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = shard_of_writer_.find(rtps::iHandle2GUID(writer));
    if (it == shard_of_writer_.end()) return;  // its announcement was not read yet
    id = it->second;
  }
  (alive ? alive_ : gone_)(id);
}

ShardChannel::ShardChannel(dds::Participant& p, std::mutex& mutex, const ServiceConfig& config,
                           const FleetCallbacks& cb)
    : shard_listener_(cb.on_shard_alive, cb.on_shard_gone), shard_id_(config.fleet.shard_id) {
  const std::size_t instances = 8 * config.fleet.max_vehicles;  // as FleetService's known vehicles
  state_listener_ = makeListener<lanegeo_fleet::msg::VehicleState>(
      [f = cb.on_snapshot](const lanegeo_fleet::msg::VehicleState& m, const fdds::SampleInfo&) {
        f(VehicleSnapshot{m.vehicle().c_str(), m.shard_id().c_str(), dds::fromVehicleStateMsg(m)});
      });
  lanegeo_fleet::msg::ShardAnnouncement hello;
  hello.shard_id(shard_id_);
  char host[64] = {};
  if (gethostname(host, sizeof(host) - 1) == 0) hello.host(host);
  hello.pid(static_cast<std::uint32_t>(getpid()));
  hello.lease_s(config.fleet.shard_lease_s);
  std::lock_guard<std::mutex> lock(mutex);
  auto& shards = p.topic<lanegeo_fleet::msg::ShardAnnouncementPubSubType>(kShardsTopic);
  // The reader requests the same lease (a writer offering a longer one does not match: a
  // fleet's shards share service.fleet.shard_lease_s).
  fdds::DataReaderQos reader_qos = durableQos(fdds::DataReaderQos(fdds::DATAREADER_QOS_DEFAULT));
  reader_qos.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
  reader_qos.liveliness().lease_duration = eprosima::fastrtps::Duration_t(config.fleet.shard_lease_s);
  p.createReader(shards, reader_qos, &shard_listener_);
  auto& announcer = p.createWriter(shards, shardWriterQos(config.fleet.shard_lease_s));
  if (announcer.write(&hello) != true) throw dds::DdsError("lanegeo/fleet/shards: the announcement was not written");
  auto& state = p.topic<lanegeo_fleet::msg::VehicleStatePubSubType>(kStateTopic);
  state_writer_ = &p.createWriter(state, stateWriterQos(instances));
  p.createReader(state, stateReaderQos(instances), state_listener_.get());
  status_writer_ = &p.createWriter(p.topic<lanegeo_fleet::msg::FleetStatusPubSubType>(kFleetStatusTopic),
                                   fleetStatusWriterQos());
}

void ShardChannel::publish(const ShardStatusReport& r) {
  auto msg = toFleetStatusMsg(r);
  status_writer_->write(&msg);
}

void ShardChannel::publish(const VehicleSnapshot& s) {
  auto msg = dds::toVehicleStateMsg(s.vehicle, shard_id_, s.track);
  state_writer_->write(&msg);
}

}  // namespace lanegeo::service
