#include "robot_devices.hpp"

#include <array>

#include "satyrr/robot_io/mini_cheetah_motor_set.hpp"
#include "satyrr/robot_io/socketcan_bus.hpp"
#include "satyrr/robot_io/vn100_serial_imu.hpp"

namespace satyrr::robot {
namespace {

// Borrowed view of a device the simulation owns.
class MotorSetRef final : public MotorSet {
 public:
  explicit MotorSetRef(MotorSet& m) : m_(m) {}
  void enable() override { m_.enable(); }
  void disable() noexcept override { m_.disable(); }
  DeviceStatus cycle(const MotorSetCommand& c, std::int64_t now, MotorSetReading& r) noexcept override {
    return m_.cycle(c, now, r);
  }

 private:
  MotorSet& m_;
};

class ImuRef final : public Imu {
 public:
  explicit ImuRef(Imu& i) : i_(i) {}
  DeviceStatus poll(std::int64_t now, ImuSample& s) noexcept override { return i_.poll(now, s); }

 private:
  Imu& i_;
};

}  // namespace

RobotDevices::RobotDevices(const RobotAgentConfig& cfg, std::int64_t origin_mono_ns)
    : lock_step_(cfg.devices.sim_lock_step), last_tick_mono_ns_(origin_mono_ns) {
  const bool sim_motors = cfg.io.motors_backend == robot_io::DeviceBackend::kSim;
  const bool sim_imu = cfg.io.imu.backend == robot_io::DeviceBackend::kSim;
  if (sim_motors || sim_imu) sim_ = std::make_unique<sim::SimulatedRobot>(cfg.sim, origin_mono_ns);
  if (sim_motors) {
    motors_ = std::make_unique<MotorSetRef>(sim_->motors());
  } else {
    const std::array<robot_io::CanFilter, 1> filters{{{cfg.io.motors.master_id, 0x7FF}}};
    bus_ = std::make_unique<robot_io::SocketCanBus>(cfg.io.motors.bus_name, filters);
    motors_ = std::make_unique<robot_io::MiniCheetahMotorSet>(*bus_, cfg.io.motors);
  }
  if (sim_imu) {
    imu_ = std::make_unique<ImuRef>(sim_->imu());
  } else {
    imu_ = std::make_unique<robot_io::Vn100SerialImu>(cfg.io.imu);
  }
  description_ = sim_motors && sim_imu ? "simulated plant"
                 : !sim_motors && !sim_imu ? "Mini Cheetah motors over SocketCAN, VN-100 over serial"
                                           : "mixed real and simulated devices";
}

RobotDevices::~RobotDevices() = default;

std::int64_t RobotDevices::device_now_mono_ns(std::int64_t now_mono_ns) const noexcept {
  return sim_ && lock_step_ ? sim_->now_mono_ns() : now_mono_ns;
}

void RobotDevices::tick(std::int64_t period_ns, std::int64_t now_mono_ns) noexcept {
  if (!sim_) return;
  if (lock_step_) {
    sim_->tick_ns(period_ns);
  } else {
    const std::int64_t elapsed = now_mono_ns - last_tick_mono_ns_;
    if (elapsed > 0) sim_->tick_ns(elapsed);
  }
  last_tick_mono_ns_ = now_mono_ns;
}

}  // namespace satyrr::robot
