// ParseDecimal: the one reading of a number that every vfleet input uses.
#include <catch2/catch.hpp>

#include <string>

#include "common/core/decimal.hpp"

namespace vfleet {
namespace {

TEST_CASE("decimals as people write them are numbers, exactly as strtod reads them", "[core]") {
  for (const char* text : {"0", "-0", "+7", "3.", ".5", "-.5", "1e3", "1E-3", "2.5e+10", "0.000e7", "1e308", "4.9e-324"}) {
    INFO(text);
    const auto v = ParseDecimal(text);
    REQUIRE(v);
    CHECK(*v == std::strtod(text, nullptr));
  }
}

TEST_CASE("hex, C's inf and nan, spaces, trailing text and what a double cannot hold are not", "[core]") {
  for (const char* text : {"", "-", ".", "e5", "1e", "1e+", "0x10", "0x1p3", "inf", "nan", "infinity", " 1", "1 ",
                           "1,5", "1.2.3", "1e5x", "--1", "1_000"}) {
    INFO(text);
    CHECK_FALSE(ParseDecimal(text));
  }
  std::string why;
  CHECK_FALSE(ParseDecimal("1e400", &why));
  CHECK(why == "too large for a double");
  CHECK_FALSE(ParseDecimal("-1e-400", &why));
  CHECK(why == "too small for a double (it would be 0)");
  CHECK_FALSE(ParseDecimal(std::string("1\0junk", 6)));  // a NUL is no end of the number
}

}  // namespace
}  // namespace vfleet
