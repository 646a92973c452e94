#include "common/msgs/names.hpp"

#include <array>
#include <cctype>
#include <utility>

namespace vfleet::msgs {
namespace {

constexpr std::array<std::pair<FleetCommandKind, std::string_view>, 5> kCommands{{
    {FleetCommandKind::kStop, "stop"},
    {FleetCommandKind::kResume, "resume"},
    {FleetCommandKind::kReturnHome, "home"},
    {FleetCommandKind::kAbort, "abort"},
    {FleetCommandKind::kOperator, "operator"},
}};

}  // namespace

std::string_view ModeName(BoatMode mode) noexcept {
  switch (mode) {
    case BoatMode::kIdle: return "idle";
    case BoatMode::kAuto: return "auto";
    case BoatMode::kStopped: return "stopped";
    case BoatMode::kHome: return "home";
    case BoatMode::kAborted: return "aborted";
  }
  return "?";
}

std::string_view CommandName(FleetCommandKind kind) noexcept {
  for (const auto& [k, name] : kCommands) {
    if (k == kind) return name;
  }
  return "?";
}

std::optional<FleetCommandKind> ParseCommand(std::string_view name) noexcept {
  for (const auto& [k, n] : kCommands) {
    if (n == name) return k;
  }
  return std::nullopt;
}

std::string_view EventName(EventKind kind) noexcept {
  switch (kind) {
    case EventKind::kCollision: return "collision";
    case EventKind::kPhaseChange: return "phase_change";
    case EventKind::kMissionRejected: return "mission_rejected";
    case EventKind::kMissionAccepted: return "mission_accepted";
    case EventKind::kInfo: return "info";
    case EventKind::kProcessFault: return "process_fault";
    case EventKind::kProcessRestarted: return "process_restarted";
    case EventKind::kFailsafeEntered: return "failsafe_entered";
    case EventKind::kFailsafeExited: return "failsafe_exited";
    case EventKind::kWatchdog: return "watchdog";
    case EventKind::kDeadEnd: return "dead_end";
  }
  return "?";
}

std::string_view SourceName(ContactSource source) noexcept {
  switch (source) {
    case ContactSource::kScripted: return "scripted";
    case ContactSource::kAis: return "ais";
    case ContactSource::kFleet: return "fleet";
  }
  return "?";
}

bool ValidId(std::string_view id) noexcept {
  if (id.empty() || id.size() > kMaxIdLength) return false;
  for (char c : id) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  }
  return true;
}

bool ServiceName(std::string_view id) noexcept {
  for (std::string_view service : {"shore", "physics", "ais", "launch", "observer"}) {
    if (id == service) return true;
  }
  return false;
}

bool ValidBoatId(std::string_view id) noexcept { return ValidId(id) && !ServiceName(id); }

}  // namespace vfleet::msgs
