#include "satyrr/robot/sim_mujoco/mujoco_plant.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "satyrr/robot/sim_mujoco/mjcf.hpp"

namespace satyrr::robot::sim_mujoco {

namespace {
constexpr std::size_t kHipL = index(Motor::kHipLeft);
constexpr std::size_t kHipR = index(Motor::kHipRight);
constexpr std::size_t kWheelL = index(Motor::kWheelLeft);
constexpr std::size_t kWheelR = index(Motor::kWheelRight);

// MuJoCo's model from MJCF text, through a virtual file system (set-up only).
mjModel* load_model(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  const char* name = "satyrr.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::invalid_argument("MujocoPlant: cannot make the model's virtual file");
  }
  const int file = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[file], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr)
    throw std::invalid_argument(std::string("MujocoPlant: MuJoCo refused the model: ") + error);
  return m;
}

struct Euler {
  double roll_rad, pitch_rad, yaw_rad;
};
Euler euler_zyx(const mjtNum* q) {  // q = (w, x, y, z)
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y)),
          std::asin(std::clamp(2.0 * (w * y - z * x), -1.0, 1.0)),
          std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))};
}
}  // namespace

// Indices into the model, looked up once.
struct MujocoPlant::Ids {
  int torso = -1, torso_geom = -1;
  std::array<int, 2> wheel_body{}, tyre_geom{}, knee_geom{};
  std::array<int, 2> hip_qpos{}, knee_qpos{}, wheel_qpos{};  // [left, right]
  std::array<int, 2> hip_dof{}, knee_dof{}, wheel_dof{};
};

MujocoPlant::MujocoPlant(const sim::SimConfig& config)
    : Plant(config), ids_(std::make_unique<Ids>()) {
  model_ = load_model(satyrr_mjcf(model(), this->config()));
  data_ = mj_makeData(model_);
  if (data_ == nullptr) {
    mj_deleteModel(model_);
    throw std::invalid_argument("MujocoPlant: mj_makeData failed");
  }
  auto id = [&](int type, const std::string& name) {
    const int i = mj_name2id(model_, type, name.c_str());
    if (i < 0) throw std::logic_error("MujocoPlant: no " + name + " in the MJCF");
    return i;
  };
  Ids& ids = *ids_;
  ids.torso = id(mjOBJ_BODY, "torso");
  ids.torso_geom = id(mjOBJ_GEOM, "torso");
  const std::array<std::string, 2> sides{"left", "right"};
  for (std::size_t s = 0; s < 2; ++s) {
    ids.wheel_body[s] = id(mjOBJ_BODY, "wheel_" + sides[s]);
    ids.tyre_geom[s] = id(mjOBJ_GEOM, "tyre_" + sides[s]);
    ids.knee_geom[s] = id(mjOBJ_GEOM, "knee_" + sides[s]);
    const int hip = id(mjOBJ_JOINT, "hip_" + sides[s]);
    const int knee = id(mjOBJ_JOINT, "knee_" + sides[s]);
    const int wheel = id(mjOBJ_JOINT, "wheel_" + sides[s]);
    ids.hip_qpos[s] = model_->jnt_qposadr[hip];
    ids.knee_qpos[s] = model_->jnt_qposadr[knee];
    ids.wheel_qpos[s] = model_->jnt_qposadr[wheel];
    ids.hip_dof[s] = model_->jnt_dofadr[hip];
    ids.knee_dof[s] = model_->jnt_dofadr[knee];
    ids.wheel_dof[s] = model_->jnt_dofadr[wheel];
  }
  sim::PlantState initial;
  initial.pitch_rad = config.initial_pitch_rad;
  const double th1 = control::hip_angle_for_height_rad(model(), model().nominal_height_m);
  initial.hip_angle_rad = {th1, th1};
  reset(initial);
}

