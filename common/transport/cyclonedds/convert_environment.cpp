#include "common/transport/cyclonedds/convert_environment.hpp"

#include "common/transport/cyclonedds/wire_bounds.hpp"
#include "common/transport/wire_support/member_count.hpp"

namespace vfleet::transport::cyclonedds {
namespace {

// The contract this file converts: the shape of the messages, and the IDL bounds and enumerators
// that must equal messages.hpp's.
VFLEET_ASSERT_MEMBERS(msgs::Wind, 3);
VFLEET_ASSERT_MEMBERS(msgs::SimClock, 5);
static_assert(static_cast<std::uint32_t>(msgs::ClockMode::kLockStep) == vfleet_wire_CLOCK_LOCK_STEP);

void PutWind(const msgs::Wind& in, vfleet_wire_Wind& out, WireArena& /*arena*/, const FieldPath& /*path*/,
             Errors& /*errors*/) {
  out.stamp_ns = in.stamp_ns;
  out.from_rad = in.from_rad;
  out.speed_mps = in.speed_mps;
}

void GetWind(const vfleet_wire_Wind& in, msgs::Wind& out, const FieldPath& /*path*/, Errors& /*errors*/) {
  out.stamp_ns = in.stamp_ns;
  out.from_rad = in.from_rad;
  out.speed_mps = in.speed_mps;
}

void PutClock(const msgs::SimClock& in, vfleet_wire_SimClock& out, WireArena& /*arena*/, const FieldPath& path,
              Errors& errors) {
  out.stamp_ns = in.stamp_ns;
  out.step = in.step;
  out.period_ns = in.period_ns;
  ConvertEnum(in.mode, msgs::ClockMode::kLockStep, out.mode, path.Field("mode"), errors);
  out.finished = in.finished;
}

void GetClock(const vfleet_wire_SimClock& in, msgs::SimClock& out, const FieldPath& path, Errors& errors) {
  out.stamp_ns = in.stamp_ns;
  out.step = in.step;
  out.period_ns = in.period_ns;
  ConvertEnum(in.mode, vfleet_wire_CLOCK_LOCK_STEP, out.mode, path.Field("mode"), errors);
  out.finished = in.finished;
}

}  // namespace

Errors ToWire(const msgs::Wind& in, vfleet_wire_Wind& out, WireArena& arena) {
  return PutMessage(in, "Wind", out, arena, PutWind);
}
Result<msgs::Wind> FromWire(const vfleet_wire_Wind& in) { return ConvertMessage<msgs::Wind>(in, "Wind", GetWind); }
Errors ToWire(const msgs::SimClock& in, vfleet_wire_SimClock& out, WireArena& arena) {
  return PutMessage(in, "SimClock", out, arena, PutClock);
}
Result<msgs::SimClock> FromWire(const vfleet_wire_SimClock& in) {
  return ConvertMessage<msgs::SimClock>(in, "SimClock", GetClock);
}

}  // namespace vfleet::transport::cyclonedds
