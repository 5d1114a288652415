<mujoco model="satyrr">
  <!-- Written by satyrr::robot::sim_mujoco::satyrr_mjcf (robot_agent/sim_mujoco/src/mjcf.cpp). -->
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.0005" gravity="0 0 -9.81" integrator="Euler" cone="elliptic"/>
  <default>
    <geom solref="0.004 1"/>
    <equality solref="0.001 1"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="50 50 0.1" contype="0" conaffinity="2" friction="0 0 0"/>
    <body name="torso" pos="0 0 0.28">
      <freejoint name="root"/>
      <inertial pos="0 0 0.08" mass="6.08" diaginertia="0.12 0.12 0.05835"/>
      <geom name="torso" type="box" pos="0 0 0.125" size="0.08 0.1 0.125" contype="2" conaffinity="0" friction="0.6 0 0"/>
      <body name="thigh_left" pos="0 0.13 0">
        <joint name="hip_left" type="hinge" axis="0 -1 0" limited="true" range="0.05 1.4" armature="0.01"/>
        <inertial pos="0 0 -0.07" mass="0.005" diaginertia="1e-6 1e-6 1e-6"/>
        <body name="shin_left" pos="0 0 -0.14">
          <joint name="knee_left" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.07" mass="0.005" diaginertia="1e-6 1e-6 1e-6"/>
          <geom name="knee_left" type="sphere" size="0.005" contype="2" conaffinity="0" friction="0.6 0 0"/>
          <body name="wheel_left" pos="0 0 -0.14">
            <joint name="wheel_left" type="hinge" axis="0 1 0"/>
            <inertial pos="0 0 0" mass="0.35" diaginertia="0.000825 0.0015 0.000825"/>
            <geom name="tyre_left" type="sphere" size="0.06" contype="2" conaffinity="0" condim="3" friction="0.9 0 0"/>
          </body>
        </body>
      </body>
      <body name="thigh_right" pos="0 -0.13 0">
        <joint name="hip_right" type="hinge" axis="0 -1 0" limited="true" range="0.05 1.4" armature="0.01"/>
        <inertial pos="0 0 -0.07" mass="0.005" diaginertia="1e-6 1e-6 1e-6"/>
        <body name="shin_right" pos="0 0 -0.14">
          <joint name="knee_right" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 -0.07" mass="0.005" diaginertia="1e-6 1e-6 1e-6"/>
          <geom name="knee_right" type="sphere" size="0.005" contype="2" conaffinity="0" friction="0.6 0 0"/>
          <body name="wheel_right" pos="0 0 -0.14">
            <joint name="wheel_right" type="hinge" axis="0 1 0"/>
            <inertial pos="0 0 0" mass="0.35" diaginertia="0.000825 0.0015 0.000825"/>
            <geom name="tyre_right" type="sphere" size="0.06" contype="2" conaffinity="0" condim="3" friction="0.9 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>
    <joint name="belt_left" joint1="knee_left" joint2="hip_left" polycoef="0 -2 0 0 0"/>
    <joint name="belt_right" joint1="knee_right" joint2="hip_right" polycoef="0 -2 0 0 0"/>
  </equality>
</mujoco>
