/* satyrr_ros2_view: what a ROS 2 node on the agents' domain sees of them (discover.c) and which
 * of rmw's QoS profiles it can match them with (match.c). Output: YAML (main.c). */
#ifndef SATYRR_ROS2_VIEW_H
#define SATYRR_ROS2_VIEW_H

#include <dds/dds.h>
#include <stdio.h>

/* Sleeps `s` seconds. */
void view_sleep_s(double s);

/* Reads the builtin topics DCPSParticipant, DCPSPublication and DCPSSubscription until at least
 * `min_participants` other participants are known and the set of their endpoints has not changed
 * for `settle_s` (at most `timeout_s` in all), then prints every remote endpoint as a YAML list
 * (key `endpoints:`, with `participants:` before it) to `out`. Returns the number of other
 * participants, -1 on a DDS error or when the wait timed out. */
int view_discover(dds_entity_t participant, int min_participants, double settle_s, double timeout_s,
                  FILE* out);

/* For every wire topic of robot `robot`: readers in rmw's default and sensor-data profiles, and
 * for the topics the HMI writes, writers in those two, in the agents' own writer profile and in
 * sensor data with a 50 ms deadline (match.c); waits `settle_s`, then records matches,
 * incompatible-QoS reports, the samples readers receive in `samples_s` (longer, up to 6 s, while
 * a matched reader has none yet) and whether reliable writers' samples are acknowledged. YAML
 * list under `match:` to `out`. Returns 0, -1 on a DDS error. */
int view_match(dds_entity_t participant, const char* robot, double settle_s, double samples_s,
               FILE* out);

/* YAML spellings of QoS values. */
const char* view_reliability_name(dds_reliability_kind_t k);
const char* view_durability_name(dds_durability_kind_t k);
/* A duration in ms ("inf" when infinite) into buf. */
const char* view_duration_ms(dds_duration_t d, char* buf, size_t n);

#endif
