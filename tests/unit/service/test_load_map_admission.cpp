// load_map admission (issue 12): the token bucket and the bound on pending loads with
// hand-made arrival times, and the map thread refusing through a fake edge.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "fake_edge.hpp"
#include "lanegeo/io/map_writer.hpp"
#include "lanegeo/service/load_map_admission.hpp"
#include "lanegeo/service/localization_service.hpp"

namespace {

namespace fs = std::filesystem;
using namespace lanegeo;
using service::Admission;
using service::LoadMapAdmission;
using service::MapLoadResult;

LoadMapAdmission::Clock::time_point at(double s) {
  return LoadMapAdmission::Clock::time_point(std::chrono::microseconds(static_cast<long>(s * 1e6)));
}

service::MapsConfig limits(double rate_per_s, std::size_t burst, std::size_t pending) {
  service::MapsConfig m;
  m.max_requests_per_s = rate_per_s;
  m.request_burst = burst;
  m.max_pending_loads = pending;
  return m;
}

// Rate 2/s, burst 3: three at once, then one token every 0.5 s.
TEST(LoadMapAdmission, TokenBucket) {
  LoadMapAdmission a(limits(2.0, 3, 100));
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.admit(at(0.0)).admission, Admission::Admitted);
    a.answered(at(0.0));
  }
  const auto fourth = a.admit(at(0.0));  // 0 tokens: (1 - 0) / 2 = 0.5 s to the next
  EXPECT_EQ(fourth.admission, Admission::RateLimited);
  EXPECT_NE(fourth.message.find("maps.max_requests_per_s = 2 requests per second (burst 3); retry in 0.50 s"),
            std::string::npos)
      << fourth.message;
  const auto early = a.admit(at(0.25));  // 0.5 tokens: 0.25 s to go
  EXPECT_EQ(early.admission, Admission::RateLimited);
  EXPECT_NE(early.message.find("retry in 0.25 s"), std::string::npos) << early.message;
  EXPECT_EQ(a.admit(at(0.5)).admission, Admission::Admitted);  // 1.0 token
  a.answered(at(0.5));
  EXPECT_EQ(a.admit(at(0.5)).admission, Admission::RateLimited);  // 0 again
  // After a quiet 10 s the bucket holds 3 (its size), not 20.
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.admit(at(10.0)).admission, Admission::Admitted);
    a.answered(at(10.0));
  }
  EXPECT_EQ(a.admit(at(10.0)).admission, Admission::RateLimited);
}

// At most 2 admitted and unanswered when a request arrives.
TEST(LoadMapAdmission, BoundOnPendingLoads) {
  LoadMapAdmission a(limits(1000.0, 100, 2));
  EXPECT_EQ(a.admit(at(0.0)).admission, Admission::Admitted);
  a.answered(at(5.0));
  EXPECT_EQ(a.admit(at(1.0)).admission, Admission::Admitted);  // 1 pending (answered at 5)
  a.answered(at(6.0));
  const auto third = a.admit(at(2.0));  // 2 pending (answered at 5 and 6)
  EXPECT_EQ(third.admission, Admission::TooManyPending);
  EXPECT_NE(third.message.find("2 load_map requests still pending (maps.max_pending_loads = 2)"),
            std::string::npos)
      << third.message;
  EXPECT_EQ(a.admit(at(5.5)).admission, Admission::Admitted);  // only the one answered at 6
  a.answered(at(7.0));
  EXPECT_EQ(a.admit(at(8.0)).admission, Admission::Admitted);  // none
}

