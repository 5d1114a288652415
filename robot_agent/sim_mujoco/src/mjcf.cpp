#include "satyrr/robot/sim_mujoco/mjcf.hpp"

#include <algorithm>
#include <cstdio>
#include <string_view>

#include "satyrr/robot/sim/plant.hpp"

namespace satyrr::robot::sim_mujoco {

namespace {
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// Replaces every {key} of `text` by its value (set-up only).
class Template {
 public:
  explicit Template(std::string text) : text_(std::move(text)) {}
  Template& set(std::string_view key, const std::string& value) {
    // Appended, not "{" + std::string(key) + "}": GCC 12 at -O3 warns a false -Wrestrict on
    // that (GCC bug 105329), an error in the Release tree.
    std::string k;
    k.reserve(key.size() + 2);
    k += '{';
    k += key;
    k += '}';
    for (auto at = text_.find(k); at != std::string::npos; at = text_.find(k, at + value.size())) {
      text_.replace(at, k.size(), value);
    }
    return *this;
  }
  Template& set(std::string_view key, double value) { return set(key, num(value)); }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

constexpr std::string_view kLeg = R"(      <body name="thigh_{side}" pos="0 {y} 0">
        <joint name="hip_{side}" type="hinge" axis="0 -1 0" limited="true" range="{hip_min} {hip_max}" armature="{leg_inertia}"/>
        <inertial pos="0 0 {half_link}" mass="{link_mass}" diaginertia="1e-6 1e-6 1e-6"/>
        <body name="shin_{side}" pos="0 0 {neg_link}">
          <joint name="knee_{side}" type="hinge" axis="0 -1 0"/>
          <inertial pos="0 0 {half_link}" mass="{link_mass}" diaginertia="1e-6 1e-6 1e-6"/>
          <geom name="knee_{side}" type="sphere" size="0.005" contype="2" conaffinity="0" friction="{body_friction} 0 0"/>
          <body name="wheel_{side}" pos="0 0 {neg_link}">
            <joint name="wheel_{side}" type="hinge" axis="0 1 0"/>
            <inertial pos="0 0 0" mass="{wheel_mass}" diaginertia="{wheel_side_inertia} {wheel_inertia} {wheel_side_inertia}"/>
            <geom name="tyre_{side}" type="sphere" size="{wheel_radius}" contype="2" conaffinity="0" condim="3" friction="{tyre_friction} 0 0"/>
          </body>
        </body>
      </body>
)";

constexpr std::string_view kRobot = R"(<mujoco model="satyrr">
  <!-- Written by satyrr::robot::sim_mujoco::satyrr_mjcf (robot_agent/sim_mujoco/src/mjcf.cpp). -->
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="{timestep}" gravity="0 0 {neg_g}" integrator="Euler" cone="elliptic"/>
  <default>
    <geom solref="{solref_time} {solref_damping}"/>
    <equality solref="{eq_time} 1"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="50 50 0.1" contype="0" conaffinity="2" friction="0 0 0"/>
    <body name="torso" pos="0 0 {hip_z}">
      <freejoint name="root"/>
      <inertial pos="0 0 {com_above_hip}" mass="{torso_mass}" diaginertia="{pitch_inertia} {pitch_inertia} {yaw_inertia}"/>
      <geom name="torso" type="box" pos="0 0 {half_top}" size="{half_depth} {half_width} {half_top}" contype="2" conaffinity="0" friction="{body_friction} 0 0"/>
{legs}    </body>
  </worldbody>
  <equality>
    <joint name="belt_left" joint1="knee_left" joint2="hip_left" polycoef="0 -2 0 0 0"/>
    <joint name="belt_right" joint1="knee_right" joint2="hip_right" polycoef="0 -2 0 0 0"/>
  </equality>
</mujoco>
)";
}  // namespace

std::string satyrr_mjcf(const control::RobotModel& m, const sim::SimConfig& c) {
  const double l = m.leg_link_length_m;
  const double wheel_side_inertia = 0.55 * m.wheel_inertia_kgm2;  // disc: >= I_w / 2
  std::string legs;
  for (const auto& [side, y] : {std::pair{"left", 0.5 * m.wheel_separation_m},
                                std::pair{"right", -0.5 * m.wheel_separation_m}}) {
    legs += Template(std::string(kLeg))
                .set("side", side)
                .set("y", y)
                .set("hip_min", sim::kHipStopMinRad)
                .set("hip_max", sim::kHipStopMaxRad)
                .set("leg_inertia", m.leg_inertia_kgm2)
                .set("half_link", -0.5 * l)
                .set("neg_link", -l)
                .set("link_mass", kLinkMassKg)
                .set("body_friction", c.ground_friction)
                .set("wheel_mass", m.wheel_mass_kg)
                .set("wheel_inertia", m.wheel_inertia_kgm2)
                .set("wheel_side_inertia", wheel_side_inertia)
                .set("wheel_radius", m.wheel_radius_m)
                .set("tyre_friction", c.mujoco.tyre_friction)
                .text();
  }
  const double top = std::max(c.body_top_above_hip_m, 0.01);  // a box needs a size
  return Template(std::string(kRobot))
      .set("legs", legs)
      .set("timestep", c.mujoco.timestep_s)
      .set("neg_g", -m.gravity_mps2)
      .set("solref_time", c.mujoco.contact_time_constant_s)
      .set("solref_damping", c.mujoco.contact_damping_ratio)
      .set("eq_time", 2.0 * c.mujoco.timestep_s)
      .set("hip_z", m.wheel_radius_m + m.nominal_height_m)
      .set("com_above_hip", m.com_above_hip_m)
      .set("torso_mass", m.body_mass_kg - 4.0 * kLinkMassKg)
      .set("pitch_inertia", m.body_pitch_inertia_kgm2)
      .set("yaw_inertia", m.body_yaw_inertia_kgm2 - 2.0 * wheel_side_inertia)
      .set("half_top", 0.5 * top)
      .set("half_depth", c.body_half_depth_m)
      .set("half_width", c.mujoco.torso_half_width_m)
      .set("body_friction", c.ground_friction)
      .text();
}

}  // namespace satyrr::robot::sim_mujoco
