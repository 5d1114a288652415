/* satyrr_ros2_view: joins a DDS domain as a ROS 2 node would (CycloneDDS, rmw_cyclonedds's DDS)
 * and reports, as YAML, what it sees of the SATYRR agents there:
 *   - discovery: every endpoint the other participants announce (DCPSPublication and
 *     DCPSSubscription: topic, type, writer/reader, reliability, durability, history, deadline,
 *     liveliness lease), with the announcing participant's name;
 *   - match: for every wire topic of robot NAME, which of rmw's QoS profiles (default, sensor
 *     data) match the agents' endpoints, and whether samples flow.
 *
 *   satyrr_ros2_view --domain-id N [--robot NAME] [--participants 2] [--out FILE]
 * Exit status: 0 done, 1 discovery timed out, 2 bad arguments or DDS setup.
 */
#define _GNU_SOURCE
#include <dds/dds.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ros2_view.h"

void view_sleep_s(double s) {
  struct timespec ts;
  ts.tv_sec = (time_t)s;
  ts.tv_nsec = (long)((s - (double)ts.tv_sec) * 1e9);
  nanosleep(&ts, NULL);
}

const char* view_reliability_name(dds_reliability_kind_t k) {
  return k == DDS_RELIABILITY_RELIABLE ? "reliable" : "best_effort";
}

const char* view_durability_name(dds_durability_kind_t k) {
  switch (k) {
    case DDS_DURABILITY_VOLATILE:
      return "volatile";
    case DDS_DURABILITY_TRANSIENT_LOCAL:
      return "transient_local";
    case DDS_DURABILITY_TRANSIENT:
      return "transient";
    case DDS_DURABILITY_PERSISTENT:
      return "persistent";
  }
  return "?";
}

const char* view_duration_ms(dds_duration_t d, char* buf, size_t n) {
  if (d == DDS_INFINITY) {
    snprintf(buf, n, "inf");
  } else {
    snprintf(buf, n, "%.3f", (double)d / 1e6);
  }
  return buf;
}

int main(int argc, char** argv) {
  long domain = -1;
  const char* robot = "satyrr";
  const char* out_path = NULL;
  int participants = 2;
  static const struct option longopts[] = {{"domain-id", required_argument, NULL, 'd'},
                                           {"robot", required_argument, NULL, 'r'},
                                           {"participants", required_argument, NULL, 'p'},
                                           {"out", required_argument, NULL, 'o'},
                                           {NULL, 0, NULL, 0}};
  int c;
  while ((c = getopt_long(argc, argv, "", longopts, NULL)) != -1) {
    switch (c) {
      case 'd':
        domain = strtol(optarg, NULL, 10);
        break;
      case 'r':
        robot = optarg;
        break;
      case 'p':
        participants = atoi(optarg);
        break;
      case 'o':
        out_path = optarg;
        break;
      default:
        domain = -1;
        optind = argc + 1;
        break;
    }
  }
  if (domain < 0 || domain > 232 || optind != argc || participants < 1) {
    fprintf(stderr, "usage: %s --domain-id N [--robot NAME] [--participants N] [--out FILE]\n",
            argv[0]);
    return 2;
  }
  FILE* out = stdout;
  if (out_path != NULL && (out = fopen(out_path, "w")) == NULL) {
    perror(out_path);
    return 2;
  }
  const dds_entity_t pp = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  if (pp < 0) {
    fprintf(stderr, "satyrr_ros2_view: dds_create_participant: %s\n", dds_strretcode(pp));
    return 2;
  }
  fprintf(out, "ros2_view:\n  domain_id: %ld\n  robot: %s\n", domain, robot);
  /* Discovery first, before this participant has endpoints of its own. */
  const int n = view_discover(pp, participants, 2.0, 20.0, out);
  int rc = 0;
  if (n < 0) {
    fprintf(stderr, "satyrr_ros2_view: discovery failed or timed out\n");
    rc = 1;
  } else if (view_match(pp, robot, 2.0, 1.5, out) != 0) {
    rc = 2;
  }
  fflush(out);
  if (out != stdout) fclose(out);
  dds_delete(pp);
  return rc;
}
