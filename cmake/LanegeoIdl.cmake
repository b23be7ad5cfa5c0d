# lanegeo_idl_library(<target> IDL_ROOT <dir> IDL_FILES <pkg/kind/Name.idl ...>)
#
# Generates C++ types and TopicDataTypes from IDL with fastddsgen at build time and builds
# them into a static library <target>. One fastddsgen run per IDL file, each into its own
# output folder (<build>/idl_gen/<pkg>/<kind>/<Name>/), so parallel builds never write the
# same file twice. fastddsgen also re-emits the types an IDL file includes; only the file's
# own Name.cxx / NamePubSubTypes.cxx are compiled from each folder. Each run also has a
# temporary directory of its own (-t): fastddsgen preprocesses every IDL file it reads into
# <tmp>/<Name>.idl.cc, /tmp by default, so two runs reading the same file at once (in one
# make -j2, or in two builds on one machine) wrote over each other's: truncated headers
# (PoseWithCovarianceStamped/Pose.h of 1706 bytes) or a NullPointerException in fastddsgen.
#
# Generated headers include a type of the same folder by base name ("Point.h") and a type
# of another package by its path ("builtin_interfaces/msg/Time.h"), so each run's own
# headers are also copied into one ROS-like tree, <build>/idl_include/<pkg>/<kind>/, the
# only include directory consumers see:
#   #include "geometry_msgs/msg/PoseWithCovarianceStampedPubSubTypes.h"
#
# Flags: -typeros2 gives the ROS 2 (rmw_fastrtps) type names, e.g.
# geometry_msgs::msg::dds_::Pose_; -cs makes the IDL grammar case sensitive.
# Generated code is not passed through lanegeo_target_warnings().
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

function(lanegeo_idl_library target)
  cmake_parse_arguments(A "" "IDL_ROOT" "IDL_FILES" ${ARGN})
  set(all_idl "")
  foreach(rel ${A_IDL_FILES})
    list(APPEND all_idl ${A_IDL_ROOT}/${rel})
  endforeach()
  set(sources "")
  foreach(rel ${A_IDL_FILES})
    get_filename_component(name ${rel} NAME_WE)
    get_filename_component(subdir ${rel} DIRECTORY)
    set(out ${CMAKE_BINARY_DIR}/idl_gen/${subdir}/${name})
    set(inc ${CMAKE_BINARY_DIR}/idl_include/${subdir})
    set(outputs ${out}/${name}.h ${out}/${name}.cxx
                ${out}/${name}PubSubTypes.h ${out}/${name}PubSubTypes.cxx
                ${inc}/${name}.h ${inc}/${name}PubSubTypes.h)
    set(tmp ${CMAKE_BINARY_DIR}/idl_gen_tmp/${subdir}/${name})
    add_custom_command(
      OUTPUT ${outputs}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${out} ${tmp}
      COMMAND ${FASTDDSGEN_EXECUTABLE} -cs -typeros2 -replace -t ${tmp}/
              -I ${A_IDL_ROOT} -d ${out} ${A_IDL_ROOT}/${rel}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${inc}
      COMMAND ${CMAKE_COMMAND} -E copy ${out}/${name}.h ${out}/${name}PubSubTypes.h ${inc}/
      # Depends on every IDL file: an included type's change regenerates its includers.
      DEPENDS ${all_idl}
      COMMENT "fastddsgen ${rel}"
      VERBATIM)
    list(APPEND sources ${out}/${name}.cxx ${out}/${name}PubSubTypes.cxx)
  endforeach()
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} SYSTEM PUBLIC ${CMAKE_BINARY_DIR}/idl_include)
  target_link_libraries(${target} PUBLIC fastrtps fastcdr)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
