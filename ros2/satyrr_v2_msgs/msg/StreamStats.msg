# What one side measured on the stream it receives (LinkStats.rx).
uint64 session_id
uint64 received
uint64 lost
uint64 superseded
uint64 reordered
uint64 duplicates
uint64 foreign_session
uint64 replayed
uint64 foreign_writer              # the current session from another DataWriter: not used
uint64 implausible_seq             # seq jumps beyond the stream's rate (link.seq_rate_hz, seq_margin)
uint32 max_loss_run
float64 loss_percent_window
float64 loss_percent_total
LatencySummary one_way
LatencySummary age_at_use
