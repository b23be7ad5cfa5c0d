#include "fleet_status_reader.hpp"

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "lanegeo_fleet/msg/FleetStatusPubSubTypes.h"

namespace lanegeo::cli {

namespace fdds = eprosima::fastdds::dds;

namespace {
constexpr std::size_t kMaxHistory = 100000;
}  // namespace

FleetStatusReader::FleetStatusReader(dds::Participant& p) : participant_(p) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = 1;
  reader_ = &p.createReader(p.topic<lanegeo_fleet::msg::FleetStatusPubSubType>(kFleetStatusTopic), q, this);
}

FleetStatusReader::~FleetStatusReader() { participant_.deleteReader(*reader_); }

void FleetStatusReader::on_data_available(fdds::DataReader* reader) {
  constexpr int kMaxTakes = 1000;  // bounded; the next call takes the rest
  FleetStatusMsg msg;
  fdds::SampleInfo info;
  for (int i = 0; i < kMaxTakes; ++i) {
    if (reader->take_next_sample(&msg, &info) != ReturnCode_t::RETCODE_OK) break;
    if (!info.valid_data) continue;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      latest_[msg.shard_id().c_str()] = msg;
      if (history_.size() < kMaxHistory) history_.push_back(msg);
    }
    changed_.notify_all();
  }
}

std::map<std::string, FleetStatusMsg> FleetStatusReader::latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

std::vector<FleetStatusMsg> FleetStatusReader::history() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return history_;
}

bool FleetStatusReader::waitFor(const std::function<bool(const std::map<std::string, FleetStatusMsg>&)>& done,
                                std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, timeout, [&] { return done(latest_); });
}

}  // namespace lanegeo::cli
