/* The QoS of deploy/dds/satyrr_profiles.xml (the profiles the agents use), for CycloneDDS
 * endpoints: every request/offer policy (reliability, durability, deadline, liveliness) is
 * the profile's, so the endpoints match the agents' ones; history is the profile's too.
 * Fast DDS-only settings of the profiles (data_sharing, the liveliness announcement
 * period, max_blocking_time) have no CycloneDDS counterpart on the wire. */
#ifndef SATYRR_INTEROP_QOS_H
#define SATYRR_INTEROP_QOS_H

#include <dds/dds.h>

/* command_writer / state_reader: best effort, keep-last 1, volatile, deadline 50 ms,
 * automatic liveliness with a 1 s lease. */
dds_qos_t* satyrr_stream_qos(void);
/* link_stats_reader: reliable, keep-last 8, volatile. */
dds_qos_t* satyrr_link_stats_qos(void);
/* operator_control_writer: reliable, transient-local, keep-last 1. */
dds_qos_t* satyrr_operator_control_qos(void);

#endif
