// The type support every participant registers (lanegeo/dds/type_support.hpp): a payload
// the generated code throws on is refused instead, so a malformed sample on the domain is
// dropped and does not end the process. Reproducers from tests/fuzz (fuzz_cdr_*). And a
// keyed type's getKey from several threads at once gives each sample its own key.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "lanegeo/dds/convert.hpp"
#include "lanegeo/dds/type_support.hpp"
#include "lanegeo_fleet/msg/VehicleStatePubSubTypes.h"
#include "lanegeo_msgs/msg/LaneMarkingArrayPubSubTypes.h"
#include "lanegeo_msgs/srv/LoadMapPubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"

namespace {

using namespace lanegeo;
using eprosima::fastrtps::rtps::SerializedPayload_t;

SerializedPayload_t payloadOf(const std::vector<std::uint8_t>& bytes) {
  SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return payload;
}

// Encapsulation 00 04: an unknown CDR kind (only CDR_BE 00 00, CDR_LE 00 01 and the
// parameter-list kinds 00 02 / 00 03 exist), then a body of zeros.
const std::vector<std::uint8_t> kBadEncapsulation = {0x00, 0x04, 0x00, 0x00, 0, 0, 0, 0, 0, 0, 0, 0};

TEST(TypeSupport, GeneratedCodeThrowsOnAnUnknownEncapsulation) {
  // Why the guard exists: the fastddsgen type lets Fast-CDR's BadParamException escape.
  nav_msgs::msg::OdometryPubSubType raw;
  nav_msgs::msg::Odometry msg;
  SerializedPayload_t payload = payloadOf(kBadEncapsulation);
  EXPECT_ANY_THROW(raw.deserialize(&payload, &msg));
}

TEST(TypeSupport, GuardedTypeRefusesWhatTheGeneratedCodeThrowsOn) {
  const std::uint64_t before = dds::refusedPayloads().load();
  dds::GuardedTypeSupport<nav_msgs::msg::OdometryPubSubType> odometry;
  dds::GuardedTypeSupport<lanegeo_msgs::msg::LaneMarkingArrayPubSubType> markings;
  dds::GuardedTypeSupport<lanegeo_msgs::srv::LoadMap_RequestPubSubType> request;
  nav_msgs::msg::Odometry o;
  lanegeo_msgs::msg::LaneMarkingArray m;
  lanegeo_msgs::srv::LoadMap_Request r;
  SerializedPayload_t p1 = payloadOf(kBadEncapsulation), p2 = payloadOf(kBadEncapsulation),
                      p3 = payloadOf(kBadEncapsulation);
  EXPECT_FALSE(odometry.deserialize(&p1, &o));
  EXPECT_FALSE(markings.deserialize(&p2, &m));
  EXPECT_FALSE(request.deserialize(&p3, &r));
  EXPECT_EQ(dds::refusedPayloads().load(), before + 3);
}

TEST(TypeSupport, GuardedTypeReadsAGoodSampleAndRefusesItTruncated) {
  core::DetectionFrame frame;
  frame.stamp = 12.5;
  core::DetectedMarking marking;
  marking.points = {{1.0, 2.0}, {3.0, 4.0}};
  frame.markings = {marking};
  lanegeo_msgs::msg::LaneMarkingArray msg = dds::toMsg(frame);
  dds::GuardedTypeSupport<lanegeo_msgs::msg::LaneMarkingArrayPubSubType> type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(&msg)());
  ASSERT_TRUE(type.serialize(&msg, &payload));

  lanegeo_msgs::msg::LaneMarkingArray back;
  ASSERT_TRUE(type.deserialize(&payload, &back));
  const core::DetectionFrame read = dds::fromMsg(back);
  EXPECT_EQ(read.stamp, 12.5);
  ASSERT_EQ(read.markings.size(), 1U);
  EXPECT_EQ(read.markings[0].points[1].x(), 3.0);

  payload.length -= 8;  // the last point's y missing
  EXPECT_FALSE(type.deserialize(&payload, &back));
}

// A shard's writer thread and its receive thread compute VehicleState keys on the one type
// object of the participant. Each thread's keys, computed 2000 times on the shared object
// while the other thread does the same, must equal the keys of a type object of its own
// (computed alone first). The generated getKey alone shares its key buffer: under TSan a
// data race, without it now and then another vehicle's handle.
TEST(TypeSupport, GuardedKeyedTypeGivesEachThreadItsOwnKeys) {
  using State = lanegeo_fleet::msg::VehicleState;
  using Handle = eprosima::fastrtps::rtps::InstanceHandle_t;
  constexpr int kVehicles = 8;
  constexpr int kRounds = 250;
  const auto keysOf = [](auto& type, std::vector<State>& states) {
    std::vector<Handle> keys(states.size());
    for (std::size_t i = 0; i < states.size(); ++i) EXPECT_TRUE(type.getKey(&states[i], &keys[i], true));
    return keys;
  };
  std::vector<State> mine(kVehicles), theirs(kVehicles);
  for (int i = 0; i < kVehicles; ++i) {
    mine[static_cast<std::size_t>(i)].vehicle("/car" + std::to_string(i));
    theirs[static_cast<std::size_t>(i)].vehicle("/truck" + std::to_string(100 + i));
  }
  lanegeo_fleet::msg::VehicleStatePubSubType reference;
  const std::vector<Handle> mine_expected = keysOf(reference, mine);
  const std::vector<Handle> theirs_expected = keysOf(reference, theirs);
  ASSERT_NE(mine_expected[0], theirs_expected[0]);

  dds::GuardedTypeSupport<lanegeo_fleet::msg::VehicleStatePubSubType> shared;
  int mine_wrong = 0, theirs_wrong = 0;
  const auto run = [&](std::vector<State>& states, const std::vector<Handle>& expected, int& wrong) {
    for (int r = 0; r < kRounds; ++r) {
      const std::vector<Handle> keys = keysOf(shared, states);
      for (std::size_t i = 0; i < keys.size(); ++i) wrong += keys[i] == expected[i] ? 0 : 1;
    }
  };
  std::thread other([&] { run(theirs, theirs_expected, theirs_wrong); });
  run(mine, mine_expected, mine_wrong);
  other.join();
  EXPECT_EQ(mine_wrong, 0);
  EXPECT_EQ(theirs_wrong, 0);
}

}  // namespace
