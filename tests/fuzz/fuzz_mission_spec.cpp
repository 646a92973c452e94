// libFuzzer target: an arbitrary mission as a boat may receive one from the wire, built from the
// input (phases, field trees of any node kinds, parameters and child indices, transitions,
// bindings, failsafes, a resume point), then through the one set of checks and, where they accept
// it, the controller for a few ticks in a fuzzed situation. Besides the sanitizers' checks it
// traps where the controller accepts a mission ValidateMission refuses, or a tree it runs gives a
// vector that is not finite at an ordinary point.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "common/field/kinds.hpp"
#include "common/mission/controller.hpp"
#include "common/mission/validate_mission.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

using namespace vfleet;
using namespace vfleet::mission;

using fuzz::Require;

// Mostly ordinary numbers, sometimes the edges a forged sample may carry.
double Number(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange<int>(0, 9)) {
    case 0: return std::numeric_limits<double>::quiet_NaN();
    case 1: return std::numeric_limits<double>::infinity();
    case 2: return -1e300;
    case 3: return 0.0;
    default: return in.ConsumeFloatingPointInRange<double>(-500.0, 500.0);
  }
}

// Names from a small set, so that transitions, bindings and failsafes name real phases and
// contacts often enough.
std::string Name(FuzzedDataProvider& in) {
  static const char* const kNames[] = {"a", "b", "c", "", "resume", "x-1", "a"};
  if (in.ConsumeBool()) return kNames[in.ConsumeIntegralInRange<std::size_t>(0, 6)];
  return in.ConsumeRandomLengthString(40);
}

field::FieldSpec Tree(FuzzedDataProvider& in) {
  field::FieldSpec spec;
  const std::size_t nodes = in.ConsumeIntegralInRange<std::size_t>(0, 12);
  for (std::size_t i = 0; i < nodes; ++i) {
    field::SpecNode node;
    auto params = field::NodeParamsForIndex(in.ConsumeIntegralInRange<std::size_t>(0, field::kKindCount - 1));
    node.params = *params;
    field::SetParam(node.params, 0, Number(in));
    field::SetParam(node.params, 1, Number(in));
    const std::size_t children = in.ConsumeIntegralInRange<std::size_t>(0, 3);
    for (std::size_t c = 0; c < children; ++c) node.children.push_back(in.ConsumeIntegralInRange<std::uint32_t>(0, 14));
    spec.nodes.push_back(std::move(node));
  }
  return spec;
}

MissionSpec Mission(FuzzedDataProvider& in) {
  MissionSpec m;
  m.name = Name(in);
  const std::size_t phases = in.ConsumeIntegralInRange<std::size_t>(0, 4);
  for (std::size_t p = 0; p < phases; ++p) {
    PhaseSpec phase;
    phase.name = Name(in);
    phase.field = Tree(in);
    phase.stop_motor = in.ConsumeBool();
    const std::size_t transitions = in.ConsumeIntegralInRange<std::size_t>(0, 3);
    for (std::size_t t = 0; t < transitions; ++t) {
      Transition tr;
      tr.condition = static_cast<ConditionKind>(in.ConsumeIntegralInRange<int>(0, static_cast<int>(kLastConditionKind) + 1));
      tr.x = Number(in);
      tr.y = Number(in);
      tr.radius_m = Number(in);
      tr.distance_m = Number(in);
      tr.seconds = Number(in);
      const std::size_t vertices = in.ConsumeIntegralInRange<std::size_t>(0, 5);
      for (std::size_t v = 0; v < vertices; ++v) tr.polygon.push_back({Number(in), Number(in)});
      tr.contact_id = Name(in);
      tr.command = Name(in);
      tr.target_phase = Name(in);
      tr.stop_motor = in.ConsumeBool();
      phase.transitions.push_back(std::move(tr));
    }
    const std::size_t bindings = in.ConsumeIntegralInRange<std::size_t>(0, 2);
    for (std::size_t b = 0; b < bindings; ++b) {
      Binding binding;
      binding.name = Name(in);
      binding.kind = static_cast<BindingKind>(in.ConsumeIntegralInRange<int>(0, static_cast<int>(kLastBindingKind) + 1));
      binding.contact_id = Name(in);
      binding.offset_deg = Number(in);
      binding.node = in.ConsumeIntegralInRange<std::uint16_t>(0, 14);
      binding.param = in.ConsumeIntegralInRange<std::uint8_t>(0, 2);
      phase.bindings.push_back(std::move(binding));
    }
    m.phases.push_back(std::move(phase));
  }
  const std::size_t failsafes = in.ConsumeIntegralInRange<std::size_t>(0, 3);
  for (std::size_t f = 0; f < failsafes; ++f) {
    Failsafe fs;
    fs.trigger = static_cast<FailsafeTrigger>(in.ConsumeIntegralInRange<int>(0, static_cast<int>(kLastFailsafeTrigger) + 1));
    fs.after_s = Number(in);
    fs.action = static_cast<FailsafeAction>(in.ConsumeIntegralInRange<int>(0, static_cast<int>(kLastFailsafeAction) + 1));
    fs.phase = Name(in);
    fs.resume = in.ConsumeBool();
    m.failsafes.push_back(std::move(fs));
  }
  return m;
}

