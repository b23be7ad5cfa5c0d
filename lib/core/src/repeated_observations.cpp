#include "lanegeo/core/repeated_observations.hpp"

#include <cstring>

namespace lanegeo::core {
namespace {
std::uint64_t keyOf(const Eigen::Vector2d& p) {
  std::uint64_t x = 0, y = 0;
  std::memcpy(&x, &p.x(), sizeof x);
  std::memcpy(&y, &p.y(), sizeof y);
  // splitmix64-style mix of both coordinates' bits: the same map point always gives the
  // same key (its coordinates are copied, never recomputed).
  std::uint64_t h = x ^ (y + 0x9E3779B97F4A7C15ULL + (x << 6) + (x >> 2));
  h ^= h >> 30;
  h *= 0xBF58476D1CE4E5B9ULL;
  h ^= h >> 27;
  h *= 0x94D049BB133111EBULL;
  return h ^ (h >> 31);
}
}  // namespace

void RepeatedObservations::beginFrame(double stamp) {
  for (auto it = runs_.begin(); it != runs_.end();) {
    if (!(stamp - it->second.last_stamp <= memory_s_)) it = runs_.erase(it);
    else ++it;
  }
}

std::size_t RepeatedObservations::observe(const Eigen::Vector2d& position, double stamp) {
  Run& r = runs_[keyOf(position)];
  if (r.frames > 0 && !(stamp - r.last_stamp <= memory_s_)) r.frames = 0;
  ++r.frames;
  r.last_stamp = stamp;
  return r.frames;
}

}  // namespace lanegeo::core
