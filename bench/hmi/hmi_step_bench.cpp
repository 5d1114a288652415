// Prints the time of one HMI step (CoP solve + torso kinematics + spring + mapping + filter),
// p50/p99/p99.9/max in ns, over a scripted lean recorded from the simulated pilot.
// Usage: satyrr_hmi_step_bench [devices.yaml] [pilot.yaml] [steps]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "satyrr/common/clock.hpp"
#include "satyrr/common/histogram.hpp"
#include "satyrr/hmi/hmi_config_yaml.hpp"
#include "satyrr/hmi/hmi_pipeline.hpp"
#include "satyrr/hmi_sim/simulated_pilot.hpp"

int main(int argc, char** argv) {
  using namespace satyrr::hmi;
  const std::string devices =
      argc > 1 ? argv[1] : SATYRR_SOURCE_DIR "/deploy/config/hmi_devices.yaml";
  const std::string pilot_path =
      argc > 2 ? argv[2] : SATYRR_SOURCE_DIR "/deploy/config/pilots/pilot_a.yaml";
  const int steps = argc > 3 ? std::atoi(argv[3]) : 200000;
  auto top = satyrr::config::ConfigSection::load_file(devices);
  const HmiConfig cfg = parse_hmi_config(top, load_pilot_profile(pilot_path));

  // Record raw samples first so the timing holds the pipeline only.
  satyrr::hmi_sim::SimulatedPilot pilot(
      cfg, {},
      satyrr::hmi_sim::PilotScript{}.then(0.0, 0.0).then(1.0, 0.12, 0.2).then(6.0, -0.05, -0.1));
  std::vector<HmiRawSample> raw(10000);
  for (std::size_t k = 0; k < raw.size(); ++k) {
    const auto now = static_cast<std::int64_t>(k + 1) * 1'000'000;
    raw[k] = pilot.raw_sample(now, now);
    pilot.set_actuator_forces(10.0, 10.0);
    pilot.advance(0.001);
  }
  HmiPipeline p(cfg);
  HmiStepInput in;
  HmiStepOutput out;
  satyrr::Histogram h;
  double sink = 0.0;
  for (int k = 0; k < steps; ++k) {
    in.raw = raw[static_cast<std::size_t>(k) % raw.size()];
    in.now_mono_ns = in.raw.sample_stamp_mono_ns;
    const std::int64_t t0 = satyrr::mono_now_ns();
    p.step(in, 0.001, out);
    const std::int64_t t1 = satyrr::mono_now_ns();
    if (k > 1000) h.record(t1 - t0);
    sink += out.setpoint.tilt_des_rad + out.actuator_force_n[0];
  }
  std::printf(
      "hmi_step (pilot %s, %s mapping): n=%llu p50=%lld ns p99=%lld ns p99.9=%lld ns max=%lld ns "
      "mean=%.0f ns (sink %.3g)\n",
      cfg.pilot.name.c_str(),
      cfg.pilot.mapping == MappingMode::kVelocity ? "velocity" : "acceleration",
      static_cast<unsigned long long>(h.count()), static_cast<long long>(h.quantile(0.5)),
      static_cast<long long>(h.quantile(0.99)), static_cast<long long>(h.quantile(0.999)),
      static_cast<long long>(h.max()), h.mean(), sink);
  return 0;
}