MujocoPlant::~MujocoPlant() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void MujocoPlant::reset(const sim::PlantState& p) {
  reset_common();
  mj_resetData(model_, data_);
  const control::RobotModel& rm = model();
  const Ids& ids = *ids_;
  const double r = rm.wheel_radius_m, half_track = 0.5 * rm.wheel_separation_m;
  const double h = 0.5 * (control::leg_height_m(rm, p.hip_angle_rad[0]) +
                          control::leg_height_m(rm, p.hip_angle_rad[1]));
  const double hd =
      0.5 * (control::leg_jacobian_m_per_rad(rm, p.hip_angle_rad[0]) * p.hip_rate_radps[0] +
             control::leg_jacobian_m_per_rad(rm, p.hip_angle_rad[1]) * p.hip_rate_radps[1]);
  const double th = p.pitch_rad, g = p.yaw_rad;
  const double cy = std::cos(0.5 * g), sy = std::sin(0.5 * g);
  const double cp = std::cos(0.5 * th), sp = std::sin(0.5 * th);
  mjtNum* q = data_->qpos;
  // Torso: hip midpoint h along the tilted hip-wheel line above the axle; yaw then pitch.
  const double up[3] = {std::sin(th) * std::cos(g), std::sin(th) * std::sin(g), std::cos(th)};
  q[0] = p.pos_x_m + h * up[0];
  q[1] = p.pos_y_m + h * up[1];
  q[2] = r + h * up[2];
  q[3] = cy * cp;
  q[4] = -sy * sp;
  q[5] = cy * sp;
  q[6] = sy * cp;
  mjtNum* v = data_->qvel;
  // World angular velocity (0, thd, 0) turned by yaw, plus (0, 0, gd); body frame for qvel.
  const double w_world[3] = {-std::sin(g) * p.pitch_rate_radps, std::cos(g) * p.pitch_rate_radps,
                             p.yaw_rate_radps};
  const double axle_v[3] = {p.xd_mps * std::cos(g), p.xd_mps * std::sin(g), 0.0};
  const double arm[3] = {h * up[0], h * up[1], h * up[2]};
  v[0] = axle_v[0] + w_world[1] * arm[2] - w_world[2] * arm[1] + hd * up[0];
  v[1] = axle_v[1] + w_world[2] * arm[0] - w_world[0] * arm[2] + hd * up[1];
  v[2] = axle_v[2] + w_world[0] * arm[1] - w_world[1] * arm[0] + hd * up[2];
  v[3] = -p.yaw_rate_radps * std::sin(th);
  v[4] = p.pitch_rate_radps;
  v[5] = p.yaw_rate_radps * std::cos(th);
  for (std::size_t s = 0; s < 2; ++s) {
    const double side = s == 0 ? -1.0 : 1.0;  // left wheel: x - r_c/2 gamma
    const double th1 = p.hip_angle_rad[s], th1d = p.hip_rate_radps[s];
    const double psi = (p.x_m + side * half_track * g) / r - th;
    const double psid = (p.xd_mps + side * half_track * p.yaw_rate_radps) / r - p.pitch_rate_radps;
    q[ids.hip_qpos[s]] = th1;
    q[ids.knee_qpos[s]] = -2.0 * th1;
    q[ids.wheel_qpos[s]] = psi - th1;  // psi = q_wheel - (q_hip + q_knee), q_knee = -2 th1
    v[ids.hip_dof[s]] = th1d;
    v[ids.knee_dof[s]] = -2.0 * th1d;
    v[ids.wheel_dof[s]] = psid - th1d;
  }
  mj_forward(model_, data_);
  x_m_ = p.x_m;
  yaw_offset_rad_ = 0.0;
  last_raw_yaw_rad_ = euler_zyx(data_->qpos + 3).yaw_rad;
  yaw_offset_rad_ = g - last_raw_yaw_rad_;
  steps_ = 0;
}

double MujocoPlant::hip_angle_rad(int leg) const noexcept {
  return data_->qpos[ids_->hip_qpos[leg]];
}

sim::JointStates MujocoPlant::joint_states() const noexcept {
  const Ids& ids = *ids_;
  const mjtNum* q = data_->qpos;
  const mjtNum* v = data_->qvel;
  sim::JointStates j{};
  for (std::size_t s = 0; s < 2; ++s) {
    sim::JointState& hip = j[s == 0 ? kHipL : kHipR];
    hip.position_rad = q[ids.hip_qpos[s]];
    hip.velocity_radps = v[ids.hip_dof[s]];
    sim::JointState& wheel = j[s == 0 ? kWheelL : kWheelR];
    // Relative to the body: the shin turns -(q_hip + q_knee) about +y from the torso.
    wheel.position_rad = q[ids.wheel_qpos[s]] - q[ids.hip_qpos[s]] - q[ids.knee_qpos[s]];
    wheel.velocity_radps = v[ids.wheel_dof[s]] - v[ids.hip_dof[s]] - v[ids.knee_dof[s]];
  }
  for (std::size_t i = 0; i < kMotorCount; ++i) j[i].torque_nm = applied_torque_nm_[i];
  return j;
}

