<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>satyrr_v2_msgs</name>
  <version>2.0.0</version>
  <description>
    SATYRR teleoperation wire protocol, major 2: the messages robot_agent and hmi_agent
    exchange over DDS (topics rt/ROBOT/...), for ROS 2 nodes that list, echo, record or
    drive a SATYRR robot natively. The major version is part of the package name, so peers
    of different layouts never match.
  </description>
  <maintainer email="satyrr@example.org">SATYRR middleware</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
