# ROS 1 from Debian's packages (docs/platform-notes.md, docs/onboard.md): sets AUTOLAND_HAVE_ROS and, when
# found, the INTERFACE target autoland_ros1_deps with every include directory and library the node, the
# player and the bag import need.
#  - The message and client packages come through their catkin CMake configurations; catkin's CMake runs
#    Python and needs Debian's python3 with catkin_pkg, whatever python3 comes first on PATH.
#  - rosbag's and image_transport's configurations reach into Debian's ROS 2 packaging (ament) and fail: the
#    bag libraries are found by their files, with the include directories of the plugin headers rosbag/bag.h
#    includes (pluginlib, class_loader, rcpputils, rcutils, ament_index_cpp). image_transport is not used:
#    the node subscribes to sensor_msgs/Image itself.
set(AUTOLAND_HAVE_ROS OFF)
find_program(AUTOLAND_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(AUTOLAND_SYSTEM_PYTHON AND NOT PYTHON_EXECUTABLE)
  set(PYTHON_EXECUTABLE ${AUTOLAND_SYSTEM_PYTHON} CACHE FILEPATH "Python for catkin's CMake")
endif()
set(_ros_packages roscpp std_msgs sensor_msgs geometry_msgs visualization_msgs nav_msgs diagnostic_msgs tf2_ros
    message_filters cv_bridge)
set(_ros_missing "")
# catkin's CMake, which the message packages' configurations load, declares option(BUILD_SHARED_LIBS ON): it
# would turn every library of this project shared (and their private dependencies would stop reaching the
# programs). Put it back as it was.
set(_ros_had_shared_libs OFF)
if(DEFINED CACHE{BUILD_SHARED_LIBS})
  set(_ros_had_shared_libs ON)
endif()
foreach(_p IN LISTS _ros_packages)
  find_package(${_p} QUIET)
  if(NOT ${_p}_FOUND)
    list(APPEND _ros_missing ${_p})
  endif()
endforeach()
if(NOT _ros_had_shared_libs)
  unset(BUILD_SHARED_LIBS CACHE)
  unset(BUILD_SHARED_LIBS)
endif()
find_library(AUTOLAND_ROSBAG_LIBRARY rosbag)
find_library(AUTOLAND_ROSBAG_STORAGE_LIBRARY rosbag_storage)
find_path(AUTOLAND_ROSBAG_INCLUDE rosbag/bag.h)
# The bag check before rosbag reads a file (ros1/src/bag_check.cpp) decompresses chunks as rosbag does.
find_library(AUTOLAND_ROSLZ4_LIBRARY roslz4)
find_path(AUTOLAND_ROSLZ4_INCLUDE roslz4/lz4s.h)
find_package(BZip2 QUIET)
if(NOT BZip2_FOUND)
  set(AUTOLAND_BZIP2 "")
else()
  set(AUTOLAND_BZIP2 ON)
endif()
find_path(AUTOLAND_PLUGINLIB_INCLUDE pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib)
find_path(AUTOLAND_CLASS_LOADER_INCLUDE class_loader/class_loader_core.hpp PATH_SUFFIXES class_loader)
find_path(AUTOLAND_RCPPUTILS_INCLUDE rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils)
find_path(AUTOLAND_RCUTILS_INCLUDE rcutils/types.h PATH_SUFFIXES rcutils)
find_path(AUTOLAND_AMENT_INDEX_INCLUDE ament_index_cpp/get_package_prefix.hpp PATH_SUFFIXES ament_index_cpp)
foreach(_v AUTOLAND_ROSBAG_LIBRARY AUTOLAND_ROSBAG_STORAGE_LIBRARY AUTOLAND_ROSBAG_INCLUDE AUTOLAND_ROSLZ4_LIBRARY AUTOLAND_ROSLZ4_INCLUDE AUTOLAND_BZIP2 AUTOLAND_PLUGINLIB_INCLUDE
           AUTOLAND_CLASS_LOADER_INCLUDE AUTOLAND_RCPPUTILS_INCLUDE AUTOLAND_RCUTILS_INCLUDE AUTOLAND_AMENT_INDEX_INCLUDE)
  if(NOT ${_v})
    list(APPEND _ros_missing ${_v})
  endif()
endforeach()
if(_ros_missing)
  message(STATUS "ROS 1 not found (missing: ${_ros_missing}): the autoland_detector node, `autoland ros play` and "
                 "`autoland dataset import-bag` are not built (scripts/install-deps.sh --tests installs ROS)")
  return()
endif()
set(AUTOLAND_HAVE_ROS ON)
add_library(autoland_ros1_deps INTERFACE)
set(_ros_includes ${AUTOLAND_ROSBAG_INCLUDE} ${AUTOLAND_PLUGINLIB_INCLUDE} ${AUTOLAND_CLASS_LOADER_INCLUDE}
    ${AUTOLAND_RCPPUTILS_INCLUDE} ${AUTOLAND_RCUTILS_INCLUDE} ${AUTOLAND_AMENT_INDEX_INCLUDE})
set(_ros_libraries ${AUTOLAND_ROSBAG_LIBRARY} ${AUTOLAND_ROSBAG_STORAGE_LIBRARY})
foreach(_p IN LISTS _ros_packages)
  list(APPEND _ros_includes ${${_p}_INCLUDE_DIRS})
  list(APPEND _ros_libraries ${${_p}_LIBRARIES})
endforeach()
list(REMOVE_DUPLICATES _ros_includes)
target_include_directories(autoland_ros1_deps SYSTEM INTERFACE ${_ros_includes})
target_link_libraries(autoland_ros1_deps INTERFACE ${_ros_libraries})
message(STATUS "ROS 1 found: building the autoland_detector node, `autoland ros play` and `autoland dataset import-bag`")
