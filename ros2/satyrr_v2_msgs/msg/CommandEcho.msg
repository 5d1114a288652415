# Echo of the command the robot's loop used last: the HMI's session, seq and send stamp
# (HMI clock, t1) and the robot's reception stamp of it (robot clock, t2). With the state's
# own send stamp (t3) and the HMI's reception stamp (t4) this gives an NTP-style round
# trip and clock offset.
bool valid
uint64 session_id
uint32 seq
int64 send_stamp_realtime_ns
int64 receive_stamp_realtime_ns
