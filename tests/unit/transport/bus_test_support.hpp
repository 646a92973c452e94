#pragma once
// What the bus tests of both backends share: a bus on this test process's domain, and waiting on
// it for a condition with a deadline (never a fixed sleep).

#include <catch2/catch.hpp>

#include <chrono>
#include <memory>
#include <string>

#include "common/transport/bus.hpp"
#include "tests/support/peer_process.hpp"

namespace vfleet::transport::test {

using Clock = std::chrono::steady_clock;

inline constexpr auto kPatience = std::chrono::seconds(15);

inline std::unique_ptr<Bus> MakeBus(const std::string& name) {
  BusOptions options;
  options.domain_id = TestDomainId();
  options.participant_name = name;
  auto bus = CreateBus(options);
  INFO((bus ? std::string() : ToString(bus.errors())));
  REQUIRE(bus.ok());
  return std::move(bus).value();
}

// Waits on the bus until `done()` or the deadline; true if done.
template <typename Done>
bool WaitUntil(Bus& bus, Done done, Clock::time_point deadline) {
  while (!done()) {
    if (Clock::now() >= deadline) return false;
    bus.Wait(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace vfleet::transport::test