bool MujocoPlant::body_touches_floor() const noexcept {
  const Ids& ids = *ids_;
  for (int i = 0; i < data_->ncon; ++i) {
    for (const int g : {data_->contact[i].geom1, data_->contact[i].geom2}) {
      if (g == ids.torso_geom || g == ids.knee_geom[0] || g == ids.knee_geom[1]) return true;
    }
  }
  return false;
}

void MujocoPlant::step_once(double h_s) noexcept {
  const Ids& ids = *ids_;
  model_->opt.timestep = h_s;
  apply_due_commands();
  mj_step1(model_, data_);  // positions, velocities, contacts of this instant
  const sim::JointStates joints = joint_states();
  std::array<double, kMotorCount> tau{};
  for (std::size_t i = 0; i < kMotorCount; ++i) {
    tau[i] = motor_torque_nm(i, joints[i].position_rad, joints[i].velocity_radps, true);
  }
  applied_torque_nm_ = tau;
  mju_zero(data_->qfrc_applied, model_->nv);
  mju_zero(data_->xfrc_applied, 6 * model_->nbody);
  const double hip_b = config().hip_viscous_friction_nm_s_per_rad;
  const bool reacts = model().wheel_torque_reacts_on_body;
  for (std::size_t s = 0; s < 2; ++s) {
    const sim::JointState& hip = joints[s == 0 ? kHipL : kHipR];
    data_->qfrc_applied[ids.hip_dof[s]] = tau[s == 0 ? kHipL : kHipR] - hip_b * hip.velocity_radps;
    const std::size_t w = s == 0 ? kWheelL : kWheelR;
    const double t = tau[w] + wheel_friction_nm(joints[w].velocity_radps);
    const mjtNum* rot = data_->xmat + 9 * ids.wheel_body[s];  // axle = the wheel's y axis
    mjtNum* on_wheel = data_->xfrc_applied + 6 * ids.wheel_body[s];
    mjtNum* on_torso = data_->xfrc_applied + 6 * ids.torso;
    for (int k = 0; k < 3; ++k) {
      on_wheel[3 + k] += t * rot[3 * k + 1];
      if (reacts) on_torso[3 + k] -= t * rot[3 * k + 1];
    }
  }
  const double yaw = euler_zyx(data_->qpos + 3).yaw_rad;
  data_->xfrc_applied[6 * ids.torso + 0] += push_force_n() * std::cos(yaw);
  data_->xfrc_applied[6 * ids.torso + 1] += push_force_n() * std::sin(yaw);
  const bool touching = body_touches_floor();
  double speed = 0.0;
  if (touching && !ground_contact()) {
    mjtNum vel[6];
    mj_objectVelocity(model_, data_, mjOBJ_BODY, ids.torso, vel, 0);
    speed = std::sqrt(vel[3] * vel[3] + vel[4] * vel[4] + vel[5] * vel[5]);
  }
  note_ground_contact(touching, speed);
  mj_step2(model_, data_);
  ++steps_;
}

void MujocoPlant::advance(std::int64_t dt_ns) noexcept {
  if (dt_ns <= 0) return;
  const double dt_s = static_cast<double>(dt_ns) * 1e-9;
  const auto n = static_cast<std::int64_t>(std::ceil(dt_s / config().mujoco.timestep_s - 1e-9));
  const std::int64_t t_end = time_ns() + dt_ns;
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t t_next = time_ns() + (t_end - time_ns()) / (n - i);
    const double h = static_cast<double>(t_next - time_ns()) * 1e-9;
    step_once(h);
    x_m_ += axle_speed_mps() * h;  // the speed at the step's start: forward Euler
    const double raw_yaw = euler_zyx(data_->qpos + 3).yaw_rad;
    if (raw_yaw - last_raw_yaw_rad_ > M_PI) yaw_offset_rad_ -= 2.0 * M_PI;
    if (raw_yaw - last_raw_yaw_rad_ < -M_PI) yaw_offset_rad_ += 2.0 * M_PI;
    last_raw_yaw_rad_ = raw_yaw;
    advance_time_to(t_next);
  }
  // Bodies' positions and velocities at the new state (mj_step2 integrated qpos, qvel only).
  mj_kinematics(model_, data_);
  mj_comPos(model_, data_);
  mj_comVel(model_, data_);
  apply_due_commands();
}

