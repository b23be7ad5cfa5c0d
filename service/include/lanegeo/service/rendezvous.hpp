// Rendezvous (highest-random-weight) hashing: which shard of a fleet serves a vehicle.
// Every shard computes the same answer from the same live set, without talking to the
// others: the owner of vehicle v is the live shard s with the largest weight w(s, v).
// Removing a shard moves only its own vehicles (every other vehicle keeps its maximum);
// adding one moves only the vehicles whose new maximum it is (~1/K of them).
// The hash is our own (FNV-1a 64 over the bytes, splitmix64 finaliser), not std::hash:
// shards built by different compilers or standard libraries must agree.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace lanegeo::service {

inline constexpr std::uint64_t kFnv1aOffset = 0xcbf29ce484222325ULL;
/// FNV-1a 64 of `bytes`, continuing from `state` (the offset basis by default).
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t state = kFnv1aOffset);
/// The splitmix64 finaliser: a bijective mix that spreads FNV's weak low bits.
std::uint64_t mix64(std::uint64_t x);
/// w(shard, vehicle) = mix64(FNV-1a(shard, NUL, vehicle)); the NUL keeps ("ab", "c") and
/// ("a", "bc") apart.
std::uint64_t rendezvousWeight(std::string_view shard, std::string_view vehicle);
/// The shard of `shards` with the largest weight for `vehicle` (ties: the smaller id);
/// "" when `shards` is empty.
std::string ownerOf(std::string_view vehicle, const std::vector<std::string>& shards);

/// What a shard must change when the live set is `live`: vehicles of `known` it owns but
/// does not serve (gained), vehicles it serves but no longer owns (lost). Sorted.
struct Reassignment {
  std::vector<std::string> gained;
  std::vector<std::string> lost;
};
Reassignment reassign(const std::string& self, const std::vector<std::string>& live,
                      const std::set<std::string>& known, const std::set<std::string>& served);

}  // namespace lanegeo::service
