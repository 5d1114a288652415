#include "satyrr/hmi_io/hmi_setup.hpp"

#include "satyrr/hmi/hmi_config_yaml.hpp"
#include "satyrr/hmi_sim/pilot_script.hpp"
#include "satyrr/hmi_sim/pilot_script_yaml.hpp"

namespace satyrr::hmi_io {

HmiSetup load_hmi_setup(const std::string& devices_path, const std::string& pilot_path) {
  using config::Range;
  auto top = config::ConfigSection::load_file(devices_path);
  HmiSetup s;
  s.core = satyrr::hmi::parse_hmi_config(top, satyrr::hmi::load_pilot_profile(pilot_path));
  auto js = top.section("joystick");
  s.joystick_axes.axis_px = static_cast<int>(js.integer("axis_px", 1, 0, 15));
  s.joystick_axes.axis_gamma = static_cast<int>(js.integer("axis_gamma", 0, 0, 15));
  s.joystick_axes.invert_px = js.boolean("invert_px", true);
  s.joystick_axes.invert_gamma = js.boolean("invert_gamma", true);
  if (s.joystick_axes.axis_px == s.joystick_axes.axis_gamma)
    js.fail("axis_gamma", "must differ from axis_px");
  js.finish();
  auto b = top.section("backends");
  s.backend = b.choice("hmi_device", "sim", {"sim", "iocontroller"}) == "sim"
                  ? HmiSetup::Backend::kSim
                  : HmiSetup::Backend::kIoController;
  auto io = b.section("iocontroller");
  s.iocontroller.remote_host = io.string("remote_host", "127.0.0.1");
  s.iocontroller.remote_port =
      static_cast<std::uint16_t>(io.integer("remote_port", 47100, 1, 65535));
  s.iocontroller.local_port = static_cast<std::uint16_t>(io.integer("local_port", 47101, 0, 65535));
  s.iocontroller.max_age_s = s.core.max_sample_age_s;
  s.iocontroller.stream_epoch_silence_s = io.number(
      "stream_epoch_silence_s", s.iocontroller.stream_epoch_silence_s, Range::closed(0.01, 60.0));
  if (!(s.iocontroller.stream_epoch_silence_s > s.iocontroller.max_age_s)) {
    io.fail("stream_epoch_silence_s",
            "must exceed max_sample_age_s (" + std::to_string(s.iocontroller.max_age_s) +
                " s): a restarted sequence is believed only after the stream went stale");
  }
  io.finish();
  auto sim = b.section("sim");
  s.sim_script = sim.string("script", "");
  s.sim_pilot_active = sim.choice("pilot", "active", {"active", "passive"}) == "active";
  auto reflex = sim.section("reflex");
  s.sim_reflex.enabled = reflex.boolean("enabled", s.sim_reflex.enabled);
  s.sim_reflex.gain_m_per_n =
      reflex.number("gain_m_per_n", s.sim_reflex.gain_m_per_n, Range::closed(0.0, 0.05));
  s.sim_reflex.latency_s =
      reflex.number("latency_s", s.sim_reflex.latency_s, Range::closed(0.0, 1.0));
  s.sim_reflex.max_lean_m =
      reflex.number("max_lean_m", s.sim_reflex.max_lean_m, Range::closed(0.0, 0.2));
  reflex.finish();
  sim.finish();
  s.joystick_device = b.string("joystick_device", "/dev/input/js0");
  b.finish();
  top.finish();
  return s;
}

std::unique_ptr<hmi::HmiDevice> make_hmi_device(const HmiSetup& s, double period_s) {
  if (s.backend == HmiSetup::Backend::kIoController)
    return std::make_unique<IoControllerClient>(s.iocontroller);
  return make_sim_hmi_device(s, period_s);
}

std::unique_ptr<SimHmiDevice> make_sim_hmi_device(const HmiSetup& s, double period_s) {
  auto script = s.sim_script.empty()
                    ? satyrr::hmi_sim::PilotScript{}.then(0.0, 0.0)
                    : satyrr::hmi_sim::load_pilot_script(s.sim_script, s.core.pilot.pivot_height_m);
  satyrr::hmi_sim::PilotBodyParams body;
  body.reflex = s.sim_reflex;
  body.active = s.sim_pilot_active;
  return std::make_unique<SimHmiDevice>(s.core, body, std::move(script), period_s);
}

}  // namespace satyrr::hmi_io
