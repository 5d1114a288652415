#include "satyrr/hmi_io/joystick.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <vector>

#include "satyrr/hmi/hmi_device.hpp"

using namespace satyrr::hmi_io;
using satyrr::hmi::DeviceStatus;

namespace {
// js_event bytes as read from /dev/input/js0 of a two-stick pad: on open the driver sends
// JS_EVENT_INIT|BUTTON (0x81) and JS_EVENT_INIT|AXIS (0x82) for the current state; then the
// left stick is pushed forward (axis 1 to -32767) and twisted right (axis 0 to +16384).
// Layout: u32 time_ms LE, s16 value LE, u8 type, u8 number.
const std::vector<std::uint8_t> kRecorded = {
    0x10, 0x27, 0x00, 0x00, 0x00, 0x00, 0x81, 0x00,  // t=10000 ms, button 0 = 0 (init)
    0x10, 0x27, 0x00, 0x00, 0x00, 0x00, 0x82, 0x00,  // axis 0 = 0 (init)
    0x10, 0x27, 0x00, 0x00, 0xff, 0xff, 0x82, 0x01,  // axis 1 = -1 (init, stick noise)
    0x24, 0x27, 0x00, 0x00, 0x01, 0x80, 0x02, 0x01,  // t=10020, axis 1 = -32767 (full forward)
    0x38, 0x27, 0x00, 0x00, 0x00, 0x40, 0x02, 0x00,  // t=10040, axis 0 = +16384 (right)
    0x4c, 0x27, 0x00, 0x00, 0x01, 0x00, 0x01, 0x00,  // t=10060, button 0 pressed
};
}  // namespace

TEST(Joystick, recorded_js_event_bytes_give_the_axes_and_buttons) {
  JoystickParser p;
  // Fed in awkward pieces: events split across reads must still parse.
  EXPECT_EQ(p.feed({kRecorded.data(), 5}), 0);
  EXPECT_EQ(p.feed({kRecorded.data() + 5, kRecorded.size() - 5}), 6);
  EXPECT_TRUE(p.initialised());
  EXPECT_DOUBLE_EQ(p.axis(1), -1.0);
  EXPECT_NEAR(p.axis(0), 16384.0 / 32767.0, 1e-12);
  EXPECT_TRUE(p.button(0));
  EXPECT_EQ(p.last_time_ms(), 10060u);
  const auto s = joystick_state(p, JoystickAxes{}, true);
  EXPECT_TRUE(s.connected);
  EXPECT_DOUBLE_EQ(s.forward, 1.0) << "stick forward (negative axis) is forward lean";
  EXPECT_LT(s.twist, 0.0) << "stick right is a right (negative) twist";
}

TEST(Joystick, when_device_disappears_expect_disconnected_which_commands_stop) {
  int fds[2];
  ASSERT_EQ(::pipe2(fds, O_NONBLOCK), 0);
  JoystickDevice dev(fds[0], JoystickAxes{});
  ASSERT_EQ(::write(fds[1], kRecorded.data(), kRecorded.size()),
            static_cast<ssize_t>(kRecorded.size()));
  auto s = dev.poll();
  EXPECT_TRUE(s.connected);
  EXPECT_DOUBLE_EQ(s.forward, 1.0);
  s = dev.poll();  // nothing new: still connected, state held
  EXPECT_TRUE(s.connected);
  ::close(fds[1]);  // unplugged: the reader sees end of file
  s = dev.poll();
  EXPECT_FALSE(s.connected);
  EXPECT_FALSE(dev.connected());
}

TEST(Joystick, a_joystick_that_sent_no_initial_state_is_not_trusted) {
  JoystickParser p;
  EXPECT_FALSE(joystick_state(p, JoystickAxes{}, true).connected);
  EXPECT_THROW(JoystickDevice("/nonexistent/js9", JoystickAxes{}), std::system_error);
}

#include "satyrr/hmi_io/hmi_setup.hpp"
#include "satyrr/hmi_io/sim_hmi_device.hpp"

TEST(HmiSetup, shipped_config_builds_the_sim_device_and_it_feeds_the_pipeline) {
  const auto setup = load_hmi_setup(SATYRR_SOURCE_DIR "/deploy/config/hmi_devices.yaml",
                                    SATYRR_SOURCE_DIR "/deploy/config/pilots/pilot_b.yaml");
  EXPECT_EQ(setup.backend, HmiSetup::Backend::kSim);
  satyrr::hmi::HmiPipeline pipeline(setup.core);
  auto dev = make_hmi_device(setup, 0.001);
  satyrr::hmi::HmiStepInput in;
  satyrr::hmi::HmiStepOutput out;
  for (int k = 1; k <= 100; ++k) {
    in.now_mono_ns = k * 1'000'000LL;
    ASSERT_EQ(dev->read(in.raw, in.now_mono_ns), DeviceStatus::kOk);
    pipeline.step(in, 0.001, out);
    dev->write(out.actuator_force_n, true, in.now_mono_ns);
  }
  EXPECT_EQ(out.setpoint.mode, satyrr::TeleopMode::kVelocity);
  EXPECT_FALSE(out.nobody_on_plate);
  EXPECT_NEAR(out.wrench.force_n.z(), 75.0 * 9.81, 1.0);
}
