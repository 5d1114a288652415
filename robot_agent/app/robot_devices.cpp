#include "robot_devices.hpp"

#include <array>
#include <cmath>

#include "satyrr/robot/sim_mujoco/make_plant.hpp"
#include "satyrr/robot_io/mini_cheetah_motor_set.hpp"
#include "satyrr/robot_io/socketcan_bus.hpp"
#include "satyrr/robot_io/vn100_serial_imu.hpp"
#include "satyrr/robot_sim_io/frame_level_sim_devices.hpp"

namespace satyrr::robot {
namespace {

// Borrowed view of a device the simulation owns.
class MotorSetRef final : public MotorSet {
 public:
  explicit MotorSetRef(MotorSet& m) : m_(m) {}
  void enable() override { m_.enable(); }
  void disable() noexcept override { m_.disable(); }
  DeviceStatus cycle(const MotorSetCommand& c, std::int64_t now,
                     MotorSetReading& r) noexcept override {
    return m_.cycle(c, now, r);
  }

 private:
  MotorSet& m_;
};

// Borrowed IMU; test configs may make its samples stop after a time (fault injection).
class ImuRef final : public Imu {
 public:
  ImuRef(Imu& i, std::int64_t stop_at_mono_ns) : i_(i), stop_at_(stop_at_mono_ns) {}
  DeviceStatus poll(std::int64_t now, ImuSample& s) noexcept override {
    if (stop_at_ > 0 && now >= stop_at_) return DeviceStatus::kDegraded;  // no new samples
    return i_.poll(now, s);
  }

 private:
  Imu& i_;
  std::int64_t stop_at_;
};

}  // namespace

RobotDevices::RobotDevices(const RobotAgentConfig& cfg, std::int64_t origin_mono_ns)
    : lock_step_(cfg.devices.sim_lock_step),
      inject_(cfg.devices),
      origin_mono_ns_(origin_mono_ns),
      last_tick_mono_ns_(origin_mono_ns) {
  using robot_io::DeviceBackend;
  const DeviceBackend mb = cfg.io.motors_backend;
  const DeviceBackend ib = cfg.io.imu.backend;
  const bool sim_motors = mb != DeviceBackend::kReal;
  const bool sim_imu = ib != DeviceBackend::kReal;
  if (sim_motors || sim_imu) {
    sim_ = std::make_unique<sim::SimulatedRobot>(sim_mujoco::make_plant(cfg.sim), origin_mono_ns);
  }
  if (mb == DeviceBackend::kSimCan || ib == DeviceBackend::kSimPackets) {
    frames_ = std::make_unique<robot_sim_io::FrameLevelSimDevices>(cfg.io, cfg.sim_bus, *sim_);
  }
  if (sim_motors) {
    motors_ = std::make_unique<MotorSetRef>(mb == DeviceBackend::kSimCan ? frames_->motors()
                                                                         : sim_->motors());
  } else {
    const std::array<robot_io::CanFilter, 1> filters{{{cfg.io.motors.master_id, 0x7FF}}};
    bus_ = std::make_unique<robot_io::SocketCanBus>(cfg.io.motors.bus_name, filters);
    motors_ = std::make_unique<robot_io::MiniCheetahMotorSet>(*bus_, cfg.io.motors);
  }
  if (sim_imu) {
    const std::int64_t stop_at =
        cfg.devices.inject_imu_stop_after_s >= 0.0
            ? origin_mono_ns + static_cast<std::int64_t>(cfg.devices.inject_imu_stop_after_s * 1e9)
            : 0;
    imu_ = std::make_unique<ImuRef>(ib == DeviceBackend::kSimPackets ? frames_->imu() : sim_->imu(),
                                    stop_at);
  } else {
    imu_ = std::make_unique<robot_io::Vn100SerialImu>(cfg.io.imu);
  }
  const bool mujoco = sim_ && cfg.sim.backend == sim::PlantBackend::kMujoco;
  description_ =
      mb == DeviceBackend::kSimCan && ib == DeviceBackend::kSimPackets
          ? (mujoco ? "simulated MuJoCo plant behind Mini Cheetah CAN frames and VN-100 packets"
                    : "simulated plant behind Mini Cheetah CAN frames and VN-100 packets")
      : sim_motors && sim_imu   ? (mujoco ? "simulated MuJoCo plant" : "simulated plant")
      : !sim_motors && !sim_imu ? "Mini Cheetah motors over SocketCAN, VN-100 over serial"
                                : "mixed real and simulated devices";
}

RobotDevices::~RobotDevices() = default;

std::int64_t RobotDevices::device_now_mono_ns(std::int64_t now_mono_ns) const noexcept {
  return sim_ && lock_step_ ? sim_->now_mono_ns() : now_mono_ns;
}

void RobotDevices::tick(std::int64_t period_ns, std::int64_t now_mono_ns) noexcept {
  if (!sim_) return;
  const std::int64_t dt = lock_step_ ? period_ns : now_mono_ns - last_tick_mono_ns_;
  last_tick_mono_ns_ = now_mono_ns;
  if (dt <= 0) return;
  if (frames_) {
    frames_->tick_ns(dt);
  } else {
    sim_->tick_ns(dt);
  }
  if (!silenced_ && inject_.inject_silent_motor >= 0 && inject_.inject_silent_after_s >= 0.0 &&
      sim_->now_mono_ns() - origin_mono_ns_ >=
          static_cast<std::int64_t>(inject_.inject_silent_after_s * 1e9)) {
    frames_->bus().set_silent(static_cast<Motor>(inject_.inject_silent_motor), true);
    silenced_ = true;
  }
  if (inject_.inject_push_after_s >= 0.0) {
    const double t = static_cast<double>(sim_->now_mono_ns() - origin_mono_ns_) * 1e-9 -
                     inject_.inject_push_after_s;
    const double phase = inject_.inject_push_period_s > 0.0 && t >= 0.0
                             ? std::fmod(t, inject_.inject_push_period_s)
                             : t;
    const bool on = t >= 0.0 && phase < inject_.inject_push_duration_s;
    sim_->plant().set_external_body_force(on ? inject_.inject_push_n : 0.0);
  }
}

}  // namespace satyrr::robot
