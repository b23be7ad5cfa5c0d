// Rendezvous hashing (rendezvous.hpp): the hash's own values (portable: every shard must
// compute the same), one owner per vehicle, and the minimal movement on a shard leaving or
// joining, counted on a fixed set of 1000 names.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "lanegeo/service/rendezvous.hpp"

namespace {

using namespace lanegeo::service;

std::vector<std::string> cars(int n) {
  std::vector<std::string> out;
  for (int k = 1; k <= n; ++k) out.push_back("/car" + std::to_string(k));
  return out;
}

std::map<std::string, std::string> owners(const std::vector<std::string>& vehicles,
                                          const std::vector<std::string>& shards) {
  std::map<std::string, std::string> out;
  for (const auto& v : vehicles) out[v] = ownerOf(v, shards);
  return out;
}

std::map<std::string, int> countsOf(const std::map<std::string, std::string>& owner) {
  std::map<std::string, int> n;
  for (const auto& [v, s] : owner) n[s]++;
  return n;
}

TEST(Rendezvous, HashValuesAreTheReferenceOnes) {
  // FNV-1a 64 reference values (the offset basis for "", and "a", "foobar").
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
  // splitmix64: the first output of seed 0 is mix64(0 + golden gamma).
  EXPECT_EQ(mix64(0x9e3779b97f4a7c15ULL), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(mix64(0), 0U);
  // The separator: ("ab", "c") and ("a", "bc") differ.
  EXPECT_NE(rendezvousWeight("ab", "c"), rendezvousWeight("a", "bc"));
  EXPECT_EQ(rendezvousWeight("ab", "c"), mix64(fnv1a64("c", fnv1a64(std::string_view("\0", 1), fnv1a64("ab")))));
}

TEST(Rendezvous, EveryVehicleHasExactlyOneOwnerAmongTheLiveShards) {
  const std::vector<std::string> shards = {"shard-a", "shard-b", "shard-c"};
  const auto owner = owners(cars(1000), shards);
  for (const auto& [v, s] : owner) EXPECT_TRUE(s == "shard-a" || s == "shard-b" || s == "shard-c") << v;
  // The counts of this fixed set: a change of the hash (which would split a fleet of
  // mixed versions) shows here. Each is within 2 % of 1000 / 3.
  const auto n = countsOf(owner);
  EXPECT_EQ(n.at("shard-a"), 334);
  EXPECT_EQ(n.at("shard-b"), 338);
  EXPECT_EQ(n.at("shard-c"), 328);
  // The order of the live set does not matter; no shards, no owner.
  EXPECT_EQ(owners(cars(1000), {"shard-c", "shard-a", "shard-b"}), owner);
  EXPECT_EQ(ownerOf("/car1", {}), "");
  EXPECT_EQ(ownerOf("/car1", {"only"}), "only");
}

TEST(Rendezvous, RemovingAShardMovesOnlyItsVehicles) {
  const auto before = owners(cars(1000), {"shard-a", "shard-b", "shard-c"});
  const auto after = owners(cars(1000), {"shard-a", "shard-c"});
  int moved = 0;
  for (const auto& [v, s] : before) {
    if (s == "shard-b") {
      ++moved;
      EXPECT_NE(after.at(v), "shard-b");
    } else {
      EXPECT_EQ(after.at(v), s) << v << " moved though its shard stayed";
    }
  }
  EXPECT_EQ(moved, 338);  // shard-b's count above
}

TEST(Rendezvous, AddingAShardMovesOnlyItsShareToIt) {
  const auto before = owners(cars(1000), {"shard-a", "shard-b", "shard-c"});
  const auto after = owners(cars(1000), {"shard-a", "shard-b", "shard-c", "shard-d"});
  int moved = 0;
  for (const auto& [v, s] : before) {
    if (after.at(v) != s) {
      ++moved;
      EXPECT_EQ(after.at(v), "shard-d") << v << " moved between two old shards";
    }
  }
  EXPECT_EQ(moved, 279);  // ~1000 / 4 (250 ± 3 σ of a binomial: 210..290)
  EXPECT_EQ(countsOf(after).at("shard-d"), moved);
}

TEST(Rendezvous, ReassignmentOfAShardWhenTheLiveSetChanges) {
  const auto all = cars(12);
  const std::set<std::string> known(all.begin(), all.end());
  const std::vector<std::string> two = {"shard-a", "shard-b"};
  // Alone, shard-a owns everything.
  Reassignment r = reassign("shard-a", {"shard-a"}, known, {});
  EXPECT_EQ(r.gained, std::vector<std::string>(known.begin(), known.end()));
  EXPECT_TRUE(r.lost.empty());
  // shard-b joins: shard-a loses exactly shard-b's vehicles, gains none.
  std::set<std::string> served(known);
  r = reassign("shard-a", two, known, served);
  EXPECT_TRUE(r.gained.empty());
  for (const auto& v : all) {
    const bool lost = std::find(r.lost.begin(), r.lost.end(), v) != r.lost.end();
    EXPECT_EQ(lost, ownerOf(v, two) == "shard-b") << v;
  }
  EXPECT_FALSE(r.lost.empty());
  EXPECT_LT(r.lost.size(), all.size());
  // shard-b, which served nothing, gains the same vehicles.
  const Reassignment b = reassign("shard-b", two, known, {});
  EXPECT_EQ(b.gained, r.lost);
  EXPECT_TRUE(b.lost.empty());
}

}  // namespace
