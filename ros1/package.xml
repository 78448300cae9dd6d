<?xml version="1.0"?>
<!-- Lets rospack and roslaunch find the node: installed as share/autoland/package.xml with the node in
     lib/autoland (docs/onboard.md). -->
<package format="2">
  <name>autoland</name>
  <version>0.1.1</version>
  <description>Landing-site detection for UAVs on collapsed buildings: the autoland_detector node.</description>
  <maintainer email="autoland@localhost">autoland</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>message_filters</depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
