# Percentiles of one latency measure over the stream's run (LinkStats).
bool valid
uint64 count
float64 p50_ms
float64 p99_ms
float64 p999_ms
float64 max_ms
