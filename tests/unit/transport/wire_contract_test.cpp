// A recording tells whether it was written by this wire contract: each of vfleet's MCAP schemas
// holds the whole idl/vfleet.idl, so another version's text is another contract.
#include <catch2/catch.hpp>

#include <string>

#include "common/transport/raw_bus.hpp"

namespace vfleet::transport {
namespace {

TEST_CASE("a schema of another version of the IDL is named, not this program's nor another encoding's",
          "[transport][record]") {
  const std::string ours = WireIdlText();
  REQUIRE(ours.find("struct VehicleState") != std::string::npos);
  CHECK(OtherWireContract("vfleet::wire::FleetState", "omgidl", ours).empty());
  // Not ours to judge: another tool's schema.
  CHECK(OtherWireContract("foxglove.Log", "jsonschema", "{}").empty());
  // One member fewer than this program's: an older recording.
  std::string older = ours;
  const auto at = older.find("  double intent_vy_mps;");
  REQUIRE(at != std::string::npos);
  older.erase(at, older.find('\n', at) - at + 1);
  const std::string why = OtherWireContract("vfleet::wire::FleetState", "omgidl", older);
  CHECK_THAT(why, Catch::Contains("'vfleet::wire::FleetState'"));
  CHECK_THAT(why, Catch::Contains("another vfleet version"));
}

}  // namespace
}  // namespace vfleet::transport
