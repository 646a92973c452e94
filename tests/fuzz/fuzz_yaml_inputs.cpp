// libFuzzer target: arbitrary text as each of the YAML files a user hands vfleet: a scenario
// (common/scenario), a mission file (common/mission/mission_yaml.hpp) and a field tree
// (common/field/yaml_codec.hpp). Besides the sanitizers' checks (and an exception escaping, which
// aborts), it traps where a parser accepts what the one set of checks refuses: a scenario's or
// mission file's mission that ValidateMission or CompileMission rejects, a tree that does not
// compile, a compiled tree whose vector is not finite at an ordinary point.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "common/field/field.hpp"
#include "common/field/yaml_codec.hpp"
#include "common/mission/mission_yaml.hpp"
#include "common/mission/validate_mission.hpp"
#include "common/scenario/scenario.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

using namespace vfleet;

using fuzz::Require;

void RequireValid(const mission::MissionSpec& m) {
  Require(mission::ValidateMission(m).empty());
  Require(mission::CompileMission(m).ok());
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // The scenario and mission readers take a path: each input goes to one scratch file.
  fuzz::ScratchFile::Create("input.yaml");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string& path = fuzz::ScratchFile::Write(data, size);

  if (auto s = scenario::LoadScenario(path)) {
    for (const auto& b : s->boats) {
      if (b.mission) RequireValid(*b.mission);
    }
  } else {
    Require(!s.errors().empty());
  }
  if (auto m = mission::ParseMissionFile(path)) RequireValid(*m);
  if (auto spec = field::ParseFieldYaml(text)) {
    auto compiled = field::Compile(*spec);
    Require(compiled.ok());
    for (const field::Vec2 p : {field::Vec2(0.37, -0.21), field::Vec2(41.3, 17.9)}) {
      const field::Vec2 v = compiled->Evaluate(p);
      Require(std::isfinite(v.x()) && std::isfinite(v.y()));
    }
  }
  return 0;
}
