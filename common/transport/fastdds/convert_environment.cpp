#include "common/transport/fastdds/convert_environment.hpp"

#include "common/transport/wire_support/member_count.hpp"
#include "common/transport/fastdds/wire_bounds.hpp"

namespace vfleet::transport::fastdds {
namespace {

// The contract this file converts: the shape of the messages, and the IDL bounds and enumerators
// that must equal messages.hpp's.
VFLEET_ASSERT_MEMBERS(msgs::Wind, 3);
VFLEET_ASSERT_MEMBERS(msgs::SimClock, 5);
static_assert(static_cast<std::uint32_t>(msgs::ClockMode::kLockStep) == wire::CLOCK_LOCK_STEP);

void PutWind(const msgs::Wind& in, wire::Wind& out, const FieldPath& /*path*/, Errors& /*errors*/) {
  out.stamp_ns(in.stamp_ns);
  out.from_rad(in.from_rad);
  out.speed_mps(in.speed_mps);
}

void GetWind(const wire::Wind& in, msgs::Wind& out, const FieldPath& /*path*/, Errors& /*errors*/) {
  out.stamp_ns = in.stamp_ns();
  out.from_rad = in.from_rad();
  out.speed_mps = in.speed_mps();
}

void PutClock(const msgs::SimClock& in, wire::SimClock& out, const FieldPath& path, Errors& errors) {
  out.stamp_ns(in.stamp_ns);
  out.step(in.step);
  out.period_ns(in.period_ns);
  ConvertEnum(in.mode, msgs::ClockMode::kLockStep, out.mode(), path.Field("mode"), errors);
  out.finished(in.finished);
}

void GetClock(const wire::SimClock& in, msgs::SimClock& out, const FieldPath& path, Errors& errors) {
  out.stamp_ns = in.stamp_ns();
  out.step = in.step();
  out.period_ns = in.period_ns();
  ConvertEnum(in.mode(), wire::CLOCK_LOCK_STEP, out.mode, path.Field("mode"), errors);
  out.finished = in.finished();
}

}  // namespace

Result<wire::Wind> ToWire(const msgs::Wind& in) { return ConvertMessage<wire::Wind>(in, "Wind", PutWind); }
Result<msgs::Wind> FromWire(const wire::Wind& in) { return ConvertMessage<msgs::Wind>(in, "Wind", GetWind); }
Result<wire::SimClock> ToWire(const msgs::SimClock& in) {
  return ConvertMessage<wire::SimClock>(in, "SimClock", PutClock);
}
Result<msgs::SimClock> FromWire(const wire::SimClock& in) {
  return ConvertMessage<msgs::SimClock>(in, "SimClock", GetClock);
}

}  // namespace vfleet::transport::fastdds
