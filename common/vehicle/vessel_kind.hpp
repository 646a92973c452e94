#pragma once
// The boat kinds and their names: one enum for the wire, the files and the command lines.
// Everything else about a kind is behind vessel.hpp.

#include <cstdint>
#include <optional>
#include <string_view>

namespace vfleet::vehicle {

// The values are the wire's (VehicleState.kind): append, never renumber.
enum class VesselKind : std::uint8_t { kSailboat = 0, kMotorboat = 1 };
inline constexpr VesselKind kLastVesselKind = VesselKind::kMotorboat;

// "sailboat" / "motorboat": the one spelling of each kind, in files and on command lines.
std::string_view KindName(VesselKind kind) noexcept;
std::optional<VesselKind> ParseVesselKind(std::string_view name) noexcept;
inline constexpr std::string_view kVesselKindNames = "sailboat or motorboat";
// The hull length a scenario assumes when it gives none (m).
double DefaultLengthM(VesselKind kind) noexcept;

}  // namespace vfleet::vehicle
