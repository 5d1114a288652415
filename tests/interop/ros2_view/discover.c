/* What a ROS 2 node sees of the agents in discovery: the builtin topics DCPSParticipant,
 * DCPSPublication and DCPSSubscription (what `ros2 topic list -t` and `ros2 topic info -v`
 * read), every endpoint of every other participant with its QoS. */
#include <dds/dds.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "ros2_view.h"

enum { kMaxSamples = 512 };

static uint64_t guid_hash(const dds_guid_t* g) {
  uint64_t h = 1469598103934665603ULL;
  for (size_t i = 0; i < sizeof g->v; ++i) h = (h ^ g->v[i]) * 1099511628211ULL;
  return h;
}

/* The alive samples of builtin reader `rd`, loaned (dds_return_loan by the caller). */
static int read_alive(dds_entity_t rd, void** buf, dds_sample_info_t* info) {
  buf[0] = NULL;
  return dds_read_mask(rd, buf, info, kMaxSamples, kMaxSamples,
                       DDS_ANY_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ALIVE_INSTANCE_STATE);
}

/* Counts the other participants and fingerprints the endpoints they announce. */
static int snapshot(dds_entity_t rd_pp, dds_entity_t rd_pub, dds_entity_t rd_sub,
                    const dds_guid_t* self, int* participants, uint64_t* fingerprint) {
  void* buf[kMaxSamples];
  dds_sample_info_t info[kMaxSamples];
  int n = read_alive(rd_pp, buf, info);
  if (n < 0) return n;
  *participants = 0;
  for (int i = 0; i < n; ++i) {
    const dds_builtintopic_participant_t* p = buf[i];
    if (info[i].valid_data && memcmp(&p->key, self, sizeof *self) != 0) ++*participants;
  }
  dds_return_loan(rd_pp, buf, n);
  *fingerprint = 0;
  const dds_entity_t eps[2] = {rd_pub, rd_sub};
  for (int k = 0; k < 2; ++k) {
    n = read_alive(eps[k], buf, info);
    if (n < 0) return n;
    for (int i = 0; i < n; ++i) {
      const dds_builtintopic_endpoint_t* e = buf[i];
      if (info[i].valid_data) *fingerprint += guid_hash(&e->key) + (uint64_t)k;
    }
    dds_return_loan(eps[k], buf, n);
  }
  return 0;
}

static void print_guid(FILE* out, const dds_guid_t* g) {
  for (size_t i = 0; i < sizeof g->v; ++i) fprintf(out, "%02x", g->v[i]);
}

static void print_endpoints(FILE* out, dds_entity_t rd, const char* kind, const dds_guid_t* self) {
  void* buf[kMaxSamples];
  dds_sample_info_t info[kMaxSamples];
  const int n = read_alive(rd, buf, info);
  for (int i = 0; i < n; ++i) {
    const dds_builtintopic_endpoint_t* e = buf[i];
    if (!info[i].valid_data || memcmp(&e->participant_key, self, sizeof *self) == 0) continue;
    dds_reliability_kind_t rel = DDS_RELIABILITY_BEST_EFFORT;
    dds_duration_t blocking = 0;
    dds_durability_kind_t dur = DDS_DURABILITY_VOLATILE;
    dds_history_kind_t hist = DDS_HISTORY_KEEP_LAST;
    int32_t depth = 1;
    dds_duration_t deadline = DDS_INFINITY;
    dds_liveliness_kind_t liv = DDS_LIVELINESS_AUTOMATIC;
    dds_duration_t lease = DDS_INFINITY;
    dds_qget_reliability(e->qos, &rel, &blocking);
    dds_qget_durability(e->qos, &dur);
    dds_qget_history(e->qos, &hist, &depth);
    dds_qget_deadline(e->qos, &deadline);
    dds_qget_liveliness(e->qos, &liv, &lease);
    char dl[32], ls[32];
    fprintf(out, "    - {topic: \"%s\", type: \"%s\", kind: %s, participant: \"", e->topic_name,
            e->type_name, kind);
    print_guid(out, &e->participant_key);
    fprintf(out,
            "\", reliability: %s, durability: %s, history: %s, depth: %d, deadline_ms: %s, "
            "liveliness: %s, lease_ms: %s}\n",
            view_reliability_name(rel), view_durability_name(dur),
            hist == DDS_HISTORY_KEEP_ALL ? "keep_all" : "keep_last", (int)depth,
            view_duration_ms(deadline, dl, sizeof dl),
            liv == DDS_LIVELINESS_AUTOMATIC ? "automatic" : "manual",
            view_duration_ms(lease, ls, sizeof ls));
  }
  if (n > 0) dds_return_loan(rd, buf, n);
}

int view_discover(dds_entity_t pp, int min_participants, double settle_s, double timeout_s,
                  FILE* out) {
  dds_guid_t self;
  if (dds_get_guid(pp, &self) != DDS_RETCODE_OK) return -1;
  const dds_entity_t rd_pp = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, NULL, NULL);
  const dds_entity_t rd_pub = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, NULL, NULL);
  const dds_entity_t rd_sub = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, NULL, NULL);
  if (rd_pp < 0 || rd_pub < 0 || rd_sub < 0) return -1;
  const double step_s = 0.25;
  double waited = 0.0, stable = 0.0;
  uint64_t last = 0;
  int participants = 0;
  for (;;) {
    uint64_t fp = 0;
    if (snapshot(rd_pp, rd_pub, rd_sub, &self, &participants, &fp) < 0) return -1;
    stable = (fp == last && participants >= min_participants) ? stable + step_s : 0.0;
    last = fp;
    if (stable >= settle_s) break;
    if (waited >= timeout_s) return -1;
    view_sleep_s(step_s);
    waited += step_s;
  }
  fprintf(out, "  discovery_s: %.2f\n  participants:\n", waited);
  void* buf[kMaxSamples];
  dds_sample_info_t info[kMaxSamples];
  const int n = read_alive(rd_pp, buf, info);
  for (int i = 0; i < n; ++i) {
    const dds_builtintopic_participant_t* p = buf[i];
    if (!info[i].valid_data || memcmp(&p->key, &self, sizeof self) == 0) continue;
    char* name = NULL;
    fprintf(out, "    - {key: \"");
    print_guid(out, &p->key);
    const int named = dds_qget_entity_name(p->qos, &name) && name != NULL;
    fprintf(out, "\", name: \"%s\"}\n", named ? name : "");
    dds_free(name);
  }
  if (n > 0) dds_return_loan(rd_pp, buf, n);
  fprintf(out, "  endpoints:\n");
  print_endpoints(out, rd_pub, "writer", &self);
  print_endpoints(out, rd_sub, "reader", &self);
  dds_delete(rd_pp);
  dds_delete(rd_pub);
  dds_delete(rd_sub);
  return participants;
}