Situation SituationAt(FuzzedDataProvider& in, double t_s) {
  Situation s;
  s.t_s = t_s;
  s.position = {in.ConsumeFloatingPointInRange<double>(-1e4, 1e4), in.ConsumeFloatingPointInRange<double>(-1e4, 1e4)};
  s.velocity = {in.ConsumeFloatingPointInRange<double>(-10, 10), in.ConsumeFloatingPointInRange<double>(-10, 10)};
  const std::size_t contacts = in.ConsumeIntegralInRange<std::size_t>(0, 3);
  for (std::size_t c = 0; c < contacts; ++c) {
    ContactView v;
    v.id = Name(in);
    v.position = {in.ConsumeFloatingPointInRange<double>(-1e4, 1e4), in.ConsumeFloatingPointInRange<double>(-1e4, 1e4)};
    v.course_rad = in.ConsumeFloatingPointInRange<double>(-10, 10);
    v.speed_mps = in.ConsumeFloatingPointInRange<double>(0, 20);
    v.has_intent = in.ConsumeBool();
    v.intent = {in.ConsumeFloatingPointInRange<double>(-10, 10), in.ConsumeFloatingPointInRange<double>(-10, 10)};
    s.contacts.push_back(std::move(v));
  }
  if (in.ConsumeBool()) s.operator_commands.push_back(Name(in));
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  MissionSpec mission = Mission(in);
  ResumePoint resume;
  resume.valid = in.ConsumeBool();
  resume.phase_index = in.ConsumeIntegralInRange<std::uint32_t>(0, 5);
  resume.phase_since_ns = in.ConsumeIntegral<std::uint64_t>();
  const std::size_t bound = in.ConsumeIntegralInRange<std::size_t>(0, 3);
  for (std::size_t b = 0; b < bound; ++b) resume.bound.push_back(Number(in));
  resume.motor_stopped = in.ConsumeBool();

  const bool valid = ValidateMission(mission).empty();
  auto created = MissionController::Create(mission, resume);
  Require(!created.ok() || valid);
  if (!created.ok()) {
    Require(!created.errors().empty());
    return 0;
  }
  MissionController controller = std::move(created).value();
  for (int tick = 0; tick < 8 && in.remaining_bytes() > 0; ++tick) {
    const Situation s = SituationAt(in, tick * 0.1);
    Decision d = in.ConsumeBool() ? controller.Step(s) : Decision{};
    if (in.ConsumeIntegralInRange<int>(0, 7) == 0) {
      if (controller.in_failsafe_phase()) controller.LeaveFailsafePhase(in.ConsumeBool(), d);
      else controller.EnterFailsafePhase(Name(in), s, d);
    }
    if (d.field != nullptr) {
      const field::Vec2 v = d.field->Evaluate({s.position.x() + 0.37, s.position.y() - 0.21});
      Require(std::isfinite(v.x()) && std::isfinite(v.y()));
    }
    Require(controller.phase_index() < controller.mission().phases.size());
  }
  return 0;
}
