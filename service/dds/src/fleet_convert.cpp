#include "lanegeo/dds/fleet_convert.hpp"

#include <stdexcept>

namespace lanegeo::dds {

namespace {

constexpr std::size_t kMaxVehicleName = 128;
constexpr std::size_t kMaxShardId = 64;

}  // namespace

lanegeo_fleet::msg::VehicleState toVehicleStateMsg(const std::string& vehicle, const std::string& shard,
                                                   const core::TrackSnapshot& t) {
  if (vehicle.size() > kMaxVehicleName)
    throw std::invalid_argument("VehicleState: vehicle name '" + vehicle + "' is longer than 128 characters");
  if (shard.size() > kMaxShardId)
    throw std::invalid_argument("VehicleState: shard id '" + shard + "' is longer than 64 characters");
  if (!t.valid) throw std::invalid_argument("VehicleState: the snapshot of '" + vehicle + "' holds no track");
  lanegeo_fleet::msg::VehicleState m;
  m.vehicle(vehicle);
  m.shard_id(shard);
  m.stamp(t.stamp);
  m.x(t.pose.x);
  m.y(t.pose.y);
  m.yaw(t.pose.yaw);
  m.odom_x(t.odometry.x);
  m.odom_y(t.odometry.y);
  m.odom_yaw(t.odometry.yaw);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.covariance()[static_cast<std::size_t>(3 * r + c)] = t.covariance(r, c);
  m.state(static_cast<std::uint8_t>(t.state));
  const std::size_t max = lanegeo_fleet::msg::VehicleState_Constants::MAX_CORRECTIONS;
  const std::size_t first = t.corrections.size() > max ? t.corrections.size() - max : 0;
  for (std::size_t k = first; k < t.corrections.size(); ++k) {
    m.corrections().push_back(t.corrections[k].x);
    m.corrections().push_back(t.corrections[k].y);
    m.corrections().push_back(t.corrections[k].yaw);
  }
  return m;
}

core::TrackSnapshot fromVehicleStateMsg(const lanegeo_fleet::msg::VehicleState& m) {
  core::TrackSnapshot t;
  t.valid = true;
  t.stamp = m.stamp();
  t.pose = {m.x(), m.y(), m.yaw()};
  t.odometry = {m.odom_x(), m.odom_y(), m.odom_yaw()};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) t.covariance(r, c) = m.covariance()[static_cast<std::size_t>(3 * r + c)];
  t.state = static_cast<core::TrackingState>(m.state());
  const auto& c = m.corrections();
  for (std::size_t k = 0; k + 2 < c.size(); k += 3) t.corrections.push_back({c[k], c[k + 1], c[k + 2]});
  return t;
}

}  // namespace lanegeo::dds
