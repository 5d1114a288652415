// satyrr_plot on a small bag (RobotState, TeleopCommand, HmiState, LinkStats made with the
// generated types, stored by BagWriter): it writes every PNG it documents, each a real PNG.
#include <gtest/gtest.h>
#include <satyrr_msgs/HmiStatePubSubTypes.h>
#include <satyrr_msgs/LinkStatsPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <cmath>
#include <satyrr_msgs/wire.hpp>

#include "satyrr/recorder/bag_writer.hpp"
#include "satyrr/recorder/project_topics.hpp"
#include "satyrr/testing/process.hpp"
#include "satyrr/topics/topic_table.hpp"

namespace {

using namespace satyrr::recorder;
namespace w = satyrr::wire;

template <typename PubSubType>
void put(BagWriter& bag, std::size_t topic, std::int64_t t_ns, typename PubSubType::type& sample) {
  PubSubType t;
  eprosima::fastrtps::rtps::SerializedPayload_t p(t.m_typeSize);
  ASSERT_TRUE(t.serialize(&sample, &p));
  ASSERT_EQ(bag.write(topic, t_ns, t_ns - 100000, p.data, p.length), BagStatus::kOk);
}

TEST(SatyrrPlot, when_given_a_small_bag_expect_every_documented_png_written) {
  const std::string dir = satyrr::testing::make_temp_dir("plot");
  std::vector<BagTopic> topics;
  std::map<std::string, std::size_t> index;
  for (const auto& t : project_topics()) {
    const std::string name = satyrr::topics::resolve(t.name, satyrr::topics::kDefaultRobotName);
    index[name] = topics.size();
    topics.push_back({name, t.type, "", t.idl_definition});
  }
  BagWriter bag;
  std::string error;
  ASSERT_TRUE(bag.open({dir + "/bag", 1u << 20}, topics, error)) << error;
  const std::int64_t t0 = 1'700'000'000'000'000'000LL;
  for (int i = 0; i < 300; ++i) {
    const std::int64_t t = t0 + i * 10'000'000LL;
    const double s = i * 0.01;
    w::TeleopCommand c;
    c.header().seq(static_cast<std::uint32_t>(i + 1));
    c.forward_velocity_mps(s < 1.0 ? 0.0 : 0.8);
    put<w::TeleopCommandPubSubType>(
        bag, index[satyrr::topics::dds_name(satyrr::topics::kTeleopCommand)], t, c);
    w::RobotState r;
    r.header().seq(static_cast<std::uint32_t>(i + 1));
    r.safety_state(s < 1.0 ? w::SAFETY_STATE_BALANCING : w::SAFETY_STATE_TELEOPERATED);
    r.velocity_mps(0.8 * (1.0 - std::exp(-s)));
    r.velocity_des_mps(s < 1.0 ? 0.0 : 0.8);
    r.pitch_rad(0.02 * std::sin(s));
    r.wheel_torque_nm({0.5, 0.6});
    r.hip_torque_nm({1.0, 1.1});
    r.echo().valid(true);
    r.echo().send_stamp_realtime_ns(t - 2'000'000);
    r.echo().receive_stamp_realtime_ns(t - 1'500'000);
    put<w::RobotStatePubSubType>(bag, index[satyrr::topics::dds_name(satyrr::topics::kRobotState)],
                                 t, r);
    w::HmiState h;
    h.torso_px_m(0.05 * std::sin(s));
    h.actuator_force_n({10.0 * s, -10.0 * s});
    put<w::HmiStatePubSubType>(bag, index[satyrr::topics::dds_name(satyrr::topics::kHmiState)], t,
                               h);
    if (i % 20 == 0) {
      w::LinkStats l;
      l.side(i % 40 == 0 ? w::LINK_SIDE_ROBOT : w::LINK_SIDE_HMI);
      l.rx().one_way().p50_ms(0.4);
      l.rx().loss_percent_window(i % 80 == 0 ? 1.0 : 0.0);
      put<w::LinkStatsPubSubType>(bag, index[satyrr::topics::dds_name(satyrr::topics::kLinkStats)],
                                  t, l);
    }
  }
  ASSERT_EQ(bag.close(), BagStatus::kOk);

  satyrr::testing::ChildProcess plot(
      "/usr/bin/python3",
      {SATYRR_PLOT, dir + "/bag", "--out", dir + "/plots", "--satyrr-bag", SATYRR_BAG},
      dir + "/plot");
  const auto rc = plot.wait(120);
  ASSERT_TRUE(rc.has_value());
  ASSERT_EQ(*rc, 0) << plot.stderr_text();
  for (const char* png : {"velocity.png", "pitch.png", "yaw_rate.png", "torques.png",
                          "safety_state.png", "link.png", "pilot.png"}) {
    const std::string data = satyrr::testing::read_file(dir + "/plots/" + png);
    ASSERT_GT(data.size(), 1000U) << png;
    EXPECT_EQ(data.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << png;
  }
}

}  // namespace
