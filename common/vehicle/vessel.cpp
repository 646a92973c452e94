#include "common/vehicle/vessel.hpp"

#include "common/core/angles.hpp"
#include "common/vehicle/vessel_kinds.hpp"

namespace vfleet::vehicle {

std::string_view KindName(VesselKind kind) noexcept {
  switch (kind) {
    case VesselKind::kSailboat: return "sailboat";
    case VesselKind::kMotorboat: return "motorboat";
  }
  return "?";
}

std::optional<VesselKind> ParseVesselKind(std::string_view name) noexcept {
  if (name == "sailboat") return VesselKind::kSailboat;
  if (name == "motorboat") return VesselKind::kMotorboat;
  return std::nullopt;
}

double DefaultLengthM(VesselKind kind) noexcept { return kind == VesselKind::kSailboat ? 3.0 : 2.0; }

Actuation UnattendedActuation() noexcept {
  Actuation a;
  a.motor_on = false;
  a.sheet_rad = kPi / 2;
  return a;
}

BoatSetup DefaultBoatSetup(VesselKind kind) {
  if (kind == VesselKind::kMotorboat) return MotorboatSetup{};
  return SailboatSetup{};
}

VesselKind KindOf(const BoatSetup& setup) noexcept {
  return std::holds_alternative<SailboatSetup>(setup) ? VesselKind::kSailboat : VesselKind::kMotorboat;
}

std::unique_ptr<Hull> MakeHull(const BoatSetup& setup, const HullState& start, const Environment& environment,
                               double start_time_s) {
  if (const auto* sail = std::get_if<SailboatSetup>(&setup)) return MakeSailboatHull(*sail, start, environment, start_time_s);
  return MakeMotorboatHull(std::get<MotorboatSetup>(setup), start, environment, start_time_s);
}

std::unique_ptr<Helm> MakeHelm(const BoatSetup& setup) {
  if (const auto* sail = std::get_if<SailboatSetup>(&setup)) return MakeSailboatHelm(*sail);
  return MakeMotorboatHelm(std::get<MotorboatSetup>(setup));
}

}  // namespace vfleet::vehicle
