// A reader of lanegeo/fleet/status (lanegeo_fleet/FleetStatus, one sample per shard and
// period): keeps the newest summary of every shard and lets the command thread wait for a
// condition on them (bounded). The listener only copies.
#pragma once

#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "lanegeo/dds/participant.hpp"
#include "lanegeo_fleet/msg/FleetStatus.h"

namespace lanegeo::cli {

using FleetStatusMsg = lanegeo_fleet::msg::FleetStatus;
inline constexpr const char* kFleetStatusTopic = "lanegeo/fleet/status";

class FleetStatusReader : public eprosima::fastdds::dds::DataReaderListener {
 public:
  /// A reader on `participant` (RELIABLE, VOLATILE, KEEP_LAST 1 per shard; must outlive it).
  explicit FleetStatusReader(dds::Participant& participant);
  ~FleetStatusReader() override;
  FleetStatusReader(const FleetStatusReader&) = delete;
  FleetStatusReader& operator=(const FleetStatusReader&) = delete;

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  /// The newest summary per shard id (a copy).
  std::map<std::string, FleetStatusMsg> latest() const;
  /// Every summary read, in arrival order (the first 100000).
  std::vector<FleetStatusMsg> history() const;
  /// Waits until `done(latest)` holds, at most `timeout`; returns whether it did.
  bool waitFor(const std::function<bool(const std::map<std::string, FleetStatusMsg>&)>& done,
               std::chrono::milliseconds timeout);

 private:
  dds::Participant& participant_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::string, FleetStatusMsg> latest_;
  std::vector<FleetStatusMsg> history_;
};

}  // namespace lanegeo::cli
