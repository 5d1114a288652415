#include "drive_plan.h"

#include <math.h>

/* RobotState.msg's SAFETY_STATE_* values; main.c checks them against idlc's constants. */
enum { kStateBalancing = 1, kStateTeleoperated = 2, kStateDegraded = 3, kStateSafeStop = 4 };

static bool waits_for_arm(uint32_t s) { return s == kStateBalancing || s == kStateSafeStop; }
static bool driven(uint32_t s) { return s == kStateTeleoperated || s == kStateDegraded; }

void drive_plan_init(drive_plan* p, const drive_plan_config* cfg) {
  p->cfg = *cfg;
  p->phase = DRIVE_WAIT_ROBOT;
  p->failure = DRIVE_FAILURE_NONE;
  p->low_since_s = 0.0;
  p->press_at_s = -1.0;
  p->arm_attempts = 0;
  p->armed_at_s = -1.0;
  p->start_position_m = 0.0;
  p->stop_position_m = 0.0;
  p->command_mps = 0.0;
  p->still_since_s = -1.0;
  p->last_t_s = 0.0;
}

static void fail(drive_plan* p, drive_failure f) {
  p->phase = DRIVE_FAILED;
  p->failure = f;
  p->command_mps = 0.0;
}

static bool pressing(const drive_plan* p, double t_s) {
  return p->press_at_s >= 0.0 && t_s - p->press_at_s < p->cfg.arm_pulse_s;
}

static void step_arming(drive_plan* p, double t_s, const robot_view* r) {
  if (driven(r->safety_state) && r->controller_is_ours) {
    p->phase = DRIVE_DRIVING;
    p->armed_at_s = t_s;
    p->start_position_m = r->position_m;
    return;
  }
  if (!waits_for_arm(r->safety_state) || !r->echo_is_ours) {
    p->phase = DRIVE_WAIT_BALANCING;
    return;
  }
  if (pressing(p, t_s)) return;
  /* arm_request has been low since the end of the last press (or since arming began). */
  const double low_from =
      p->press_at_s >= 0.0 ? p->press_at_s + p->cfg.arm_pulse_s : p->low_since_s;
  const bool retry_due = p->press_at_s < 0.0 || t_s - p->press_at_s >= p->cfg.arm_retry_s;
  if (retry_due && t_s - low_from >= p->cfg.arm_low_s) {
    if (p->arm_attempts >= p->cfg.max_arm_attempts) {
      fail(p, DRIVE_FAILURE_NOT_ARMED);
      return;
    }
    ++p->arm_attempts;
    p->press_at_s = t_s;
  }
}

static bool keeps_control(const robot_view* r) {
  return driven(r->safety_state) && r->controller_is_ours;
}

drive_command drive_plan_step(drive_plan* p, double t_s, const robot_view* r) {
  const double dt = t_s > p->last_t_s ? t_s - p->last_t_s : 0.0;
  p->last_t_s = t_s;
  if (p->phase != DRIVE_DONE && p->phase != DRIVE_FAILED && t_s >= p->cfg.timeout_s)
    fail(p, DRIVE_FAILURE_TIMEOUT);

  switch (p->phase) {
    case DRIVE_WAIT_ROBOT:
      if (r->seen) p->phase = DRIVE_WAIT_BALANCING;
      break;
    case DRIVE_WAIT_BALANCING:
      if (r->seen && waits_for_arm(r->safety_state) && r->echo_is_ours) {
        p->phase = DRIVE_ARMING;
        p->low_since_s = t_s;
        p->press_at_s = -1.0;
      }
      break;
    case DRIVE_ARMING:
      step_arming(p, t_s, r);
      break;
    case DRIVE_DRIVING:
      if (!keeps_control(r)) {
        fail(p, DRIVE_FAILURE_LOST_CONTROL);
        break;
      }
      p->command_mps = fmin(p->cfg.cruise_speed_mps, p->command_mps + p->cfg.accel_mps2 * dt);
      if (r->position_m - p->start_position_m >= p->cfg.distance_m) p->phase = DRIVE_STOPPING;
      break;
    case DRIVE_STOPPING:
      if (!keeps_control(r)) {
        fail(p, DRIVE_FAILURE_LOST_CONTROL);
        break;
      }
      p->command_mps = fmax(0.0, p->command_mps - p->cfg.accel_mps2 * dt);
      if (p->command_mps > 0.0 || fabs(r->velocity_mps) >= p->cfg.standstill_mps) {
        p->still_since_s = -1.0;
      } else if (p->still_since_s < 0.0) {
        p->still_since_s = t_s;
      } else if (t_s - p->still_since_s >= p->cfg.standstill_hold_s) {
        p->phase = DRIVE_HOLDING;
        p->stop_position_m = r->position_m;
      }
      break;
    case DRIVE_HOLDING:
      if (!keeps_control(r)) {
        fail(p, DRIVE_FAILURE_LOST_CONTROL);
        break;
      }
      if (t_s >= p->cfg.min_run_s) p->phase = DRIVE_DONE;
      break;
    case DRIVE_DONE:
    case DRIVE_FAILED:
      p->command_mps = 0.0;
      break;
  }
  drive_command c;
  c.forward_velocity_mps = p->command_mps;
  c.arm_request = p->phase == DRIVE_ARMING && pressing(p, t_s);
  return c;
}

const char* drive_phase_name(drive_phase ph) {
  switch (ph) {
    case DRIVE_WAIT_ROBOT:
      return "wait_robot";
    case DRIVE_WAIT_BALANCING:
      return "wait_balancing";
    case DRIVE_ARMING:
      return "arming";
    case DRIVE_DRIVING:
      return "driving";
    case DRIVE_STOPPING:
      return "stopping";
    case DRIVE_HOLDING:
      return "holding";
    case DRIVE_DONE:
      return "done";
    case DRIVE_FAILED:
      return "failed";
  }
  return "?";
}

const char* drive_failure_name(drive_failure f) {
  switch (f) {
    case DRIVE_FAILURE_NONE:
      return "none";
    case DRIVE_FAILURE_TIMEOUT:
      return "timeout";
    case DRIVE_FAILURE_NOT_ARMED:
      return "not_armed";
    case DRIVE_FAILURE_LOST_CONTROL:
      return "lost_control";
  }
  return "?";
}
