<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>satyrr_v2_msgs_consumer</name>
  <version>0.0.0</version>
  <description>Test package (tests/ros2_conformance): uses satyrr_v2_msgs as a ROS 2 package would.</description>
  <maintainer email="satyrr@example.org">SATYRR middleware</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <depend>satyrr_v2_msgs</depend>
  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
