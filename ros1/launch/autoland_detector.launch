<!-- autoland_detector on a depth camera (docs/onboard.md, "The ROS node").
     roslaunch autoland_detector.launch depth:=/zed/depth/depth_registered info:=/zed/depth/camera_info
     The node's parameters have the command line's names and checks; any of the method's parameters goes
     under params (for example params: {canny_low_m: 0.06}). -->
<launch>
  <arg name="depth" default="depth" doc="sensor_msgs/Image: 32FC1 metres or 16UC1 millimetres"/>
  <arg name="info" default="camera_info" doc="sensor_msgs/CameraInfo of the depth image"/>
  <arg name="odom" default="odom" doc="nav_msgs/Odometry of the camera, with pose_source odometry"/>
  <arg name="pose_source" default="tf" doc="tf (world_frame to the image's frame) or odometry"/>
  <arg name="world_frame" default="world"/>
  <arg name="preset" default="" doc="sim, real or emergency (empty: sim, or emergency for low-battery)"/>
  <arg name="situation" default="planned" doc="planned, low-battery or lost-link"/>
  <arg name="remote_station" default="[0, 0, 0]" doc="[x, y, z] in world_frame, for lost-link"/>
  <arg name="uav_radius" default="0.26"/>
  <arg name="site_capacity" default="20000"/>

  <node name="autoland_detector" pkg="autoland" type="autoland_detector" output="screen" required="true">
    <remap from="depth" to="$(arg depth)"/>
    <remap from="camera_info" to="$(arg info)"/>
    <remap from="odom" to="$(arg odom)"/>
    <param name="pose_source" value="$(arg pose_source)"/>
    <param name="world_frame" value="$(arg world_frame)"/>
    <param name="preset" value="$(arg preset)"/>
    <param name="situation" value="$(arg situation)"/>
    <rosparam param="remote_station" subst_value="true">$(arg remote_station)</rosparam>
    <param name="uav_radius" value="$(arg uav_radius)"/>
    <param name="site_capacity" value="$(arg site_capacity)"/>
  </node>
</launch>
