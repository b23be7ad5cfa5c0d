// A fleet behind a Fast DDS discovery server on 127.0.0.1 (fast-discovery-server with
// config/fastdds/discovery-server.xml; the shards on discovery-super-client.xml, the
// replays and the test's own readers on discovery-client.xml, each with this test's port):
// two --fleet shards serve eight real-time `lanegeo replay` vehicles, then a third shard
// joins. Only the vehicles that rendezvous hashing gives the third move to it (each
// vehicle's poses are recorded with the GUID prefix of the writer that sent them), no
// vehicle keeps its old shard's poses for more than one frame after the new shard's first.
#include <gtest/gtest.h>
#include <signal.h>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "geometry_msgs/msg/PoseWithCovarianceStampedPubSubTypes.h"
#include "lanegeo/dds/participant.hpp"
#include "lanegeo/dds/topics.hpp"
#include "lanegeo/io/tum.hpp"
#include "lanegeo/service/rendezvous.hpp"
#include "service_test_support.hpp"

namespace lanegeo::test {
namespace {

namespace fdds = eprosima::fastdds::dds;

constexpr int kVehicles = 8;
constexpr int kFrames = 150;        // 15 s at 10 Hz per vehicle
constexpr double kJoinAfterS = 6.0; // after the replays started
const std::vector<std::string> kFirstShards = {"shard-a", "shard-b"};
const std::vector<std::string> kAllShards = {"shard-a", "shard-b", "shard-c"};

/// A shipped profile with the server's port 11811 replaced by `port`, written to `out`.
std::string profileWithPort(const std::string& name, int port, const std::string& out) {
  std::ifstream in(sourceDir() + "/config/fastdds/" + name);
  std::stringstream s;
  s << in.rdbuf();
  std::string xml = s.str();
  const std::string from = "<port>11811</port>", to = "<port>" + std::to_string(port) + "</port>";
  std::size_t n = 0;
  for (auto at = xml.find(from); at != std::string::npos; at = xml.find(from, at + to.size()), ++n)
    xml.replace(at, from.size(), to);
  if (n != 1) throw std::runtime_error(name + ": expected one server port, found " + std::to_string(n));
  std::ofstream(out) << xml;
  return out;
}

/// Every pose of one vehicle: (stamp in ns, writer's GUID prefix), in arrival order.
class PoseWriters : public fdds::DataReaderListener {
 public:
  void on_data_available(fdds::DataReader* reader) override {
    geometry_msgs::msg::PoseWithCovarianceStamped msg;
    fdds::SampleInfo info;
    for (int i = 0; i < 1000 && reader->take_next_sample(&msg, &info) == ReturnCode_t::RETCODE_OK; ++i) {
      if (!info.valid_data) continue;
      std::ostringstream prefix;
      prefix << info.sample_identity.writer_guid().guidPrefix;
      const std::int64_t ns = std::int64_t{msg.header().stamp().sec()} * 1000000000 + msg.header().stamp().nanosec();
      std::lock_guard<std::mutex> lock(mutex_);
      poses_.emplace_back(ns, prefix.str());
    }
  }
  std::vector<std::pair<std::int64_t, std::string>> poses() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return poses_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::pair<std::int64_t, std::string>> poses_;
};

bool isShard(const std::map<std::string, std::string>& d, const std::string& shard) {
  return d.count("shard_id") && d.at("shard_id") == shard;
}

TEST(FleetJoin, AThirdShardBehindADiscoveryServerTakesOnlyItsShare) {
  TempDir tmp;
  const std::vector<std::string> datasets = simulateFleetDatasets(tmp, kVehicles, 0.4);
  const std::uint32_t domain = serviceTestDomain();
  const int port = 11900 + static_cast<int>(domain % 100U);  // this test's server
  const std::string client = profileWithPort("discovery-client.xml", port, tmp / "client.xml");
  const std::string super_client = profileWithPort("discovery-super-client.xml", port, tmp / "super-client.xml");
  const std::string server_xml = profileWithPort("discovery-server.xml", port, tmp / "server.xml");
  ChildProcess server({"/usr/bin/fast-discovery-server", "-i", "0", "-x", server_xml}, tmp / "server.out",
                      tmp / "server.err");
  for (int i = 0; i < 250 && server.readStdout().find("Server is running") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_NE(server.readStdout().find("Server is running"), std::string::npos) << server.readStderr();

  DiagnosticsMonitor diagnostics(domain, client);
  std::map<std::string, std::unique_ptr<ServiceUnderTest>> shards;
  auto startShard = [&](const std::string& id) {
    ServiceConfigSpec spec;
    spec.startup_map = datasets[0] + "/map.osm";
    spec.allowed_dirs = {tmp.path()};
    spec.extra_service_yaml = fleetShardYaml(id);
    writeServiceConfig(tmp / (id + ".yaml"), spec);
    std::filesystem::create_directories(tmp / id);
    shards[id] = std::make_unique<ServiceUnderTest>(tmp / (id + ".yaml"), tmp / id, domain,
                                                     std::vector<std::string>{}, super_client);
    return shards[id]->started();
  };
  for (const auto& id : kFirstShards) ASSERT_TRUE(startShard(id)) << shards[id]->log();
  for (const auto& id : kFirstShards) {
    const auto d = diagnostics.waitFor([&](const auto& m) { return isShard(m, id) && counter(m, "shards_live") == 2; },
                                       std::chrono::seconds(15));
    ASSERT_EQ(counter(d, "shards_live"), 2U) << id << " does not see both shards through the server";
  }
  std::map<std::string, std::string> before, after;  // vehicle -> owner with 2 and 3 shards
  std::map<std::string, std::uint64_t> count_before, count_after;
  std::set<std::string> moving;
  for (int k = 1; k <= kVehicles; ++k) {
    const std::string ns = "/car" + std::to_string(k);
    before[ns] = service::ownerOf(ns, kFirstShards);
    after[ns] = service::ownerOf(ns, kAllShards);
    count_before[before[ns]]++;
    count_after[after[ns]]++;
    if (after[ns] != before[ns]) moving.insert(ns);
    ASSERT_TRUE(after[ns] == before[ns] || after[ns] == "shard-c") << ns;  // rendezvous: only to the newcomer
  }
  ASSERT_GT(moving.size(), 0U);  // the hash gives shard-c some of these eight names

  // The test's own readers of every vehicle's poses (a CLIENT: it uses these topics itself).
  // The listeners are declared first so that they outlive the participant and its readers
  // (before, they went first while a reader could still call one: a TSan data race).
  std::map<std::string, std::unique_ptr<PoseWriters>> writers;
  dds::ParticipantOptions o;
  o.profile_file = client;
  o.domain_id = domain;
  o.name = "lanegeo_test_pose_writers";
  dds::Participant observer(o);
  for (int k = 1; k <= kVehicles; ++k) {
    const std::string ns = "/car" + std::to_string(k);
    writers[ns] = std::make_unique<PoseWriters>();
    observer.createReader(observer.topic<geometry_msgs::msg::PoseWithCovarianceStampedPubSubType>(
                              dds::topicName(ns, dds::names::kPose)),
                          dds::readerQos(dds::Reliability::Reliable, 100), writers[ns].get());
  }

  const auto start = std::chrono::steady_clock::now();
  FleetReplays replay;
  replay.frames = kFrames;
  replay.profile = client;
  const auto replays = startFleetReplays(tmp, datasets, domain, replay);
  const auto join_at = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(kJoinAfterS));
  for (const auto& id : kFirstShards) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(join_at - std::chrono::steady_clock::now());
    const auto d = diagnostics.waitFor(
        [&](const auto& m) { return isShard(m, id) && counter(m, "vehicles") == count_before[id]; }, left);
    EXPECT_EQ(counter(d, "vehicles"), count_before[id]) << id << " before the join (vehicles found through the server)";
  }
  std::this_thread::sleep_until(join_at);
  ASSERT_TRUE(startShard("shard-c")) << shards["shard-c"]->log();
  for (const auto& id : kAllShards) {
    const auto d = diagnostics.waitFor(
        [&](const auto& m) { return isShard(m, id) && counter(m, "shards_live") == 3 && counter(m, "vehicles") == count_after[id]; },
        std::chrono::seconds(5));
    EXPECT_EQ(counter(d, "vehicles"), count_after[id]) << id << " after the join";
  }
  for (auto& r : replays) {
    const auto code = r->wait(std::chrono::seconds(60));
    ASSERT_EQ(code, std::optional<int>(0)) << r->readStdout() << r->readStderr();
  }

