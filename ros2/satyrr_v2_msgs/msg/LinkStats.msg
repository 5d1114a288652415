# Either direction, a few Hz, reliable: what one side measured of the link.

# side: the writer.
uint32 LINK_SIDE_HMI=0
uint32 LINK_SIDE_ROBOT=1

# one_way_method: how rx.one_way was measured.
uint32 ONE_WAY_METHOD_NONE=0
uint32 ONE_WAY_METHOD_SYNCHRONISED_CLOCKS=1
uint32 ONE_WAY_METHOD_OFFSET_ESTIMATE=2

StreamHeader header
uint32 side                        # LINK_SIDE_*
StreamStats rx
LatencySummary rtt
uint32 one_way_method              # ONE_WAY_METHOD_*
bool clock_offset_valid
float64 clock_offset_ms
uint32 deadline_missed
uint32 liveliness_lost