// The map thread, through a fake edge: requests handed over before the thread starts all
// arrive before any is answered.
class MapThreadLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("lanegeo_load_map_limits_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "maps");
    io::MapData map;
    map.markings.push_back({1, core::MarkingType::Solid, {{0.0, 0.0}, {20.0, 0.0}}});
    const io::Projection local{io::Projection::Type::Local, {49.0, 8.4}};
    io::writeMap((root_ / "maps" / "map.osm").string(), map, {local, io::MapFormat::Osm});
    config_.maps.allowed_dirs = {(root_ / "maps").string()};
    config_.maps.projection = local;
    config_.diagnostics_period_s = 3600.0;
  }
  void TearDown() override {
    service_.reset();
    fs::remove_all(root_);
  }
  /// The service with a fake edge, not started: its map thread does not run yet.
  void makeService() {
    service_ = std::make_unique<service::LocalizationService>(
        config_, [this](const service::ServiceConfig&, service::EdgeCallbacks cb) {
          auto edge = std::make_unique<test::FakeEdge>(std::move(cb));
          edge_ = edge.get();
          return edge;
        });
  }
  /// Hands `n` requests over (sequence numbers 1..n), all before the map thread runs.
  void handOver(std::size_t n) {
    service::MapRequest request;
    request.url = (root_ / "maps" / "map.osm").string();
    for (std::size_t k = 0; k < n; ++k) {
      service::RequestId id;
      id.sequence = k + 1;
      edge_->callbacks.on_map_request(request, id);
    }
  }
  /// Hands `n` requests over, then starts the map thread; returns the n replies in order.
  std::vector<service::MapReply> requestAtOnce(std::size_t n) {
    makeService();
    handOver(n);
    service_->start();
    EXPECT_TRUE(edge_->waitUntil([&] { return edge_->replies.size() == n; }));
    std::lock_guard<std::mutex> lock(edge_->mutex);
    std::vector<service::MapReply> out;
    for (std::size_t k = 0; k < edge_->replies.size(); ++k) {
      EXPECT_EQ(edge_->replies[k].first.sequence, k + 1);
      out.push_back(edge_->replies[k].second);
    }
    return out;
  }

  fs::path root_;
  service::ServiceConfig config_;
  std::unique_ptr<service::LocalizationService> service_;
  test::FakeEdge* edge_ = nullptr;
};

TEST_F(MapThreadLimits, RateLimitedRequestsAreRefusedNotLoaded) {
  config_.maps.max_requests_per_s = 0.001;  // no token comes back during the test
  config_.maps.request_burst = 2;
  config_.maps.max_pending_loads = 100;
  const auto replies = requestAtOnce(5);
  ASSERT_EQ(replies.size(), 5U);
  for (std::size_t k = 0; k < 5; ++k) {
    if (k < 2) {
      EXPECT_EQ(replies[k].result, MapLoadResult::Success) << replies[k].message;
      EXPECT_EQ(replies[k].markings, 1U);
    } else {
      EXPECT_EQ(replies[k].result, MapLoadResult::UndefinedFailure);
      EXPECT_NE(replies[k].message.find("maps.max_requests_per_s"), std::string::npos) << replies[k].message;
      EXPECT_EQ(replies[k].markings, 0U);
    }
  }
  EXPECT_EQ(service_->stats().map_requests, 5U);
  EXPECT_EQ(service_->stats().map_requests_failed, 3U);
}

TEST_F(MapThreadLimits, RequestsBeyondThePendingBoundAreRefused) {
  config_.maps.max_pending_loads = 1;
  const auto replies = requestAtOnce(3);
  ASSERT_EQ(replies.size(), 3U);
  EXPECT_EQ(replies[0].result, MapLoadResult::Success) << replies[0].message;
  for (std::size_t k = 1; k < 3; ++k) {
    EXPECT_EQ(replies[k].result, MapLoadResult::UndefinedFailure);
    EXPECT_NE(replies[k].message.find("maps.max_pending_loads = 1"), std::string::npos) << replies[k].message;
  }
}

TEST_F(MapThreadLimits, AFloodBeyondTheQueueIsDroppedAndCounted) {
  config_.maps.max_requests_per_s = 0.001;
  config_.maps.request_burst = 1;
  const std::size_t capacity = service::MapRequestQueue::kCapacity;
  makeService();
  handOver(capacity + 10);
  service_->start();
  EXPECT_TRUE(edge_->waitUntil([&] { return edge_->replies.size() == capacity; }));
  EXPECT_TRUE(edge_->waitUntil([&] { return service_->stats().map_requests == capacity + 10; }));
  EXPECT_EQ(service_->stats().map_requests_failed, capacity + 9);  // one loaded
}

}  // namespace