  std::set<std::string> first_prefixes, newcomer;
  for (const auto& [ns, w] : writers) first_prefixes.insert(w->poses().front().second);
  EXPECT_EQ(first_prefixes.size(), 2U) << "two shards' writers before the join";
  for (const auto& [ns, w] : writers) {
    SCOPED_TRACE(ns + ": " + before[ns] + " -> " + after[ns]);
    const auto poses = w->poses();
    ASSERT_FALSE(poses.empty());
    EXPECT_GT(io::readTum(tmp / (ns.substr(1) + ".tum")).size(), static_cast<std::size_t>(kFrames * 3 / 4))
        << "the replay's poses";
    const std::string old_writer = poses.front().second;
    std::int64_t first_new = -1, last_old = -1;
    for (const auto& [stamp, prefix] : poses) {
      if (prefix == old_writer) {
        last_old = std::max(last_old, stamp);
      } else {
        newcomer.insert(prefix);
        if (first_new < 0 || stamp < first_new) first_new = stamp;
      }
    }
    if (!moving.count(ns)) {
      EXPECT_LT(first_new, 0) << "a vehicle that stays was served by another shard";
      continue;
    }
    ASSERT_GE(first_new, 0) << "not moved to shard-c";
    std::size_t twice = 0;  // stamps from the new shard's first on that the old one also published
    for (const auto& [stamp, prefix] : poses) twice += prefix == old_writer && stamp >= first_new;
    EXPECT_LE(twice, 1U) << "served by both shards for more than one handover frame";
    std::cout << ns << " moved: " << poses.size() << " poses seen, " << static_cast<double>(first_new - last_old) * 1e-9
              << " s from the last pose of " << before[ns] << " to the first of shard-c, " << twice
              << " frame(s) served twice\n";
  }
  EXPECT_EQ(newcomer.size(), 1U) << "the moved vehicles' new writer is one shard's";
  for (const auto& p : newcomer) EXPECT_FALSE(first_prefixes.count(p)) << "moved to an old shard";
  const auto c = diagnostics.waitFor([&](const auto& m) { return isShard(m, "shard-c"); }, std::chrono::seconds(3));
  EXPECT_EQ(counter(c, "warm_starts"), moving.size()) << shards["shard-c"]->log();
  std::cout << moving.size() << " of " << kVehicles << " vehicles moved to shard-c\n";
  for (const auto& id : kAllShards) EXPECT_EQ(shards[id]->process().terminate(), std::optional<int>(0)) << id;
  ::kill(server.pid(), SIGINT);  // the server's own shutdown (SIGTERM kills it: 143)
  EXPECT_EQ(server.wait(std::chrono::seconds(5)), std::optional<int>(0)) << server.readStderr();
}

}  // namespace
}  // namespace lanegeo::test
