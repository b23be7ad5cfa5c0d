// The live shards of a fleet as one shard sees them: itself always, the others from their
// announcements and liveliness (the edge's on_shard_alive / on_shard_gone). Written by
// listener threads, read by the fleet's housekeeping: every call takes one short lock.
#pragma once

#include <cstdint>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace lanegeo::service {

/// "<host>-<pid>": a shard's id when service.fleet.shard_id is empty (at most 63 characters
/// of letters, digits, '-', '_', '.'; other characters of the host name become '_').
std::string defaultShardId();

class ShardMembership {
 public:
  /// `max_shards` bounds the set (further announcements are ignored, counted).
  explicit ShardMembership(std::string self, std::size_t max_shards = 256);

  void alive(const std::string& shard);
  void gone(const std::string& shard);  // this shard itself never goes
  /// Sorted, this shard included.
  std::vector<std::string> live() const;
  /// Increases on every change of the live set (the housekeeping re-assigns when it moved).
  std::uint64_t generation() const;
  std::uint64_t ignored() const;
  const std::string& self() const { return self_; }

 private:
  const std::string self_;
  const std::size_t max_shards_;
  mutable std::mutex mutex_;
  std::set<std::string> live_;
  std::uint64_t generation_ = 0;
  std::uint64_t ignored_ = 0;
};

}  // namespace lanegeo::service
