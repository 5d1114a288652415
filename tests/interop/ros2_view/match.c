/* Which QoS a ROS 2 node can match the agents with. For every wire topic, CycloneDDS endpoints
 * in rmw's two common profiles (what rclcpp::QoS(10) and rclcpp::SensorDataQoS() give):
 *   ros_default: reliable, volatile, keep-last 10, no deadline, automatic liveliness, no lease
 *   sensor_data: best effort, volatile, keep-last 5, the same otherwise
 * Readers on every topic; writers on the topics the HMI writes (what a ROS node would publish to
 * drive the robot) in those two, in the agents' own writer profile ("agents", the QoS a ROS
 * publisher needs) and in sensor_data with a 50 ms deadline (the command reader's deadline
 * alone, to tell the deadline from the liveliness lease). The data representation is
 * CycloneDDS's default ({XCDR1, XCDR2}), not set. Endpoints ignore this participant's own. */
#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ros2_view.h"
#include "satyrr_wire_topic_table.h"

enum { kProfiles = 4, kTakeMax = 64, kMaxMatched = 16 };
static const char* const kProfileNames[kProfiles] = {"ros_default", "sensor_data", "agents",
                                                     "sensor_data_deadline_50ms"};

static dds_qos_t* ros_qos(int profile) {
  dds_qos_t* q = dds_create_qos();
  if (profile == 0) {
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 10);
  } else {
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 5);
  }
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  dds_qset_deadline(q, profile == 3 ? DDS_MSECS(50) : DDS_INFINITY);
  dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, DDS_INFINITY);
  return q;
}

/* The request/offer policies of the agents' writer profiles (deploy/dds/satyrr_profiles.xml);
 * NULL for a profile not listed here. */
static dds_qos_t* agents_writer_qos(const char* profile) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
  if (strcmp(profile, "command_writer") == 0 || strcmp(profile, "state_writer") == 0) {
    dds_qset_deadline(q, DDS_MSECS(50));
    dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, DDS_SECS(1));
  } else if (strcmp(profile, "operator_control_writer") == 0) {
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(1));
    dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  } else if (strcmp(profile, "link_stats_writer") == 0) {
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(1));
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 8);
  } else if (strcmp(profile, "hmi_state_writer") != 0 &&
             strcmp(profile, "passivity_port_writer") != 0 &&
             strcmp(profile, "force_feedback_writer") != 0) {
    dds_delete_qos(q);
    return NULL;
  }
  return q;
}

static const char* policy_name(dds_qos_policy_id_t id) {
  switch (id) {
    case DDS_INVALID_QOS_POLICY_ID:
      return "none";
    case DDS_DURABILITY_QOS_POLICY_ID:
      return "durability";
    case DDS_DEADLINE_QOS_POLICY_ID:
      return "deadline";
    case DDS_LIVELINESS_QOS_POLICY_ID:
      return "liveliness";
    case DDS_RELIABILITY_QOS_POLICY_ID:
      return "reliability";
    case DDS_DESTINATIONORDER_QOS_POLICY_ID:
      return "destination_order";
    case DDS_OWNERSHIP_QOS_POLICY_ID:
      return "ownership";
    case DDS_PRESENTATION_QOS_POLICY_ID:
      return "presentation";
    case DDS_LATENCYBUDGET_QOS_POLICY_ID:
      return "latency_budget";
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID:
      return "data_representation";
    case DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID:
      return "type_consistency";
    default:
      return "other";
  }
}

typedef struct probe {
  const satyrr_wire_topic* topic;
  char name[128];
  int profile;
  int is_writer;
  dds_entity_t entity;
  long samples; /* readers: received; writers: written */
} probe;

static int create_probe(dds_entity_t pp, dds_entity_t tp, probe* p) {
  dds_qos_t* q =
      p->profile == 2 ? agents_writer_qos(p->topic->writer_profile) : ros_qos(p->profile);
  if (q == NULL) {
    fprintf(stderr, "satyrr_ros2_view: no QoS for profile %s\n", p->topic->writer_profile);
    return -1;
  }
  dds_qset_ignorelocal(q, DDS_IGNORELOCAL_PARTICIPANT);
  p->entity =
      p->is_writer ? dds_create_writer(pp, tp, q, NULL) : dds_create_reader(pp, tp, q, NULL);
  dds_delete_qos(q);
  if (p->entity < 0) {
    fprintf(stderr, "satyrr_ros2_view: %s %s %s: %s\n", p->name, p->is_writer ? "writer" : "reader",
            kProfileNames[p->profile], dds_strretcode(p->entity));
    return -1;
  }
  return 0;
}

/* The matched readers of writer `wr` that are reliable (they acknowledge). */
static int reliable_readers(dds_entity_t wr) {
  dds_instance_handle_t h[kMaxMatched];
  const dds_return_t n = dds_get_matched_subscriptions(wr, h, kMaxMatched);
  int reliable = 0;
  for (dds_return_t i = 0; i < n && i < kMaxMatched; ++i) {
    dds_builtintopic_endpoint_t* e = dds_get_matched_subscription_data(wr, h[i]);
    if (e == NULL) continue;
    dds_reliability_kind_t rel = DDS_RELIABILITY_BEST_EFFORT;
    dds_duration_t blocking = 0;
    if (dds_qget_reliability(e->qos, &rel, &blocking) && rel == DDS_RELIABILITY_RELIABLE)
      ++reliable;
    dds_builtintopic_free_endpoint(e);
  }
  return reliable;
}

