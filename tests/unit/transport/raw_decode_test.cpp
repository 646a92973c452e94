// What a recording's reader makes of bytes that are not what a writer sent: every message type's
// real wire bytes (written by this backend's typed writer, taken by its raw reader), cut short at
// many lengths and with single bytes changed. DecodeCdr must refuse them with a message or decode
// them, never crash; a cut that drops more than the last member's padding must be refused.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "common/transport/raw_bus.hpp"
#include "common/transport/topics.hpp"
#include "tests/support/sample_messages.hpp"
#include "tests/unit/transport/bus_test_support.hpp"

namespace vfleet::transport::test {
namespace {

template <typename T>
T SampleFor();
template <> msgs::VehicleState SampleFor() { return SampleVehicleState(); }
template <> msgs::FleetState SampleFor() { return SampleFleetState(5); }
template <> msgs::ActuatorCommand SampleFor() { return SampleActuatorCommand(); }
template <> msgs::SimClock SampleFor() { return SampleSimClock(); }
template <> msgs::Wind SampleFor() { return SampleWind(); }
template <> msgs::ContactList SampleFor() { return SampleContactList(); }
template <> msgs::Mission SampleFor() { return SampleMission(); }
template <> msgs::BoatStatus SampleFor() { return SampleBoatStatus(); }
template <> msgs::FleetCommand SampleFor() { return SampleFleetCommand(); }
template <> msgs::Heartbeat SampleFor() { return SampleHeartbeat(); }
template <> msgs::Event SampleFor() { return SampleEvent(); }

// The positions to cut or change: all of a small sample, about 600 spread over a large one (the
// mission is about 100 kB) with its first and last 64 bytes in full.
std::vector<std::size_t> Positions(std::size_t size) {
  std::vector<std::size_t> at;
  for (std::size_t i = 0; i < size; ++i) {
    if (size <= 2048 || i < 64 || i + 64 >= size || i % (size / 512) == 0) at.push_back(i);
  }
  return at;
}

template <typename T>
void Sweep(Bus& bus, RawBus& raw, const Topic<T>& topic) {
  // The default partition on both sides: the sweep is about the bytes, not where they travel.
  const Topic<T> plain{topic.name, topic.qos};
  auto writer = bus.CreateWriter(plain);
  auto reader = raw.CreateRawReader(plain);
  REQUIRE(WaitUntil(
      bus, [&] { return writer->matched_readers() > 0 && reader->matched_writers() > 0; }, Clock::now() + kPatience));
  const T sample = SampleFor<T>();
  REQUIRE(writer->Write(sample).ok());
  std::vector<RawSample> got;
  REQUIRE(WaitUntil(
      bus,
      [&] {
        for (auto& s : reader->Take()) got.push_back(std::move(s));
        return !got.empty();
      },
      Clock::now() + kPatience));
  const std::vector<std::uint8_t> bytes = got.front().cdr;
  INFO(std::string(topic.name) << ", " << bytes.size() << " bytes");
  auto whole = DecodeCdr<T>(bytes);
  REQUIRE(whole.ok());
  CHECK(Same(*whole, sample));

  std::size_t refused_cuts = 0, decoded_changes = 0, refused_changes = 0;
  for (const std::size_t n : Positions(bytes.size())) {
    const std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
    auto decoded = DecodeCdr<T>(cut);
    if (n + 8 <= bytes.size()) {
      INFO("cut to " << n << " bytes");
      CHECK_FALSE(decoded.ok());
    }
    if (!decoded.ok()) {
      ++refused_cuts;
      CHECK_FALSE(ToString(decoded.errors()).empty());
    }
    for (const std::uint8_t value : {std::uint8_t{0x00}, std::uint8_t{0xff}, std::uint8_t{0x7f}}) {
      std::vector<std::uint8_t> changed = bytes;
      if (changed[n] == value) continue;
      changed[n] = value;
      auto r = DecodeCdr<T>(changed);
      if (r.ok()) {
        ++decoded_changes;
      } else {
        ++refused_changes;
        CHECK_FALSE(ToString(r.errors()).empty());
      }
    }
  }
  // Both outcomes occur: a changed number decodes, a changed length or enum does not.
  CHECK(refused_cuts > 0);
  CHECK(refused_changes > 0);
  UNSCOPED_INFO(topic.name << ": " << refused_cuts << " cuts refused, " << decoded_changes << " changes decoded, "
                           << refused_changes << " refused");
}

TEST_CASE("recorded bytes cut short or changed are refused with a message or decoded, never a crash",
          "[transport][raw][integration]") {
  auto bus = MakeBus("raw-sweep");
  BusOptions options;
  options.domain_id = TestDomainId();
  options.participant_name = "raw-sweep-reader";
  auto raw = CreateRawBus(options);
  INFO((raw ? std::string() : ToString(raw.errors())));
  REQUIRE(raw.ok());
  ForEachTopic([&](const auto& topic) { Sweep(*bus, **raw, topic); });
}

}  // namespace
}  // namespace vfleet::transport::test
