#include "lanegeo/service/rendezvous.hpp"

namespace lanegeo::service {

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t state) {
  constexpr std::uint64_t kPrime = 0x100000001b3ULL;
  for (const char c : bytes) {
    state ^= static_cast<std::uint8_t>(c);
    state *= kPrime;
  }
  return state;
}

std::uint64_t mix64(std::uint64_t x) {
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t rendezvousWeight(std::string_view shard, std::string_view vehicle) {
  const std::uint64_t h = fnv1a64(std::string_view("\0", 1), fnv1a64(shard));
  return mix64(fnv1a64(vehicle, h));
}

std::string ownerOf(std::string_view vehicle, const std::vector<std::string>& shards) {
  const std::string* best = nullptr;
  std::uint64_t best_weight = 0;
  for (const std::string& s : shards) {
    const std::uint64_t w = rendezvousWeight(s, vehicle);
    if (best == nullptr || w > best_weight || (w == best_weight && s < *best)) {
      best = &s;
      best_weight = w;
    }
  }
  return best == nullptr ? std::string() : *best;
}

Reassignment reassign(const std::string& self, const std::vector<std::string>& live,
                      const std::set<std::string>& known, const std::set<std::string>& served) {
  Reassignment r;
  for (const std::string& v : known)
    if (served.count(v) == 0 && ownerOf(v, live) == self) r.gained.push_back(v);
  for (const std::string& v : served)
    if (ownerOf(v, live) != self) r.lost.push_back(v);
  return r;
}

}  // namespace lanegeo::service
