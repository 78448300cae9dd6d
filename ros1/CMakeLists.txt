# The ROS 1 parts (built when AUTOLAND_BUILD_ROS is on and ROS 1 is found; cmake/AutolandRos1.cmake): the
# node autoland_detector, and the library behind `autoland ros play` and `autoland dataset import-bag`.
# Outside the onboard core: the node is a tool around autoland::core.
add_library(autoland_ros1 STATIC src/convert.cpp src/node.cpp src/play.cpp src/bag_import.cpp src/bag_check.cpp src/message_check.cpp)
add_library(autoland::ros1 ALIAS autoland_ros1)
autoland_reader_checks(autoland_ros1)  # bags and ROS messages from outside
target_include_directories(autoland_ros1 PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(autoland_ros1 PUBLIC autoland::core autoland::io autoland_ros1_deps PRIVATE autoland::json ${AUTOLAND_ROSLZ4_LIBRARY} BZip2::BZip2)
# ROS's headers are template-heavy: no unity batches across them.
set_target_properties(autoland_ros1 PROPERTIES UNITY_BUILD OFF)

add_executable(autoland_detector src/node_main.cpp)
target_link_libraries(autoland_detector PRIVATE autoland_ros1)
set(AUTOLAND_ROS_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/package CACHE INTERNAL "")
# The ROS package layout (share/autoland with package.xml and the launch file, the node in lib/autoland), so
# that roslaunch finds pkg="autoland" with the prefix on ROS_PACKAGE_PATH; the node is in bin as well.
install(TARGETS autoland_detector RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT ros)
install(TARGETS autoland_detector RUNTIME DESTINATION lib/autoland COMPONENT ros)
install(FILES package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/autoland COMPONENT ros)
install(FILES ${AUTOLAND_ROS_PACKAGE_DIR}/.catkin DESTINATION . COMPONENT ros)
install(FILES launch/autoland_detector.launch DESTINATION ${CMAKE_INSTALL_DATADIR}/autoland/launch COMPONENT ros)
# The same layout in the build tree, for the tests: build/.../ros1/package/share/autoland, .../lib/autoland.
file(MAKE_DIRECTORY ${AUTOLAND_ROS_PACKAGE_DIR}/share/autoland/launch ${AUTOLAND_ROS_PACKAGE_DIR}/lib/autoland)
configure_file(package.xml ${AUTOLAND_ROS_PACKAGE_DIR}/share/autoland/package.xml COPYONLY)
# catkin_find (roslaunch's search for the node) looks only in prefixes that hold a .catkin marker.
file(TOUCH ${AUTOLAND_ROS_PACKAGE_DIR}/.catkin)
configure_file(launch/autoland_detector.launch ${AUTOLAND_ROS_PACKAGE_DIR}/share/autoland/launch/autoland_detector.launch COPYONLY)
add_custom_command(TARGET autoland_detector POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:autoland_detector> ${AUTOLAND_ROS_PACKAGE_DIR}/lib/autoland/)

if(AUTOLAND_BUILD_TESTS)
  autoland_add_test(NAME ros_convert_test SOURCES test/convert_test.cpp LIBS autoland::ros1)
  autoland_add_test(NAME ros_message_check_test SOURCES test/message_check_test.cpp LIBS autoland::ros1)
  target_include_directories(ros_message_check_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
endif()