sim::PlantState MujocoPlant::state() const noexcept {
  const Ids& ids = *ids_;
  const control::RobotModel& rm = model();
  const Euler e = euler_zyx(data_->qpos + 3);
  const mjtNum* w = data_->qvel + 3;  // body-frame angular velocity of the torso
  const double sr = std::sin(e.roll_rad), cr = std::cos(e.roll_rad);
  sim::PlantState p;
  p.pitch_rad = e.pitch_rad;
  p.pitch_rate_radps = w[1] * cr - w[2] * sr;
  p.yaw_rad = e.yaw_rad + yaw_offset_rad_;
  p.yaw_rate_radps = (w[1] * sr + w[2] * cr) / std::max(std::cos(e.pitch_rad), 1e-6);
  // Axle midpoint: the wheel centres' mean (world frame).
  double pos[2] = {0.0, 0.0};
  for (std::size_t s = 0; s < 2; ++s) {
    pos[0] += 0.5 * data_->xpos[3 * ids.wheel_body[s]];
    pos[1] += 0.5 * data_->xpos[3 * ids.wheel_body[s] + 1];
  }
  p.xd_mps = axle_speed_mps();
  p.x_m = x_m_;
  p.pos_x_m = pos[0];
  p.pos_y_m = pos[1];
  for (int s = 0; s < 2; ++s) {
    p.hip_angle_rad[s] = hip_angle_rad(s);
    p.hip_rate_radps[s] = data_->qvel[ids.hip_dof[s]];
  }
  p.height_m = 0.5 * (control::leg_height_m(rm, p.hip_angle_rad[0]) +
                      control::leg_height_m(rm, p.hip_angle_rad[1]));
  return p;
}

double MujocoPlant::axle_speed_mps() const noexcept {
  const double yaw = euler_zyx(data_->qpos + 3).yaw_rad;
  double v = 0.0;
  for (std::size_t s = 0; s < 2; ++s) {
    mjtNum v6[6];  // [angular, linear] at the wheel centre, world frame
    mj_objectVelocity(model_, data_, mjOBJ_BODY, ids_->wheel_body[s], v6, 0);
    v += 0.5 * (v6[3] * std::cos(yaw) + v6[4] * std::sin(yaw));
  }
  return v;
}

int MujocoPlant::mujoco_warnings() const noexcept {
  int n = 0;
  for (int i = 0; i < mjNWARNING; ++i) n += data_->warning[i].number;
  return n;
}

std::array<double, 2> MujocoPlant::tyre_slip_mps() const noexcept {
  const Ids& ids = *ids_;
  const double yaw = euler_zyx(data_->qpos + 3).yaw_rad;
  const double r = model().wheel_radius_m;
  std::array<double, 2> slip{};
  for (std::size_t s = 0; s < 2; ++s) {
    if (tyre_normal_force_n()[s] <= 0.0) continue;
    mjtNum v6[6];  // [angular, linear] at the wheel centre, world frame
    mj_objectVelocity(model_, data_, mjOBJ_BODY, ids.wheel_body[s], v6, 0);
    // Contact point r below the centre: v + w x (0, 0, -r).
    const double vx = v6[3] + v6[1] * -r;
    const double vy = v6[4] - v6[0] * -r;
    slip[s] = vx * std::cos(yaw) + vy * std::sin(yaw);
  }
  return slip;
}

std::array<double, 2> MujocoPlant::tyre_normal_force_n() const noexcept {
  const Ids& ids = *ids_;
  std::array<double, 2> n{};
  for (int i = 0; i < data_->ncon; ++i) {
    for (std::size_t s = 0; s < 2; ++s) {
      const mjContact& c = data_->contact[i];
      if (c.geom1 != ids.tyre_geom[s] && c.geom2 != ids.tyre_geom[s]) continue;
      mjtNum f[6];
      mj_contactForce(model_, data_, i, f);
      n[s] += f[0];
    }
  }
  return n;
}

}  // namespace satyrr::robot::sim_mujoco
