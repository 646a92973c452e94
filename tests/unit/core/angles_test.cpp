#include <catch2/catch.hpp>

#include "common/core/angles.hpp"
#include "common/core/local_frame.hpp"
#include "common/core/result.hpp"

namespace vfleet {
namespace {

TEST_CASE("WrapPi maps into (-pi, pi), pi included", "[core][angles]") {
  CHECK(WrapPi(kPi) == Approx(kPi));
  CHECK(WrapPi(-kPi) == Approx(kPi));
  CHECK(WrapPi(3 * kPi / 2) == Approx(-kPi / 2));
  CHECK(WrapPi(-7 * kPi / 2) == Approx(kPi / 2));
  CHECK(WrapPi(0.25) == 0.25);
}

TEST_CASE("compass degrees convert to math radians and back", "[core][angles]") {
  CHECK(CompassDegToMathRad(0) == Approx(kPi / 2));     // north
  CHECK(CompassDegToMathRad(90) == Approx(0).margin(1e-15));  // east
  CHECK(CompassDegToMathRad(180) == Approx(-kPi / 2));  // south
  CHECK(MathRadToCompassDeg(kPi) == Approx(270));       // west
  for (double c : {1.0, 45.0, 181.0, 359.0}) CHECK(MathRadToCompassDeg(CompassDegToMathRad(c)) == Approx(c));
}

TEST_CASE("the local frame is east-north metres about its origin", "[core][frame]") {
  const LocalFrame frame({48.38, -4.49});  // Brest
  CHECK(frame.ToLocal({48.38, -4.49}).norm() < 1e-9);
  const Eigen::Vector2d north = frame.ToLocal({48.38 + 1.0 / 60, -4.49});  // one minute of latitude
  CHECK(north.x() == Approx(0).margin(1e-6));
  CHECK(north.y() == Approx(1853).margin(2));  // about a nautical mile
  CHECK(frame.ToLocal({48.38, -4.48}).x() > 0);  // east is +x
  const GeoPoint back = frame.ToGeo({123.0, -456.0});
  CHECK((frame.ToLocal(back) - Eigen::Vector2d(123, -456)).norm() < 1e-6);
  // Far out the surface drops centimetres below the tangent plane; the inverse still holds.
  const GeoPoint far = frame.ToGeo({9000.0, -7000.0});
  CHECK((frame.ToLocal(far) - Eigen::Vector2d(9000, -7000)).norm() < 1e-6);
}

TEST_CASE("Result holds a value or errors, and refuses an error-less failure", "[core][result]") {
  Result<int> ok(3);
  CHECK(ok.ok());
  CHECK(*ok == 3);
  Result<int> bad(Error{"a.b", "broken"});
  CHECK_FALSE(bad.ok());
  CHECK(bad.errors().front().ToString() == "a.b: broken");
  CHECK_THROWS(bad.value());
  CHECK_THROWS(Result<int>(Errors{}));
}

}  // namespace
}  // namespace vfleet
