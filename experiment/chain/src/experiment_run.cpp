// One run of a course: the chain from its named parts on one lock-step time line.
//   LockStepRobot  robot_agent's RobotLoop<RobotCore> over the frame-level robot (CDR in/out)
//   LockStepHmi    hmi_agent's HmiLoop over the simulated HMI or a piped joystick (CDR in/out)
//   ChainLink      the transport model per stream
//   PilotDriver    the simulated pilot on the HMI's input device
//   RunObserver    arming, the judge, the results, the trace and the wire messages
#include "satyrr/experiment/experiment_run.hpp"

#include "chain_link.hpp"
#include "chain_time.hpp"
#include "lockstep_hmi.hpp"
#include "lockstep_robot.hpp"
#include "pilot_driver.hpp"
#include "run_observer.hpp"

namespace satyrr::experiment {

const char* to_string(InputDevice d) noexcept {
  return d == InputDevice::kHmi ? "hmi" : "joystick";
}
const char* to_string(Mapping m) noexcept {
  return m == Mapping::kVelocity ? "velocity" : "acceleration";
}

RunOutput run_course(const RunSpec& spec) {
  const PilotParams pilot_params = vary_for_run(spec.pilot, spec.seed);
  LockStepRobot robot(spec);
  LockStepHmi hmi(spec, pilot_params);
  ChainLink link(spec.transport, spec.seed);
  PilotDriver pilot(spec, pilot_params);
  RunObserver observer(spec, hmi.profile(), robot.top_speed_mps());
  // The robot every period, the HMI every 1 ms, on one integer-ns line (the robot on a tie).
  std::int64_t t_ns = 0, next_robot_ns = 0, next_hmi_ns = 0;
  while (true) {
    const bool robot_turn = next_robot_ns <= next_hmi_ns;
    t_ns = robot_turn ? next_robot_ns : next_hmi_ns;
    const double t_s = static_cast<double>(t_ns) * 1e-9;
    const ChainTime now{t_ns, kChainOriginNs + t_ns, observer.armed(), observer.run_time_s(t_s)};
    if (robot_turn) {
      observer.wire().record(TraceTopic::kRobotState, robot.step(now, link), now.now_ns);
      if (observer.arms(t_s, robot.output())) pilot.start(observer.go_s());
      const ChainSample sample{robot.output(), robot.command(), robot.plant(),
                               hmi.output().pipeline, pilot.wish()};
      if (observer.observe(t_s, now.run_t_s, sample)) break;
      next_robot_ns += robot.period_ns();
    } else {
      hmi.receive(now, link);
      pilot.step(now.run_t_s, robot.plant(), hmi);
      hmi.step(now, link, observer.wire());
      next_hmi_ns += kHmiPeriodNs;
    }
  }
  return observer.finish(t_ns, link, robot.states_sent());
}

}  // namespace satyrr::experiment
