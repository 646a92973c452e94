// libFuzzer target: arbitrary text as each of the YAML files a user hands vfleet: a scenario
// (common/scenario), a mission file (common/mission/mission_yaml.hpp) and a field tree
// (common/field/yaml_codec.hpp). Besides the sanitizers' checks (and an exception escaping, which
// aborts), it traps where a parser accepts what the one set of checks refuses: a scenario's or
// mission file's mission that ValidateMission or CompileMission rejects, a tree that does not
// compile, a compiled tree whose vector is not finite at an ordinary point.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "common/field/field.hpp"
#include "common/field/yaml_codec.hpp"
#include "common/mission/mission_yaml.hpp"
#include "common/mission/validate_mission.hpp"
#include "common/scenario/scenario.hpp"

namespace {

using namespace vfleet;

void Require(bool condition) {
  if (!condition) __builtin_trap();
}

void RequireValid(const mission::MissionSpec& m) {
  Require(mission::ValidateMission(m).empty());
  Require(mission::CompileMission(m).ok());
}

std::string& ScratchPath() {
  static std::string path;
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // The scenario and mission readers take a path: each input goes to one scratch file, in a
  // folder of its own (a scenario names mission files relative to its own folder).
  char dir[] = "/tmp/vfleet-fuzz-yaml-XXXXXX";
  if (mkdtemp(dir) == nullptr) std::abort();
  ScratchPath() = std::string(dir) + "/input.yaml";
  std::atexit([] {
    std::remove(ScratchPath().c_str());
    rmdir(ScratchPath().substr(0, ScratchPath().rfind('/')).c_str());
  });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::FILE* f = std::fopen(ScratchPath().c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);

  if (auto s = scenario::LoadScenario(ScratchPath())) {
    for (const auto& b : s->boats) {
      if (b.mission) RequireValid(*b.mission);
    }
  } else {
    Require(!s.errors().empty());
  }
  if (auto m = mission::ParseMissionFile(ScratchPath())) RequireValid(*m);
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
