# Force feedback's two-port passivity network across the delayed channel
# (robot_agent/safety/FORCE_FEEDBACK.md): each agent publishes its own port's energy flows,
# one topic per direction (passivity_port_robot, passivity_port_hmi; `side` names the
# writer's port); the other agent's observer uses the peer's energy_in_j. Energies are
# cumulative since the writer's session start (J).

# side: the writer's port.
uint32 PASSIVITY_PORT_HMI=0
uint32 PASSIVITY_PORT_ROBOT=1

StreamHeader header                # sample stamp: the loop step the energies are of
uint32 side                        # PASSIVITY_PORT_*
bool valid                         # the port is active (feedback on, estimate valid)
float64 effort_n                   # HMI: force rendered on the torso; robot: disturbance estimate
float64 flow_mps                   # HMI: the velocity command; robot: the command it uses
float64 energy_in_j                # entered the channel at this port
float64 energy_out_j               # left the channel at this port (after the controller)
float64 dissipated_j               # taken out by this port's passivity controller
float64 observed_energy_j          # W = peer's energy_in_j (as received) - energy_out_j
int64 feedback_sample_stamp_realtime_ns  # HMI: ForceFeedback sample rendered (0: none; robot: 0)
float64 feedback_scaled_n          # HMI: gain x the received estimate (before ramps and controller)
