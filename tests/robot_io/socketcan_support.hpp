#pragma once
// Opens a SocketCanBus on vcan0 for a socketcan-labelled test. Without AF_CAN or vcan0 the
// test skips, unless SATYRR_REQUIRE_SOCKETCAN is set (inside the UML guest, or on a host
// where the wrapper found vcan0): then it fails, so a broken guest never passes as skipped.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "satyrr/robot_io/socketcan_bus.hpp"

namespace satyrr::robot_io::fakes {

inline constexpr const char* kTestInterface = "vcan0";

inline std::unique_ptr<SocketCanBus> open_test_bus(std::span<const CanFilter> filters = {}) {
  const bool required = std::getenv("SATYRR_REQUIRE_SOCKETCAN") != nullptr;
  try {
    return std::make_unique<SocketCanBus>(kTestInterface, filters);
  } catch (const std::exception& e) {
    if (required) {
      ADD_FAILURE() << "SocketCAN required here but unavailable: " << e.what();
    }
    return nullptr;
  }
}

}  // namespace satyrr::robot_io::fakes

// Use at the top of a test body.
#define SATYRR_OPEN_BUS_OR_SKIP(var, ...)                                                \
  auto var = ::satyrr::robot_io::fakes::open_test_bus(__VA_ARGS__);                      \
  if (!var) {                                                                            \
    if (std::getenv("SATYRR_REQUIRE_SOCKETCAN") != nullptr) return;                      \
    GTEST_SKIP() << "no SocketCAN / vcan0 on this kernel (run through the UML wrapper)"; \
  }
