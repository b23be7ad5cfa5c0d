# cmake -DIN=<our idl file> -DOUT=<output file> -P ros2_dds_idl.cmake
#
# Rewrites one of lanegeo's IDL files (idl/<pkg>/<msg|srv>/<Name>.idl, ROS 2 layouts with
# plain names) into the form the ROS 2 DDS type names need, for a DDS vendor whose code
# generator has no ROS 2 switch (Cyclone DDS's idlc):
#   module pkg { module msg {      ->  module pkg { module msg { module dds_ {
#   struct Name {                   ->  struct Name_ {
#   pkg::msg::Name (a field type)   ->  pkg::msg::dds_::Name_
# and one more closing brace for the dds_ module. The type names on the wire are then
# those of rmw_fastrtps / rmw_cyclonedds (e.g. geometry_msgs::msg::dds_::Pose_).
if(NOT IN OR NOT OUT)
  message(FATAL_ERROR "ros2_dds_idl.cmake: IN and OUT are required")
endif()
file(READ "${IN}" text)
string(REGEX REPLACE "module ([A-Za-z0-9_]+) {\n  module (msg|srv) {"
       "module \\1 {\n  module \\2 { module dds_ {" text "${text}")
string(REGEX REPLACE "struct ([A-Za-z0-9_]+) {" "struct \\1_ {" text "${text}")
string(REGEX REPLACE "([A-Za-z0-9_]+)::(msg|srv)::([A-Za-z0-9_]+)" "\\1::\\2::dds_::\\3_"
       text "${text}")
# The two-level close at the end of the file ("  };" then "};") gets the dds_ module's
# brace; there must be exactly one.
set(close "\n  };\n};")
string(FIND "${text}" "${close}" first)
string(FIND "${text}" "${close}" last REVERSE)
if(first EQUAL -1 OR NOT first EQUAL last)
  message(FATAL_ERROR "${IN}: expected exactly one two-level module close at the end")
endif()
string(REPLACE "${close}" "\n  }; };\n};" text "${text}")
file(WRITE "${OUT}" "// Generated from ${IN} by ros2_dds_idl.cmake; do not edit.\n${text}")
