<?xml version="1.0"?>
<!-- The repository (and an installed share/swz) as a ROS package named swz, so that ROS tools resolve
     the shipped robots' mesh URIs package://swz/meshes/...: set ROS_PACKAGE_PATH to the folder that
     holds this file (README.md, "ROS and other URDF tools"). swz itself needs no ROS. -->
<package format="3">
  <name>swz</name>
  <version>0.1.0</version>
  <description>
    Safe working zones of 3-RRS parallel manipulators (Patel et al. 2017), and the robot descriptions it
    ships: robots/*.urdf (with SRDF collision lists) and their meshes in meshes/.
  </description>
  <maintainer email="swz@example.org">swz developers</maintainer>
  <license file="LICENSE">BSD-3-Clause</license>
  <buildtool_depend>cmake</buildtool_depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
