// The bag's disk fills up (a 512 KiB tmpfs in the recorder's own mount namespace): recording
// stops with a message naming the full disk, the drops are counted, and both agents run on
// undisturbed (clean exit, commands echoed). Needs root (mount namespace), like the fault tests.
#include <sys/stat.h>

#include <csignal>
#include <cstdlib>
#include <thread>

#include "recording_fixture.hpp"

namespace {

using namespace satyrr::recorder::testing;

TEST(Recording,
     when_the_disk_fills_up_expect_recording_stopped_with_a_message_and_the_agents_running_on) {
  // A chroot's root is no mount point, so unshare cannot make the new namespace's mounts
  // private there; a tmpfs mounted anyway would propagate to the host's namespace.
  if (std::system("/usr/bin/unshare --mount --propagation private /bin/true >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "no private mount namespace here (inside a chroot?): the 512 KiB tmpfs cannot "
                    "be mounted";
  const std::string dir = satyrr::testing::make_temp_dir("recording_full");
  const std::string tiny = dir + "/tiny";
  const int domain = SATYRR_TEST_DOMAIN_ID;
  ASSERT_EQ(::mkdir(tiny.c_str(), 0700), 0);
  const std::string cmd =
      "mount -t tmpfs -o size=512k tmpfs '" + tiny + "' && exec '" SATYRR_RECORD "' --out '" +
      tiny + "/bag' --profiles '" SATYRR_PROFILES_FILE "' --domain-id " + std::to_string(domain) +
      " --summary-file '" + dir + "/record_summary.yaml'";
  ChildProcess rec("/usr/bin/unshare",
                   {"--mount", "--propagation", "private", "/bin/sh", "-c", cmd}, dir + "/record");
  auto robot = start_robot(dir, domain, 12);
  auto hmi = start_hmi(dir, domain, 10);
  const auto hmi_rc = hmi->wait(40);
  const auto robot_rc = robot->wait(40);
  rec.signal(SIGINT);
  const auto rec_rc = rec.wait(30);
  ASSERT_TRUE(hmi_rc && robot_rc && rec_rc);
  EXPECT_EQ(*hmi_rc, 0) << hmi->stderr_text();
  EXPECT_EQ(*robot_rc, 0) << robot->stderr_text();
  EXPECT_EQ(*rec_rc, 3) << rec.stderr_text() << rec.stdout_text();
  EXPECT_NE(rec.stderr_text().find("recording stopped: disk full"), std::string::npos)
      << rec.stderr_text();

  const YAML::Node s = YAML::LoadFile(dir + "/record_summary.yaml")["satyrr_record"];
  EXPECT_EQ(s["state"].as<std::string>(), "stopped (disk full)");
  std::uint64_t dropped = 0;
  for (const auto& t : s["topics"]) {
    dropped += t.second["dropped_write"].as<std::uint64_t>();
    EXPECT_EQ(t.second["received"].as<std::uint64_t>(),
              t.second["written"].as<std::uint64_t>() +
                  t.second["dropped_ring"].as<std::uint64_t>() +
                  t.second["dropped_write"].as<std::uint64_t>())
        << t.first.as<std::string>() << ": every sample counted";
  }
  EXPECT_GT(dropped, 1000U);
  // The agents did not notice: the robot received (almost) every command.
  const YAML::Node h = YAML::LoadFile(dir + "/hmi_summary.yaml")["hmi_agent"];
  const auto span = h["commands"]["robot_highest_seq"].as<std::uint64_t>() -
                    h["commands"]["robot_first_seq"].as<std::uint64_t>() + 1;
  EXPECT_GE(static_cast<double>(h["commands"]["robot_received_unique"].as<std::uint64_t>()) /
                static_cast<double>(span),
            0.995);
}

}  // namespace
