#include "hmi_agent_config.hpp"

#include <filesystem>

#include "satyrr/agent/security_gate.hpp"
#include "satyrr/hmi/loop/scripted_profile_yaml.hpp"
#include "satyrr/hmi_sim/operator_goal_yaml.hpp"

namespace satyrr::hmi {
namespace {

std::string resolve(const std::string& dir, const std::string& p) {
  if (p.empty()) return p;
  std::filesystem::path path(p);
  if (path.is_relative()) path = std::filesystem::path(dir) / path;
  return path.lexically_normal().string();
}

}  // namespace

HmiAgentConfig load_hmi_agent_config(const std::string& path,
                                     const std::vector<std::string>& overrides) {
  auto root = config::ConfigSection::load_file(path, overrides);
  const std::string dir = agent::config_dir_of(path);
  HmiAgentConfig c;
  c.base = agent::parse_agent_base_config(root, 1000.0);
  c.input = root.choice("input", "devices", {"devices", "scripted"}) == "scripted"
                ? InputKind::kScripted
                : InputKind::kDevices;
  c.script = parse_scripted_profile(root.section("script"));
  c.devices_file = resolve(dir, root.string("devices_file", "hmi_devices.yaml"));
  c.pilot_file = resolve(dir, root.string("pilot_file", "pilots/pilot_b.yaml"));
  const std::string pilot_script = resolve(dir, root.string("pilot_script", ""));
  if (c.input == InputKind::kDevices) {
    c.setup = hmi_io::load_hmi_setup(c.devices_file, c.pilot_file);
    if (!pilot_script.empty()) c.setup.sim_script = pilot_script;
  }
  auto op = root.section("operator");
  c.op.auto_arm = op.boolean("auto_arm", c.op.auto_arm);
  c.op.fifo = op.string("fifo", "");
  c.op.arm_pulse_s = op.number("arm_pulse_s", c.op.arm_pulse_s, config::Range::closed(0.01, 2.0));
  c.op.link_timeout_s =
      op.number("link_timeout_s", c.op.link_timeout_s, config::Range::closed(0.05, 10.0));
  c.op.hmi_state_rate_hz =
      op.number("hmi_state_rate_hz", c.op.hmi_state_rate_hz, config::Range::closed(1.0, 1000.0));
  // The robot's e-stop check-in (safety.operator_checkin_timeout_s, 0.5 s): OperatorControl
  // every 0.05 s (20 Hz); at least 10 Hz, at most 100 Hz (a reliable topic: every sample is
  // acknowledged).
  c.op.checkin_period_s =
      op.number("checkin_period_s", c.op.checkin_period_s, config::Range::closed(0.01, 0.1));
  op.finish();
  c.goal = hmi_sim::parse_operator_goal_config(root.section("goal"));
  if (c.goal.enabled && c.setup.backend != hmi_io::HmiSetup::Backend::kSim) {
    root.section("goal").fail(
        "enabled", "the simulated operator needs backends.hmi_device: sim in " + c.devices_file);
  }
  std::string real_devices;
  if (c.input == InputKind::kDevices) {
    if (c.setup.backend == hmi_io::HmiSetup::Backend::kIoController)
      real_devices = "I/O controller";
    if (c.setup.core.pilot.source == InputSource::kJoystick) {
      real_devices += real_devices.empty() ? "joystick" : " and joystick";
    }
  }
  // A person on a real HMI arms the robot; only the simulated operator may arm by itself.
  if (c.op.auto_arm && !real_devices.empty()) {
    op.fail("auto_arm",
            "refused with a real HMI backend (" + real_devices + "): the operator arms explicitly");
  }
  agent::enforce_security(root, c.base, real_devices);
  root.finish();
  return c;
}

}  // namespace satyrr::hmi
