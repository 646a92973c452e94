// Controller parameters by name (vfleet-boat --controller): each name sets its own field, in the
// unit of its name; unknown names, the other kind's names and values out of range are refused.
#include <catch2/catch.hpp>

#include "common/core/angles.hpp"
#include "common/vehicle/controller_tuning.hpp"

namespace vfleet::vehicle {
namespace {

TEST_CASE("a motorboat's parameters are set by name, and only those", "[tuning]") {
  BoatSetup setup = DefaultBoatSetup(VesselKind::kMotorboat);
  REQUIRE(SetControllerParameter(setup, "heading_gain", 2.5).ok());
  REQUIRE(SetControllerParameter(setup, "cruise_speed_mps", 0.8).ok());
  const auto& c = std::get<MotorboatSetup>(setup).controller;
  CHECK(c.heading_gain == 2.5);
  CHECK(c.cruise_speed_mps == 0.8);
  CHECK(c.yaw_rate_gain == MotorboatControllerParams{}.yaw_rate_gain);
  auto other_kind = SetControllerParameter(setup, "rudder_max_deg", 30);
  REQUIRE_FALSE(other_kind.ok());
  CHECK(ToString(other_kind.errors()).find("no such motorboat controller parameter") != std::string::npos);
  CHECK(ToString(other_kind.errors()).find("heading_gain") != std::string::npos);  // lists the known ones
}

TEST_CASE("a sailboat's angles are given in degrees", "[tuning]") {
  BoatSetup setup = DefaultBoatSetup(VesselKind::kSailboat);
  REQUIRE(SetControllerParameter(setup, "rudder_max_deg", 30).ok());
  REQUIRE(SetControllerParameter(setup, "min_leg_s", 0).ok());
  const auto& c = std::get<SailboatSetup>(setup).controller;
  CHECK(c.rudder_max_rad == Approx(DegToRad(30)));
  CHECK(c.min_leg_s == 0);
}

TEST_CASE("values out of range or not finite are refused, naming the range", "[tuning]") {
  BoatSetup setup = DefaultBoatSetup(VesselKind::kSailboat);
  auto r = SetControllerParameter(setup, "rudder_max_deg", 120);
  REQUIRE_FALSE(r.ok());
  CHECK(ToString(r.errors()).find("between") != std::string::npos);
  CHECK_FALSE(SetControllerParameter(setup, "min_leg_s", std::nan("")).ok());
  CHECK(std::get<SailboatSetup>(setup).controller.rudder_max_rad == SailboatControllerParams{}.rudder_max_rad);
}

}  // namespace
}  // namespace vfleet::vehicle