static long take_all(dds_entity_t rd) {
  void* buf[kTakeMax];
  dds_sample_info_t info[kTakeMax];
  long valid = 0;
  for (;;) {
    buf[0] = NULL;
    const int n = dds_take(rd, buf, info, kTakeMax, kTakeMax);
    if (n <= 0) break;
    for (int i = 0; i < n; ++i) valid += info[i].valid_data ? 1 : 0;
    dds_return_loan(rd, buf, n);
    if (n < kTakeMax) break;
  }
  return valid;
}

int view_match(dds_entity_t pp, const char* robot, double settle_s, double samples_s, FILE* out) {
  enum { kMaxProbes = satyrr_wire_topic_count * (2 + kProfiles) };
  probe probes[kMaxProbes];
  int np = 0;
  for (int t = 0; t < satyrr_wire_topic_count; ++t) {
    const satyrr_wire_topic* row = &satyrr_wire_topics[t];
    char name[128];
    snprintf(name, sizeof name, row->name_fmt, robot);
    const dds_entity_t tp = dds_create_topic(pp, row->desc, name, NULL, NULL);
    if (tp < 0) {
      fprintf(stderr, "satyrr_ros2_view: topic %s: %s\n", name, dds_strretcode(tp));
      return -1;
    }
    for (int w = 0; w < 2; ++w) {
      if (w == 1 && !row->written_by_hmi) continue;
      for (int prof = 0; prof < kProfiles; ++prof) {
        if (prof >= 2 && w == 0) continue; /* readers: rmw's profiles only */
        probe* p = &probes[np];
        memset(p, 0, sizeof *p);
        p->topic = row;
        snprintf(p->name, sizeof p->name, "%s", name);
        p->profile = prof;
        p->is_writer = w;
        if (create_probe(pp, tp, p) != 0) return -1;
        ++np;
      }
    }
  }
  /* Discovery of the agents is complete (view_discover): matching needs their answer to our
   * announcements only. */
  view_sleep_s(settle_s);
  for (int i = 0; i < np; ++i) {
    if (!probes[i].is_writer) take_all(probes[i].entity); /* count from now on */
  }
  /* Samples: readers take what arrives in samples_s, longer (up to kMaxSamplesS) while a
   * matched reader has none yet (the agents may answer our announcements late on a loaded
   * machine); matched writers write a zeroed sample (no strings or sequences in the wire types)
   * every 0.1 s. */
  const double kMaxSamplesS = 6.0;
  for (double t = 0.0; t < kMaxSamplesS; t += 0.1) {
    int waiting = 0;
    for (int i = 0; i < np; ++i) {
      probe* p = &probes[i];
      if (p->is_writer) {
        dds_publication_matched_status_t st;
        if (dds_get_publication_matched_status(p->entity, &st) == DDS_RETCODE_OK &&
            st.current_count > 0) {
          void* sample = calloc(1, p->topic->desc->m_size);
          if (sample != NULL && dds_write(p->entity, sample) == DDS_RETCODE_OK) ++p->samples;
          free(sample);
        }
      } else {
        p->samples += take_all(p->entity);
        dds_subscription_matched_status_t st;
        if (p->samples == 0 && dds_get_subscription_matched_status(p->entity, &st) == 0 &&
            st.current_count > 0)
          ++waiting;
      }
    }
    if (t >= samples_s && waiting == 0) break;
    view_sleep_s(0.1);
  }
  fprintf(out, "  match:\n");
  for (int i = 0; i < np; ++i) {
    probe* p = &probes[i];
    uint32_t matched = 0, incompatible = 0;
    dds_qos_policy_id_t policy = DDS_INVALID_QOS_POLICY_ID;
    const char* acked = "n/a";
    if (p->is_writer) {
      dds_publication_matched_status_t m;
      dds_offered_incompatible_qos_status_t inc;
      dds_get_publication_matched_status(p->entity, &m);
      dds_get_offered_incompatible_qos_status(p->entity, &inc);
      matched = m.current_count;
      incompatible = inc.total_count;
      policy = inc.last_policy_id;
      /* A reliable writer's samples are acknowledged by its reliable matched readers (a
       * best-effort reader acknowledges nothing: no evidence either way). */
      dds_reliability_kind_t rel = DDS_RELIABILITY_BEST_EFFORT;
      dds_duration_t blocking = 0;
      dds_qos_t* q = dds_create_qos();
      if (dds_get_qos(p->entity, q) == DDS_RETCODE_OK) dds_qget_reliability(q, &rel, &blocking);
      dds_delete_qos(q);
      if (rel == DDS_RELIABILITY_RELIABLE && p->samples > 0 && reliable_readers(p->entity) > 0) {
        acked = dds_wait_for_acks(p->entity, DDS_SECS(3)) == DDS_RETCODE_OK ? "true" : "false";
      }
    } else {
      dds_subscription_matched_status_t m;
      dds_requested_incompatible_qos_status_t inc;
      dds_get_subscription_matched_status(p->entity, &m);
      dds_get_requested_incompatible_qos_status(p->entity, &inc);
      matched = m.current_count;
      incompatible = inc.total_count;
      policy = inc.last_policy_id;
    }
    fprintf(out,
            "    - {topic: \"%s\", key: %s, endpoint: %s, profile: %s, matched: %u, "
            "incompatible: %u, policy: %s, samples: %ld, acked: \"%s\"}\n",
            p->name, p->topic->key, p->is_writer ? "writer" : "reader", kProfileNames[p->profile],
            matched, incompatible, policy_name(policy), p->samples, acked);
  }
  return 0;
}
