#include <catch2/catch.hpp>

#include "ais_test_support.hpp"
#include "common/ais/sixbit.hpp"

using namespace vfleet::ais;

TEST_CASE("De-armouring maps '0'-'W' to 0-39 and '`'-'w' to 40-63") {
  const struct {
    char c;
    std::uint32_t value;
  } cases[] = {{'0', 0}, {'1', 1}, {'9', 9}, {':', 10}, {'@', 16}, {'W', 39}, {'`', 40}, {'a', 41}, {'w', 63}};
  for (const auto& k : cases) {
    const auto bits = Bits::FromArmoured(std::string(1, k.c), 0);
    REQUIRE(bits);
    CHECK(bits->size() == 6);
    CHECK(bits->Unsigned(0, 6) == k.value);
  }
}

TEST_CASE("Characters outside the armour alphabet are rejected with their position") {
  for (const char* bad : {"X", "_", "x", " ", "1X", "\x80"}) {
    const auto bits = Bits::FromArmoured(bad, 0);
    REQUIRE_FALSE(bits);
    CHECK(bits.errors()[0].where == "payload");
  }
  const auto bits = Bits::FromArmoured("11X1", 0);
  REQUIRE_FALSE(bits);
  CHECK(bits.errors()[0].message.find("position 3") != std::string::npos);
}

TEST_CASE("Fill bits are removed from the end of the payload") {
  // 'w' = 111111; two fill bits leave 1111.
  const auto bits = Bits::FromArmoured("0w", 2);
  REQUIRE(bits);
  CHECK(bits->size() == 10);
  CHECK(bits->Unsigned(6, 4) == 0xF);
  CHECK(Bits::FromArmoured("w", 5)->size() == 1);
  CHECK_FALSE(Bits::FromArmoured("w", 6));
  CHECK_FALSE(Bits::FromArmoured("w", -1));
  CHECK_FALSE(Bits::FromArmoured("", 0));
}

TEST_CASE("Fields are read most significant bit first, signed ones in two's complement") {
  const Bits bits = test::ToBits("000001" "111111" "100000");
  CHECK(bits.Unsigned(0, 6) == 1);
  CHECK(bits.Unsigned(6, 6) == 63);
  CHECK(bits.Signed(6, 6) == -1);
  CHECK(bits.Signed(12, 6) == -32);
  CHECK(bits.Signed(0, 6) == 1);
  CHECK(bits.Unsigned(5, 2) == 3);  // straddles two characters
  CHECK(bits.Unsigned(0, 18) == 0x1FE0);
  CHECK(bits.Flag(5));
  CHECK_FALSE(bits.Flag(4));
}

TEST_CASE("Reads past the end are zero bits, never out of bounds") {
  const Bits bits = test::ToBits("111111");
  CHECK(bits.Unsigned(3, 6) == 0b111000);
  CHECK(bits.Unsigned(100, 32) == 0);
  CHECK(bits.Signed(100, 8) == 0);
  CHECK(bits.Unsigned(0, 40) == 0xFC000000U);  // width capped at 32
  CHECK(bits.Signed(0, 0) == 0);
}

TEST_CASE("Six-bit ASCII text and its clean-up") {
  const Bits bits = test::ToBits(test::BitWriter().Text("AB @ ", 6).bits());
  CHECK(bits.RawText(0, 6) == "AB @ @");
  CHECK(CleanText("EVER DIADEM@@@@@@@@@") == "EVER DIADEM");
  CHECK(CleanText("NEW YORK            ") == "NEW YORK");
  CHECK(CleanText("AB@CD") == "AB");
  CHECK(CleanText("  AB  ") == "  AB");
  CHECK(CleanText("@ABC") == "");
  CHECK(CleanText("") == "");
  // Every six-bit value maps to its character: 0 '@', 1 'A', 32 ' ', 48 '0', 63 '?'.
  const Bits all = test::ToBits(test::BitWriter().U(0, 6).U(1, 6).U(32, 6).U(48, 6).U(63, 6).bits());
  CHECK(all.RawText(0, 5) == "@A 0?");
}
