#pragma once
// Whole-system recording tests: satyrr_record, robot_agent and hmi_agent as processes over
// real Fast DDS on this host (domain per test), and the bag they leave.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "satyrr/recorder/bag_reader.hpp"
#include "satyrr/testing/process.hpp"

namespace satyrr::recorder::testing {

using satyrr::testing::ChildProcess;

inline std::string domain_str(int d) { return std::to_string(d); }

inline std::unique_ptr<ChildProcess> start_recorder(const std::string& dir, const std::string& bag,
                                                    int domain,
                                                    const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"--out",          bag,
                                   "--profiles",     SATYRR_PROFILES_FILE,
                                   "--domain-id",    domain_str(domain),
                                   "--summary-file", dir + "/record_summary.yaml"};
  args.insert(args.end(), extra.begin(), extra.end());
  return std::make_unique<ChildProcess>(SATYRR_RECORD, args, dir + "/record");
}

inline std::unique_ptr<ChildProcess> start_robot(const std::string& dir, int domain,
                                                 double duration_s,
                                                 const std::string& tag = "robot") {
  return std::make_unique<ChildProcess>(
      SATYRR_ROBOT_AGENT,
      std::vector<std::string>{"-c", SATYRR_CONFIG_DIR "/robot.yaml", "--domain-id",
                               domain_str(domain), "--duration", std::to_string(duration_s), "-q",
                               "--state-dir", dir, "--summary-file",
                               dir + "/" + tag + "_summary.yaml"},
      dir + "/" + tag);
}

// The default hmi.yaml: the simulated operator arms the robot and drives it 4 m to the mark.
inline std::unique_ptr<ChildProcess> start_hmi(const std::string& dir, int domain,
                                               double duration_s) {
  return std::make_unique<ChildProcess>(
      SATYRR_HMI_AGENT,
      std::vector<std::string>{"-c", SATYRR_CONFIG_DIR "/hmi.yaml", "--domain-id",
                               domain_str(domain), "--duration", std::to_string(duration_s), "-q",
                               "--summary-file", dir + "/hmi_summary.yaml"},
      dir + "/hmi");
}

// Rows per topic name over every file of the bag.
inline std::map<std::string, std::uint64_t> rows_per_topic(const std::string& bag_dir) {
  BagReader r;
  std::string error;
  EXPECT_TRUE(r.open(bag_dir, error)) << error;
  std::map<std::string, std::uint64_t> n;
  for (const auto& t : r.topics()) n[t.name] = 0;
  EXPECT_TRUE(r.for_each(
      [&](const BagMessage& m) {
        ++n[r.topics()[m.topic].name];
        return true;
      },
      error))
      << error;
  return n;
}

inline std::string integrity_check(const std::string& file) {
  std::string error;
  sqlite3* db = open_bag_file_readonly(file, error);
  if (db == nullptr) return error;
  std::string out;
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &st, nullptr) == SQLITE_OK) {
    while (sqlite3_step(st) == SQLITE_ROW)
      out += reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
  } else {
    out = sqlite3_errmsg(db);
  }
  sqlite3_finalize(st);
  sqlite3_close(db);
  return out;
}

// Runs a tool to completion; its stdout.
inline std::string run_tool(const std::string& program, const std::vector<std::string>& args,
                            const std::string& log, int* rc, double timeout_s = 120) {
  ChildProcess p(program, args, log);
  const auto r = p.wait(timeout_s);
  *rc = r ? *r : -1;
  return p.stdout_text() + p.stderr_text();
}

}  // namespace satyrr::recorder::testing
