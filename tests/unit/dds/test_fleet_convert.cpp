// lanegeo_fleet/VehicleState <-> core::TrackSnapshot (fleet_convert.hpp): a round trip keeps
// every field, the Psi window is cut to the newest 32, names beyond the bounds are refused,
// and the type's serialised size is bounded as its IDL comment says.
#include <gtest/gtest.h>

#include "lanegeo/dds/fleet_convert.hpp"
#include "lanegeo_fleet/msg/VehicleStatePubSubTypes.h"

namespace {

using namespace lanegeo;

core::TrackSnapshot sampleTrack(std::size_t corrections) {
  core::TrackSnapshot t;
  t.valid = true;
  t.stamp = 1700000000.123456789;
  t.pose = {412.5, -73.25, 1.25};
  t.odometry = {410.0, -72.0, 1.2};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) t.covariance(r, c) = 0.01 * (r + 1) + 0.001 * c;
  t.state = core::TrackingState::Degraded;
  for (std::size_t k = 0; k < corrections; ++k)
    t.corrections.push_back({0.01 * static_cast<double>(k), -0.02, 0.001 * static_cast<double>(k)});
  return t;
}

TEST(FleetConvert, VehicleStateRoundTripKeepsEveryField) {
  const core::TrackSnapshot t = sampleTrack(10);
  const auto m = dds::toVehicleStateMsg("/car17", "shard-a", t);
  EXPECT_EQ(std::string(m.vehicle().c_str()), "/car17");
  EXPECT_EQ(std::string(m.shard_id().c_str()), "shard-a");
  EXPECT_EQ(m.corrections().size(), 30U);
  EXPECT_EQ(m.state(), 2);  // LocalizationStatus DEGRADED
  const core::TrackSnapshot back = dds::fromVehicleStateMsg(m);
  EXPECT_TRUE(back.valid);
  EXPECT_EQ(back.stamp, t.stamp);
  EXPECT_EQ(back.pose.x, t.pose.x);
  EXPECT_EQ(back.pose.y, t.pose.y);
  EXPECT_EQ(back.pose.yaw, t.pose.yaw);
  EXPECT_EQ(back.odometry.x, t.odometry.x);
  EXPECT_EQ(back.odometry.yaw, t.odometry.yaw);
  EXPECT_EQ(back.covariance, t.covariance);
  EXPECT_EQ(back.state, t.state);
  ASSERT_EQ(back.corrections.size(), 10U);
  EXPECT_EQ(back.corrections[9].x, t.corrections[9].x);
  EXPECT_EQ(back.corrections[9].yaw, t.corrections[9].yaw);
}

TEST(FleetConvert, OnlyTheNewest32CorrectionsAndWholeTriplesAreKept) {
  const core::TrackSnapshot t = sampleTrack(40);
  auto m = dds::toVehicleStateMsg("/car1", "a", t);
  ASSERT_EQ(m.corrections().size(), 96U);
  EXPECT_EQ(m.corrections()[0], t.corrections[8].x);  // 40 - 32 = 8 oldest dropped
  m.corrections().pop_back();                          // a broken triple from the network
  EXPECT_EQ(dds::fromVehicleStateMsg(m).corrections.size(), 31U);
}

TEST(FleetConvert, NamesBeyondTheBoundsAndEmptyTracksAreRefused) {
  EXPECT_THROW(dds::toVehicleStateMsg(std::string(129, 'v'), "a", sampleTrack(1)), std::invalid_argument);
  EXPECT_THROW(dds::toVehicleStateMsg("/car1", std::string(65, 's'), sampleTrack(1)), std::invalid_argument);
  EXPECT_NO_THROW(dds::toVehicleStateMsg(std::string(128, 'v'), std::string(64, 's'), sampleTrack(1)));
  EXPECT_THROW(dds::toVehicleStateMsg("/car1", "a", core::TrackSnapshot{}), std::invalid_argument);
}

TEST(FleetConvert, VehicleStateIsBoundedBelow1400Bytes) {
  lanegeo_fleet::msg::VehicleStatePubSubType type;
  EXPECT_TRUE(type.m_isGetKeyDefined);  // keyed by vehicle
  EXPECT_LE(type.m_typeSize, 1400U);    // the largest serialised sample (+ encapsulation)
  EXPECT_GT(type.m_typeSize, 96U * 8U); // it does hold the 96 doubles
}

}  // namespace
