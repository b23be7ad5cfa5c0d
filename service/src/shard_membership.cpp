#include "lanegeo/service/shard_membership.hpp"

#include <unistd.h>

#include <cctype>

namespace lanegeo::service {

std::string defaultShardId() {
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) != 0) host[0] = '\0';
  std::string id;
  for (const char* c = host; *c != '\0' && id.size() < 48; ++c) {
    const bool ok = std::isalnum(static_cast<unsigned char>(*c)) != 0 || *c == '-' || *c == '.';
    id += ok ? *c : '_';
  }
  if (id.empty()) id = "host";
  return id + "-" + std::to_string(static_cast<long>(getpid()));
}

ShardMembership::ShardMembership(std::string self, std::size_t max_shards)
    : self_(std::move(self)), max_shards_(max_shards), live_{self_} {}

void ShardMembership::alive(const std::string& shard) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (live_.count(shard) > 0) return;
  if (live_.size() >= max_shards_) {
    ++ignored_;
    return;
  }
  live_.insert(shard);
  ++generation_;
}

void ShardMembership::gone(const std::string& shard) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (shard == self_ || live_.erase(shard) == 0) return;
  ++generation_;
}

std::vector<std::string> ShardMembership::live() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {live_.begin(), live_.end()};
}

std::uint64_t ShardMembership::generation() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return generation_;
}

std::uint64_t ShardMembership::ignored() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return ignored_;
}

}  // namespace lanegeo::service
