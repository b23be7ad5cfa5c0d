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
  // Forgets the runs not seen within memory_s (swap-remove: the order carries no meaning).
  for (std::size_t k = 0; k < runs_.size();) {
    if (!(stamp - runs_[k].last_stamp <= memory_s_)) {
      runs_[k] = runs_.back();
      runs_.pop_back();
    } else {
      ++k;
    }
  }
}

std::size_t RepeatedObservations::observe(const Eigen::Vector2d& position, double stamp) {
  const std::uint64_t key = keyOf(position);
  Run* r = nullptr;
  for (Run& run : runs_)  // the features seen within memory_s: tens, a linear scan
    if (run.key == key) {
      r = &run;
      break;
    }
  if (r == nullptr) {
    runs_.push_back({key, 0, stamp});  // capacity kept: no allocation once it has grown
    r = &runs_.back();
  }
  if (r->frames > 0 && !(stamp - r->last_stamp <= memory_s_)) r->frames = 0;
  ++r->frames;
  r->last_stamp = stamp;
  return r->frames;
}

}  // namespace lanegeo::core
