# The header of every stream (idl/README.md: conventions of the fields).
# A session id (random per process start, never 0) and a per-stream sequence number from 1.
# *_realtime_ns is CLOCK_REALTIME of the host that wrote it (comparable across hosts only
# when they are synchronised, e.g. chrony or PTP). The sample time (when the data was
# measured) is kept apart from the send time.
uint64 session_id
uint32 seq
int64 sample_stamp_realtime_ns
int64 send_stamp_realtime_ns
