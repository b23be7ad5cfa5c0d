# ROS 2 package of the lanegeo_msgs types, for ROS 2 users (colcon build in a ROS 2
# workspace). Not part of lanegeo's own build, which generates the same types from ../../.
cmake_minimum_required(VERSION 3.8)
project(lanegeo_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/LaneMarking.msg"
  "msg/LaneMarkingArray.msg"
  "msg/LocalizationStatus.msg"
  "srv/LoadMap.srv"
  DEPENDENCIES std_msgs geometry_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
