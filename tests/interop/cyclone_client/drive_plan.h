/* What the CycloneDDS client commands, step by step: a pure function of what it saw of the
 * robot and the time (no DDS, no clock). The plan mirrors a careful operator: stand still
 * with arm_request low until the robot balances and uses this session's commands, press arm
 * (a pulse: the robot arms on a rising edge), drive forward in velocity mode until the robot
 * has travelled the distance, ramp down to zero, wait until it stands still, hold. */
#ifndef SATYRR_INTEROP_DRIVE_PLAN_H
#define SATYRR_INTEROP_DRIVE_PLAN_H

#include <stdbool.h>
#include <stdint.h>

typedef struct drive_plan_config {
  double distance_m; /* travel before stopping */
  double cruise_speed_mps;
  double accel_mps2;  /* command ramp up and down */
  double arm_low_s;   /* arm_request low this long in used commands before a press */
  double arm_pulse_s; /* length of a press */
  double arm_retry_s; /* a press that did not arm is repeated after this */
  uint32_t max_arm_attempts;
  double standstill_mps;    /* |v| below this ... */
  double standstill_hold_s; /* ... this long: stopped */
  double min_run_s;         /* hold still until this much time has passed (rate windows) */
  double timeout_s;         /* give up */
} drive_plan_config;

/* What the client last saw of the robot (RobotState), with the robot's safety states as
 * numbers (RobotState.msg SAFETY_STATE_*). */
typedef struct robot_view {
  bool seen;
  uint32_t safety_state;
  bool echo_is_ours;       /* echo.valid and echo.session_id == this client's session */
  bool controller_is_ours; /* controller_session_id == this client's session */
  bool balance_valid;
  double position_m;
  double velocity_mps;
} robot_view;

typedef enum drive_phase {
  DRIVE_WAIT_ROBOT,     /* no RobotState yet */
  DRIVE_WAIT_BALANCING, /* robot not ready to arm, or not using our commands yet */
  DRIVE_ARMING,         /* arm_request low, then a press, until TELEOPERATED under our session */
  DRIVE_DRIVING,        /* forward until distance_m travelled */
  DRIVE_STOPPING,       /* ramp to zero, wait for standstill */
  DRIVE_HOLDING,        /* stopped; zero command until min_run_s */
  DRIVE_DONE,
  DRIVE_FAILED
} drive_phase;

typedef enum drive_failure {
  DRIVE_FAILURE_NONE,
  DRIVE_FAILURE_TIMEOUT,
  DRIVE_FAILURE_NOT_ARMED,   /* max_arm_attempts presses without arming */
  DRIVE_FAILURE_LOST_CONTROL /* robot left TELEOPERATED/DEGRADED, or control, while driving */
} drive_failure;

typedef struct drive_plan {
  drive_plan_config cfg;
  drive_phase phase;
  drive_failure failure;
  double low_since_s; /* arming: since when arm_request has been low in used commands */
  double press_at_s;  /* last press start (< 0: none yet) */
  uint32_t arm_attempts;
  double armed_at_s;
  double start_position_m; /* position when armed */
  double stop_position_m;  /* position when the robot stood still */
  double command_mps;      /* ramped velocity command */
  double still_since_s;
  double last_t_s;
} drive_plan;

typedef struct drive_command {
  double forward_velocity_mps;
  bool arm_request;
} drive_command;

void drive_plan_init(drive_plan* p, const drive_plan_config* cfg);
/* One step at time t_s (seconds since the client started). */
drive_command drive_plan_step(drive_plan* p, double t_s, const robot_view* robot);
const char* drive_phase_name(drive_phase ph);
const char* drive_failure_name(drive_failure f);

#endif
