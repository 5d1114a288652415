#include "satyrr/robot_io/socketcan_bus.hpp"

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "satyrr/common/clock.hpp"

namespace satyrr::robot_io {

namespace {
[[noreturn]] void fail(const std::string& interface, const std::string& what, int err) {
  throw std::runtime_error("SocketCAN " + interface + ": " + what + ": " + std::strerror(err));
}
}  // namespace

std::uint32_t bus_faults_from_error_frame(std::uint32_t can_id, const std::uint8_t* data,
                                          std::uint8_t dlc) {
  std::uint32_t faults = 0;
  if (can_id & CAN_ERR_BUSOFF) faults |= robot::kBusFaultBusOff;
  if (can_id & CAN_ERR_TX_TIMEOUT) faults |= robot::kBusFaultTxFailed;
  if ((can_id & CAN_ERR_CRTL) && dlc > 1 &&
      (data[1] & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE))) {
    faults |= robot::kBusFaultErrorPassive;
  }
  return faults;
}

SocketCanBus::SocketCanBus(const std::string& interface, std::span<const CanFilter> filters)
    : interface_(interface) {
  if (interface.empty() || interface.size() >= IFNAMSIZ) {
    throw std::runtime_error("SocketCAN: bad interface name '" + interface + "'");
  }
  fd_ = UniqueFd(::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW));
  if (!fd_.valid()) {
    const int err = errno;
    if (err == EAFNOSUPPORT) {
      throw SocketCanUnavailable("SocketCAN " + interface + ": socket(PF_CAN): " +
                                 std::strerror(err) + " (kernel without CAN support)");
    }
    fail(interface, "socket(PF_CAN, SOCK_RAW, CAN_RAW)", err);
  }
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, interface.c_str(), IFNAMSIZ - 1);
  if (::ioctl(fd_.get(), SIOCGIFINDEX, &ifr) < 0)
    fail(interface, "no such interface (SIOCGIFINDEX)", errno);

  if (!filters.empty()) {
    std::vector<can_filter> kf;
    for (const auto& f : filters)
      kf.push_back(
          can_filter{f.id & CAN_SFF_MASK, (f.mask & CAN_SFF_MASK) | CAN_EFF_FLAG | CAN_RTR_FLAG});
    if (::setsockopt(fd_.get(), SOL_CAN_RAW, CAN_RAW_FILTER, kf.data(),
                     static_cast<socklen_t>(kf.size() * sizeof(can_filter))) < 0) {
      fail(interface, "setsockopt(CAN_RAW_FILTER)", errno);
    }
  }
  const can_err_mask_t err_mask =
      CAN_ERR_TX_TIMEOUT | CAN_ERR_CRTL | CAN_ERR_BUSOFF | CAN_ERR_RESTARTED;
  if (::setsockopt(fd_.get(), SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) < 0) {
    fail(interface, "setsockopt(CAN_RAW_ERR_FILTER)", errno);
  }
  const int on = 1;
  if (::setsockopt(fd_.get(), SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) < 0) {
    fail(interface, "setsockopt(SO_TIMESTAMPNS)", errno);
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(fd_.get(), reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0)
    fail(interface, "bind", errno);
}

CanIoStatus SocketCanBus::send(const CanFrame& frame) noexcept {
  can_frame kf{};
  kf.can_id = frame.id & CAN_SFF_MASK;
  kf.len = frame.dlc > 8 ? 8 : frame.dlc;
  std::memcpy(kf.data, frame.data.data(), kf.len);
  const ssize_t n = ::send(fd_.get(), &kf, sizeof kf, 0);
  if (n != static_cast<ssize_t>(sizeof kf)) {
    ++stats_.send_failures;
    faults_ |= robot::kBusFaultTxFailed;  // ENOBUFS/EAGAIN: tx queue full, bus not draining
    return CanIoStatus::kError;
  }
  ++stats_.frames_sent;
  return CanIoStatus::kOk;
}

CanIoStatus SocketCanBus::read_one(CanFrame& frame, bool& was_error) noexcept {
  can_frame kf{};
  iovec iov{&kf, sizeof kf};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t n = ::recvmsg(fd_.get(), &msg, MSG_DONTWAIT);
  if (n < 0)
    return (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) ? CanIoStatus::kTimeout
                                                                       : CanIoStatus::kError;
  if (n != static_cast<ssize_t>(sizeof kf)) return CanIoStatus::kError;
  std::int64_t kernel_rt_ns = 0;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec ts{};
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      kernel_rt_ns = to_ns(ts);
    }
  }
  if (kf.can_id & CAN_ERR_FLAG) {
    was_error = true;
    ++stats_.error_frames;
    faults_ |= bus_faults_from_error_frame(kf.can_id, kf.data, kf.len);
    return CanIoStatus::kOk;
  }
  was_error = false;
  ++stats_.frames_received;
  frame.id = kf.can_id & CAN_SFF_MASK;
  frame.dlc = kf.len > 8 ? 8 : kf.len;
  frame.data = {};
  std::memcpy(frame.data.data(), kf.data, frame.dlc);
  const std::int64_t mono = mono_now_ns();
  // realtime -> monotonic: subtract the current realtime-monotonic offset.
  frame.stamp_mono_ns = kernel_rt_ns != 0 ? kernel_rt_ns - (realtime_now_ns() - mono) : mono;
  return CanIoStatus::kOk;
}

CanIoStatus SocketCanBus::receive(CanFrame& frame, std::int64_t deadline_mono_ns) noexcept {
  for (;;) {
    bool was_error = false;
    const CanIoStatus s = read_one(frame, was_error);
    if (s == CanIoStatus::kError) return s;
    if (s == CanIoStatus::kOk && !was_error) return s;
    if (s == CanIoStatus::kOk) continue;  // error frame consumed, keep looking
    const std::int64_t remaining = deadline_mono_ns - mono_now_ns();
    if (remaining <= 0) return CanIoStatus::kTimeout;
    pollfd p{fd_.get(), POLLIN, 0};
    const timespec ts = to_timespec(remaining);
    const int r = ::ppoll(&p, 1, &ts, nullptr);
    if (r < 0 && errno != EINTR) return CanIoStatus::kError;
    if (r == 0) return CanIoStatus::kTimeout;
  }
}

}  // namespace satyrr::robot_io
