# ROS 2-compatible message and service types (field layouts as ROS 2 Humble), generated at
# build time by fastddsgen into the library lanegeo_msgs_idl (tf2_msgs/TFMessage for /tf,
# visualization_msgs/MarkerArray for lanegeo/markers).
# The same lanegeo_msgs types as a ROS 2 package: ros2/lanegeo_msgs/ (not built here; for
# ROS 2 users). lanegeo_fleet: the fleet shards' own keyed types (lanegeo/fleet/*), not ROS 2
# messages.
set(LANEGEO_IDL_FILES
  builtin_interfaces/msg/Time.idl
  builtin_interfaces/msg/Duration.idl
  std_msgs/msg/Header.idl
  std_msgs/msg/ColorRGBA.idl
  geometry_msgs/msg/Point.idl
  geometry_msgs/msg/Quaternion.idl
  geometry_msgs/msg/Vector3.idl
  geometry_msgs/msg/Pose.idl
  geometry_msgs/msg/PoseWithCovariance.idl
  geometry_msgs/msg/PoseWithCovarianceStamped.idl
  geometry_msgs/msg/Twist.idl
  geometry_msgs/msg/TwistWithCovariance.idl
  geometry_msgs/msg/Transform.idl
  geometry_msgs/msg/TransformStamped.idl
  tf2_msgs/msg/TFMessage.idl
  sensor_msgs/msg/CompressedImage.idl
  visualization_msgs/msg/UVCoordinate.idl
  visualization_msgs/msg/MeshFile.idl
  visualization_msgs/msg/Marker.idl
  visualization_msgs/msg/MarkerArray.idl
  nav_msgs/msg/Odometry.idl
  diagnostic_msgs/msg/KeyValue.idl
  diagnostic_msgs/msg/DiagnosticStatus.idl
  diagnostic_msgs/msg/DiagnosticArray.idl
  lanegeo_msgs/msg/LaneMarking.idl
  lanegeo_msgs/msg/LaneMarkingArray.idl
  lanegeo_msgs/msg/LocalizationStatus.idl
  lanegeo_msgs/srv/LoadMap.idl
  lanegeo_fleet/msg/ShardAnnouncement.idl
  lanegeo_fleet/msg/VehicleState.idl
  lanegeo_fleet/msg/FleetStatus.idl
)
lanegeo_idl_library(lanegeo_msgs_idl
  IDL_ROOT ${CMAKE_CURRENT_SOURCE_DIR}
  IDL_FILES ${LANEGEO_IDL_FILES})
