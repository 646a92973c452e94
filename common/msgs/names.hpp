#pragma once
// The one spelling of each enumerator of the messages, as logs, files (events.jsonl,
// contacts.csv) and command lines write it. Boat kinds are named in common/vehicle/vessel_kind.hpp.

#include <optional>
#include <string_view>

#include "common/msgs/messages.hpp"

namespace vfleet::msgs {

std::string_view ModeName(BoatMode mode) noexcept;          // "idle", "auto", "stopped", "home", "aborted"
std::string_view CommandName(FleetCommandKind kind) noexcept;  // "stop", "resume", "home", "abort", "operator"
std::optional<FleetCommandKind> ParseCommand(std::string_view name) noexcept;
std::string_view EventName(EventKind kind) noexcept;        // "collision", "phase_change", ...
std::string_view SourceName(ContactSource source) noexcept;  // "scripted", "ais", "fleet"

// A vehicle or contact id as the wire keys it: 1 to kMaxIdLength letters, digits, '_' or '-'.
bool ValidId(std::string_view id) noexcept;

// The services that write under their own name, each in the DDS partition of that name (events:
// topics.hpp, EventTopicOf): "shore", "physics", "ais", "launch", "observer".
bool ServiceName(std::string_view id) noexcept;
// A boat's id: a ValidId that is no service's name, so that boat-ID's partition is never a
// service's. kBoatIdRule says so in words, for error messages.
bool ValidBoatId(std::string_view id) noexcept;
inline constexpr std::string_view kBoatIdRule =
    "1 to 11 letters, digits, '_' or '-', and none of shore, physics, ais, launch, observer";

}  // namespace vfleet::msgs
