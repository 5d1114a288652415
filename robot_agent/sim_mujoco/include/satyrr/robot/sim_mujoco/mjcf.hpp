#pragma once
// The MJCF (MuJoCo XML) of SATYRR, written at run time from the plant's numbers (the model:
// section of robot_model.yaml with the sim: scales, and sim.mujoco / sim.ground), so the
// MuJoCo plant and the analytic one simulate the same robot. model/satyrr.xml is this text
// for deploy/config/robot_model.yaml (tests/sim_mujoco keeps it in step).
//
// Bodies (x forward, y left, z up; the torso frame's origin is the hip axis' midpoint):
//   torso    free joint; mass m_o - the four leg links, CoM com_above_hip_m above the hips,
//            inertia [pitch, pitch, yaw - wheels' own] (roll assumed equal to pitch); a box
//            from the hip axis to body_top_above_hip_m, +-body_half_depth_m fore-aft (falls).
//   thigh_*  hip hinge (axis -y: theta_1 > 0 swings the knee forward), range = the hard
//            stops, armature = leg_inertia_kgm2; link l down to the knee (a small sphere).
//   shin_*   knee hinge, held at -2 theta_1 by a joint equality (the 1:2 belt), so the wheel
//            moves on the straight line below the hip: h = 2 l cos theta_1.
//   wheel_*  wheel hinge (axis +y); a sphere of wheel_radius_m as the tyre (one contact point,
//            sliding friction sim.mujoco.tyre_friction: the wheel can slip), m_w, I_w.
//   floor    a plane; friction 0 (MuJoCo takes the larger of two geoms' coefficients, so the
//            tyre's and the body's own apply).
// Leg links weigh kLinkMassKg each (MuJoCo needs mass on moving bodies).
#include <string>

#include "satyrr/robot/control/robot_model.hpp"
#include "satyrr/robot/sim/sim_config.hpp"

namespace satyrr::robot::sim_mujoco {

inline constexpr double kLinkMassKg = 0.005;

// `model`: the plant's parameters (Plant::model(): scales applied); `config`: the rest.
std::string satyrr_mjcf(const control::RobotModel& model, const sim::SimConfig& config);

}  // namespace satyrr::robot::sim_mujoco
