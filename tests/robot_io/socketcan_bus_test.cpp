// SocketCAN over vcan0 (label socketcan; runs in the UML guest on kernels without AF_CAN).
// Receive timeouts for frames that must arrive are >= 1 s: the guest is slow.
#include <linux/can.h>
#include <linux/can/error.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>

#include <cstring>

#include "satyrr/common/clock.hpp"
#include "socketcan_support.hpp"

using namespace satyrr::robot_io;

namespace {
constexpr std::int64_t kWaitNs = 2'000'000'000;

CanFrame make(std::uint32_t id, std::uint8_t first) {
  CanFrame f;
  f.id = id;
  f.dlc = 3;
  f.data = {first, 0xAB, 0xCD};
  return f;
}
}  // namespace

TEST(SocketCan, when_frame_sent_expect_other_socket_receives_it_with_kernel_stamp) {
  SATYRR_OPEN_BUS_OR_SKIP(tx);
  SATYRR_OPEN_BUS_OR_SKIP(rx);
  const std::int64_t before = satyrr::mono_now_ns();
  ASSERT_EQ(tx->send(make(0x123, 7)), CanIoStatus::kOk);
  CanFrame got;
  ASSERT_EQ(rx->receive(got, satyrr::mono_now_ns() + kWaitNs), CanIoStatus::kOk);
  const std::int64_t after = satyrr::mono_now_ns();
  EXPECT_EQ(got, make(0x123, 7));
  // kernel stamp converted to CLOCK_MONOTONIC: between send and return (1 ms slack for the
  // realtime/monotonic conversion)
  EXPECT_GE(got.stamp_mono_ns, before - 1'000'000);
  EXPECT_LE(got.stamp_mono_ns, after + 1'000'000);
  EXPECT_EQ(rx->stats().frames_received, 1U);
  // the sender does not see its own frame
  EXPECT_EQ(tx->receive(got, satyrr::mono_now_ns()), CanIoStatus::kTimeout);
}

TEST(SocketCan, when_filter_set_expect_only_matching_ids_delivered) {
  const CanFilter only_master[] = {{0x000, 0x7FF}};
  SATYRR_OPEN_BUS_OR_SKIP(tx);
  SATYRR_OPEN_BUS_OR_SKIP(rx, only_master);
  ASSERT_EQ(tx->send(make(0x005, 1)), CanIoStatus::kOk);
  ASSERT_EQ(tx->send(make(0x100, 2)), CanIoStatus::kOk);
  ASSERT_EQ(tx->send(make(0x000, 3)), CanIoStatus::kOk);
  CanFrame got;
  ASSERT_EQ(rx->receive(got, satyrr::mono_now_ns() + kWaitNs), CanIoStatus::kOk);
  EXPECT_EQ(got, make(0x000, 3));
  EXPECT_EQ(rx->receive(got, satyrr::mono_now_ns() + 100'000'000), CanIoStatus::kTimeout);
}

TEST(SocketCan, when_nothing_arrives_expect_timeout_not_before_deadline) {
  SATYRR_OPEN_BUS_OR_SKIP(rx);
  CanFrame got;
  const std::int64_t deadline = satyrr::mono_now_ns() + 50'000'000;
  EXPECT_EQ(rx->receive(got, deadline), CanIoStatus::kTimeout);
  EXPECT_GE(satyrr::mono_now_ns(), deadline);
  // a deadline in the past polls once and returns at once
  EXPECT_EQ(rx->receive(got, 0), CanIoStatus::kTimeout);
}

TEST(SocketCan, when_error_frames_on_bus_expect_bus_faults_and_data_still_delivered) {
  SATYRR_OPEN_BUS_OR_SKIP(rx);
  SATYRR_OPEN_BUS_OR_SKIP(tx);
  // vcan has no controller; a raw socket can put error-class frames on it, which the
  // kernel delivers to sockets subscribed with CAN_RAW_ERR_FILTER like a controller's.
  const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  ASSERT_GE(fd, 0);
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, "vcan0", IFNAMSIZ - 1);
  ASSERT_EQ(::ioctl(fd, SIOCGIFINDEX, &ifr), 0);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  can_frame passive{};
  passive.can_id = CAN_ERR_FLAG | CAN_ERR_CRTL;
  passive.len = CAN_ERR_DLC;
  passive.data[1] = CAN_ERR_CRTL_TX_PASSIVE;
  ASSERT_EQ(::write(fd, &passive, sizeof passive), static_cast<ssize_t>(sizeof passive));
  ASSERT_EQ(tx->send(make(0x042, 9)), CanIoStatus::kOk);
  CanFrame got;
  ASSERT_EQ(rx->receive(got, satyrr::mono_now_ns() + kWaitNs), CanIoStatus::kOk);
  EXPECT_EQ(got, make(0x042, 9)) << "error frames are consumed, data frames delivered";
  EXPECT_EQ(rx->bus_faults(), satyrr::robot::kBusFaultErrorPassive);
  can_frame off{};
  off.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  off.len = CAN_ERR_DLC;
  ASSERT_EQ(::write(fd, &off, sizeof off), static_cast<ssize_t>(sizeof off));
  EXPECT_EQ(rx->receive(got, satyrr::mono_now_ns() + 1'000'000'000), CanIoStatus::kTimeout);
  EXPECT_TRUE(rx->bus_faults() & satyrr::robot::kBusFaultBusOff);
  EXPECT_EQ(rx->stats().error_frames, 2U);
  rx->clear_bus_faults();
  EXPECT_EQ(rx->bus_faults(), 0U);
  ::close(fd);
}

TEST(SocketCan, when_interface_missing_expect_error_naming_it_and_errno_text) {
  SATYRR_OPEN_BUS_OR_SKIP(probe);  // only meaningful where AF_CAN exists
  try {
    SocketCanBus bus("nosuchcan7");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("nosuchcan7"), std::string::npos) << msg;
    EXPECT_NE(msg.find("No such device"), std::string::npos) << msg;
  }
}

TEST(SocketCanError, when_error_frame_decoded_expect_fault_bits) {
  std::uint8_t data[8] = {0, CAN_ERR_CRTL_RX_PASSIVE, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(bus_faults_from_error_frame(CAN_ERR_FLAG | CAN_ERR_CRTL, data, 8),
            satyrr::robot::kBusFaultErrorPassive);
  EXPECT_EQ(bus_faults_from_error_frame(CAN_ERR_FLAG | CAN_ERR_BUSOFF, data, 8),
            satyrr::robot::kBusFaultBusOff);
  EXPECT_EQ(bus_faults_from_error_frame(CAN_ERR_FLAG | CAN_ERR_TX_TIMEOUT, data, 8),
            satyrr::robot::kBusFaultTxFailed);
  data[1] = CAN_ERR_CRTL_RX_WARNING;
  EXPECT_EQ(bus_faults_from_error_frame(CAN_ERR_FLAG | CAN_ERR_CRTL, data, 8), 0U);
}
