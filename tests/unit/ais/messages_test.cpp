#include <catch2/catch.hpp>

#include <cmath>

#include "ais_test_support.hpp"
#include "decode_payload.hpp"
#include "common/ais/message.hpp"

using namespace vfleet::ais;
using Catch::Matchers::WithinAbs;

namespace {

Message Decode(const std::string& armoured, int fill = 0) { return test::DecodePayload(armoured, fill); }

vfleet::Result<Message> DecodeBits(const std::string& bits) { return DecodeMessage(test::ToBits(bits)); }

template <typename T>
T DecodeAs(const std::string& bits) {
  const auto m = DecodeBits(bits);
  if (!m) FAIL(vfleet::ToString(m.errors()));
  REQUIRE(std::holds_alternative<T>(*m));
  return std::get<T>(*m);
}

}  // namespace

// Published example values: gpsd's AIVDM documentation and regression data (test/sample.aivdm).

TEST_CASE("Type 1: gpsd's documentation example decodes to its published values") {
  const auto m = std::get<ClassAPositionReport>(Decode("15RTgt0PAso;90TKcjM8h6g208CQ"));
  CHECK(m.header.type == 1);
  CHECK(m.header.repeat == 0);
  CHECK(m.header.mmsi == 371798000);
  CHECK(m.nav_status == NavigationStatus::kUnderWayUsingEngine);
  CHECK(m.turn_kind == TurnKind::kFastPort);  // -127
  CHECK_FALSE(m.rate_of_turn_deg_per_min);
  REQUIRE(m.speed_knots);
  CHECK_THAT(*m.speed_knots, WithinAbs(12.3, 1e-9));
  CHECK(m.position_accurate);
  REQUIRE(m.position);
  CHECK_THAT(m.position->lat_deg, WithinAbs(48.381633, 5e-7));
  CHECK_THAT(m.position->lon_deg, WithinAbs(-123.395383, 5e-7));
  CHECK_THAT(*m.course_compass_deg, WithinAbs(224.0, 1e-9));
  CHECK(*m.heading_compass_deg == 215);
  CHECK(m.utc_second == std::optional<std::uint8_t>(33));
  CHECK(m.radio == 34017);
}

TEST_CASE("Type 3 with a measured rate of turn keeps its sign") {
  // gpsd regression line "3819A5iu@00Oku:HqMljb9NJ0>`<": turn indicator -11, course 68.0.
  const auto m = std::get<ClassAPositionReport>(Decode("3819A5iu@00Oku:HqMljb9NJ0>`<"));
  CHECK(m.header.type == 3);
  CHECK(m.header.mmsi == 538071319);
  CHECK(m.nav_status == NavigationStatus::kAtAnchor);
  CHECK(m.raw.turn == -11);
  CHECK(m.turn_kind == TurnKind::kRate);
  REQUIRE(m.rate_of_turn_deg_per_min);
  CHECK_THAT(*m.rate_of_turn_deg_per_min, WithinAbs(-(11 / 4.733) * (11 / 4.733), 1e-12));
  CHECK(*m.heading_compass_deg == 303);
}

TEST_CASE("Types 1-3: every 'not available' code becomes unknown") {
  const auto m = DecodeAs<ClassAPositionReport>(test::Type1Bits({}));
  CHECK(m.turn_kind == TurnKind::kNotAvailable);
  CHECK_FALSE(m.rate_of_turn_deg_per_min);
  CHECK_FALSE(m.speed_knots);
  CHECK_FALSE(m.position);
  CHECK_FALSE(m.course_compass_deg);
  CHECK_FALSE(m.heading_compass_deg);
  CHECK_FALSE(m.utc_second);
  CHECK(m.nav_status == NavigationStatus::kNotDefined);
  // The wire values stay available for lossless output.
  CHECK(m.raw.lat == 91 * 600000);
  CHECK(m.raw.lon == 181 * 600000);
  CHECK(m.raw.heading == 511);
}

TEST_CASE("Types 1-3: out-of-range values are unknown too, edge values are kept") {
  test::Type1Fields f;
  f.lat = 100 * 600000;  // not the 91 code, but impossible
  f.lon = 90 * 600000;
  f.course = 3601;
  f.heading = 360;
  f.second = 61;
  CHECK_FALSE(DecodeAs<ClassAPositionReport>(test::Type1Bits(f)).position);
  CHECK_FALSE(DecodeAs<ClassAPositionReport>(test::Type1Bits(f)).course_compass_deg);
  CHECK_FALSE(DecodeAs<ClassAPositionReport>(test::Type1Bits(f)).heading_compass_deg);
  CHECK_FALSE(DecodeAs<ClassAPositionReport>(test::Type1Bits(f)).utc_second);

  f.lat = -90 * 600000;
  f.lon = 180 * 600000;
  f.course = 3599;
  f.heading = 359;
  f.second = 59;
  f.speed = 1022;
  const auto edge = DecodeAs<ClassAPositionReport>(test::Type1Bits(f));
  REQUIRE(edge.position);
  CHECK(edge.position->lat_deg == -90.0);
  CHECK(edge.position->lon_deg == 180.0);
  CHECK_THAT(*edge.course_compass_deg, WithinAbs(359.9, 1e-9));
  CHECK(*edge.heading_compass_deg == 359);
  CHECK(*edge.utc_second == 59);
  CHECK_THAT(*edge.speed_knots, WithinAbs(102.2, 1e-9));  // "102.2 knots or more"
}

TEST_CASE("Types 1-3: negative coordinates and the rate-of-turn formula") {
  test::Type1Fields f;
  f.lat = -(33 * 600000 + 123456);  // 33 deg 12.3456 min S
  f.lon = -(70 * 600000 + 1);
  f.turn = 50;
  f.type = 2;
  const auto m = DecodeAs<ClassAPositionReport>(test::Type1Bits(f));
  CHECK(m.header.type == 2);
  CHECK_THAT(m.position->lat_deg, WithinAbs(-(33 + 12.3456 / 60), 1e-12));
  CHECK_THAT(m.position->lon_deg, WithinAbs(-(70 + 1 / 600000.0), 1e-12));
  // ROT_AIS = 4.733 sqrt(ROT): 50 -> 111.6 deg/min to starboard.
  CHECK_THAT(*m.rate_of_turn_deg_per_min, WithinAbs(111.60, 0.01));
  f.turn = 127;
  CHECK(DecodeAs<ClassAPositionReport>(test::Type1Bits(f)).turn_kind == TurnKind::kFastStarboard);
  f.turn = 0;
  CHECK(*DecodeAs<ClassAPositionReport>(test::Type1Bits(f)).rate_of_turn_deg_per_min == 0.0);
}

TEST_CASE("Types 1-3: length limits") {
  const std::string full = test::Type1Bits({});
  CHECK(DecodeBits(full));
  // 163-167 bits: navigation complete, communication state cut; accepted as gpsd does.
  const auto cut = DecodeAs<ClassAPositionReport>(full.substr(0, 163));
  CHECK(cut.radio == 0);
  const auto short_one = DecodeBits(full.substr(0, 162));
  REQUIRE_FALSE(short_one);
  CHECK(short_one.errors()[0].where == "message type 1");
  CHECK(short_one.errors()[0].message.find("162 bits") != std::string::npos);
}

TEST_CASE("Type 5: gpsd's regression example decodes to its published values") {
  const auto m = std::get<StaticVoyageData>(
      Decode("55?MbV02;H;s<HtKR20EHE:0@T4@Dn2222222216L961O5Gf0NSQEp6ClRp888888888880", 2));
  CHECK(m.header.mmsi == 351759000);
  CHECK(m.imo == std::optional<std::uint32_t>(9134270));
  CHECK(m.ais_version == 0);
  CHECK(m.callsign == "3FOF8");
  CHECK(m.name == "EVER DIADEM");
  CHECK(m.ship_type == 70);
  REQUIRE(m.dimensions);
  CHECK(m.dimensions->to_bow_m == 225);
  CHECK(m.dimensions->to_stern_m == 70);
  CHECK(m.dimensions->to_port_m == 1);
  CHECK(m.dimensions->to_starboard_m == 31);
  CHECK(m.dimensions->length_m() == 295);
  CHECK(m.dimensions->beam_m() == 32);
  CHECK(m.epfd == 1);
  CHECK(m.eta.month == std::optional<std::uint8_t>(5));
  CHECK(m.eta.day == std::optional<std::uint8_t>(15));
  CHECK(m.eta.hour == std::optional<std::uint8_t>(14));
  CHECK(m.eta.minute == std::optional<std::uint8_t>(0));
  CHECK_THAT(*m.draught_m, WithinAbs(12.2, 1e-9));
  CHECK(m.destination == "NEW YORK");
  CHECK_FALSE(m.dte);
}

TEST_CASE("Type 5: unknowns, and the 420-bit variant without the DTE bit") {
  const auto none = DecodeAs<StaticVoyageData>(test::Type5Bits({}));
  CHECK_FALSE(none.imo);
  CHECK_FALSE(none.dimensions);
  CHECK_FALSE(none.draught_m);
  CHECK_FALSE(none.eta.month);
  CHECK_FALSE(none.eta.day);
  CHECK_FALSE(none.eta.hour);
  CHECK_FALSE(none.eta.minute);
  CHECK(none.name.empty());
  CHECK(none.dte);

  test::Type5Fields f;
  f.name = "A\"B\\C";  // six-bit ASCII has both; they must survive
  f.month = 13;        // impossible values are unknown, not clamped
  f.hour = 23;
  f.minute = 59;
  f.bow = 0;
  f.stern = 15;  // reference point at the bow: a zero is a real distance here
  const std::string bits = test::Type5Bits(f);
  const auto m = DecodeAs<StaticVoyageData>(bits.substr(0, 420));
  CHECK(m.name == "A\"B\\C");
  CHECK_FALSE(m.eta.month);
  CHECK(*m.eta.hour == 23);
  CHECK(*m.eta.minute == 59);
  REQUIRE(m.dimensions);
  CHECK(m.dimensions->to_bow_m == 0);
  CHECK(m.dimensions->to_stern_m == 15);
  CHECK_FALSE(m.dte);  // missing bit reads as 0
  CHECK_FALSE(DecodeBits(bits.substr(0, 419)));
}

TEST_CASE("Type 18: gpsd's regression example decodes to its published values") {
  const auto m = std::get<ClassBPositionReport>(Decode("B52K>;h00Fc>jpUlNV@ikwpUoP06"));
  CHECK(m.header.mmsi == 338087471);
  const auto& k = m.kinematics;
  CHECK_THAT(*k.speed_knots, WithinAbs(0.1, 1e-12));
  CHECK_FALSE(k.position_accurate);
  CHECK_THAT(k.position->lon_deg, WithinAbs(-74.072132, 5e-7));
  CHECK_THAT(k.position->lat_deg, WithinAbs(40.684540, 5e-7));
  CHECK_THAT(*k.course_compass_deg, WithinAbs(79.6, 1e-9));
  CHECK_FALSE(k.heading_compass_deg);  // 511
  CHECK(*k.utc_second == 49);
  CHECK(m.carrier_sense);
  CHECK_FALSE(m.has_display);
  CHECK(m.has_dsc);
  CHECK(m.whole_band);
  CHECK(m.accepts_message_22);
  CHECK(m.raim);
  CHECK(m.radio == 917510);
}

TEST_CASE("Type 18: unknown speed, independent encoding") {
  test::Type18Fields f;
  f.lat = 600000;
  f.lon = -600000;
  f.heading = 90;
  f.assigned = 1;
  const auto m = DecodeAs<ClassBPositionReport>(test::Type18Bits(f));
  CHECK_FALSE(m.kinematics.speed_knots);
  CHECK(m.kinematics.position->lat_deg == 1.0);
  CHECK(m.kinematics.position->lon_deg == -1.0);
  CHECK(*m.kinematics.heading_compass_deg == 90);
  CHECK(m.assigned);
  CHECK_FALSE(DecodeBits(test::Type18Bits(f).substr(0, 167)));
}

TEST_CASE("Type 19: gpsd's regression example decodes to its published values") {
  const auto m = std::get<ClassBExtendedReport>(
      Decode("C5N3SRgPEnJGEBT>NhWAwwo862PaLELTBJ:V00000000S0D:R220"));
  CHECK(m.header.mmsi == 367059850);
  CHECK(m.reserved == 248);
  CHECK_THAT(*m.kinematics.speed_knots, WithinAbs(8.7, 1e-9));
  CHECK(m.kinematics.raw.lon == -53286235);
  CHECK(m.kinematics.raw.lat == 17726217);
  CHECK_THAT(*m.kinematics.course_compass_deg, WithinAbs(335.9, 1e-9));
  CHECK_FALSE(m.kinematics.heading_compass_deg);
  CHECK(m.regional == 4);
  CHECK(m.name == "CAPT.J.RIMES");
  CHECK(m.ship_type == 70);
  REQUIRE(m.dimensions);
  CHECK(m.dimensions->to_bow_m == 5);
  CHECK(m.dimensions->to_stern_m == 21);
  CHECK(m.dimensions->to_port_m == 4);
  CHECK(m.dimensions->to_starboard_m == 4);
  CHECK(m.epfd == 1);
  CHECK_FALSE(m.assigned);
}

TEST_CASE("Type 21: gpsd's regression example decodes to its published values") {
  const auto m = std::get<AidToNavigationReport>(
      Decode("EvjJ9@RRqKJI@9:@9Pc:R94U0P0@Np>8=0tP`00@08V>00", 4));
  CHECK(m.header.repeat == 3);
  CHECK(m.header.mmsi == 992381250);
  CHECK(m.aid_type == 5);
  CHECK(m.name == "E2642 RT SAVUDRIJA");
  CHECK(m.position_accurate);
  CHECK(m.raw.lon == 8094600);
  CHECK(m.raw.lat == 27293957);
  REQUIRE(m.dimensions);
  CHECK(m.dimensions->to_stern_m == 2);
  CHECK(m.dimensions->to_starboard_m == 1);
  CHECK(m.epfd == 1);
  CHECK(*m.utc_second == 12);
  CHECK(m.regional == 224);
  CHECK_FALSE(m.off_position);
  CHECK_FALSE(m.virtual_aid);
}

TEST_CASE("Type 21: the name extension continues the name") {
  auto bits = [](const std::string& name, const std::string& ext) {
    return test::BitWriter()
        .U(21, 6).U(0, 2).U(993456789, 30).U(14, 5).Text(name, 20).U(0, 1).S(181 * 600000, 28)
        .S(91 * 600000, 27).U(0, 30).U(7, 4).U(61, 6).U(1, 1).U(0, 8).U(0, 1).U(1, 1).U(0, 1).U(0, 1)
        .Text(ext, static_cast<int>(ext.size()))
        .bits();
  };
  const auto plain = DecodeAs<AidToNavigationReport>(bits("BUOY", ""));
  CHECK(plain.name == "BUOY");
  CHECK_FALSE(plain.position);
  CHECK_FALSE(plain.utc_second);  // 61: manual input mode
  CHECK(plain.off_position);
  CHECK(plain.virtual_aid);
  CHECK(DecodeAs<AidToNavigationReport>(bits("ABCDEFGHIJKLMNOPQRST", "UVW")).name ==
        "ABCDEFGHIJKLMNOPQRSTUVW");
  // Padding inside the first 20 characters ends the name; the extension is not glued on.
  CHECK(DecodeAs<AidToNavigationReport>(bits("ABC", "XYZ")).name == "ABC");
  // A space at the end of the first part is a real space when the extension follows.
  CHECK(DecodeAs<AidToNavigationReport>(bits("ABCDEFGHIJKLMNOPQRS ", "  X ")).name ==
        "ABCDEFGHIJKLMNOPQRS   X");
  CHECK_FALSE(DecodeBits(bits("A", "").substr(0, 271)));
  CHECK_FALSE(DecodeBits(bits("A", std::string(15, 'X'))));  // 362 bits: over the 360 defined
}

TEST_CASE("Type 24: parts A and B from gpsd's regression data") {
  const auto a = std::get<ClassBStaticA>(Decode("H42O55i18tMET00000000000000", 2));
  CHECK(a.header.mmsi == 271041815);
  CHECK(a.name == "PROGUY");
  const auto b = std::get<ClassBStaticB>(Decode("H42O55lti4hhhilD3nink000?050"));
  CHECK(b.header.mmsi == 271041815);
  CHECK(b.ship_type == 60);
  CHECK(b.vendor_id == "1D00014");
  CHECK(b.unit_model == 12);
  CHECK(b.serial_number == 199796);
  CHECK(b.callsign == "TC6163");
  REQUIRE(b.dimensions);
  CHECK(b.dimensions->to_bow_m == 0);
  CHECK(b.dimensions->to_stern_m == 15);
  CHECK(b.dimensions->to_port_m == 0);
  CHECK(b.dimensions->to_starboard_m == 5);
  CHECK_FALSE(b.mothership_mmsi);
  CHECK(TypeLabel(Message(a)) == "24A");
  CHECK(TypeLabel(Message(b)) == "24B");
}

TEST_CASE("Type 24: auxiliary craft, undefined parts, lengths") {
  // An auxiliary craft (98xxxxxxx) names its mother ship where others give dimensions.
  std::string aux = test::Type24BBits(981234567, 37, "AUX", 0, 0, 0, 0);
  aux.replace(132, 30, test::BitWriter().U(244660492, 30).bits());
  const auto b = DecodeAs<ClassBStaticB>(aux);
  CHECK(b.mothership_mmsi == std::optional<std::uint32_t>(244660492));
  CHECK_FALSE(b.dimensions);
  CHECK(IsAuxiliaryCraft(981234567));
  CHECK_FALSE(IsAuxiliaryCraft(244660492));

  std::string part2 = test::Type24ABits(1, "X");
  part2.replace(38, 2, "10");
  const auto bad = DecodeBits(part2);
  REQUIRE_FALSE(bad);
  CHECK(bad.errors()[0].where == "message type 24");
  const std::string a = test::Type24ABits(1, "X");
  CHECK(DecodeBits(a + "00000000"));              // 168 bits: some units send the spare
  CHECK_FALSE(DecodeBits(a.substr(0, 159)));
  CHECK_FALSE(DecodeBits(a + "000000000000"));    // 172 bits
  CHECK_FALSE(DecodeBits(test::Type24BBits(1, 0, "", 0, 0, 0, 0).substr(0, 167)));
}

TEST_CASE("Type 27: gpsd's regression example and unknown codes") {
  const auto m = std::get<LongRangeReport>(Decode("K3KLehP0rPTJ10Qr"));
  CHECK(m.header.mmsi == 230108610);
  CHECK(m.raw.lon == 14978);
  CHECK(m.raw.lat == 36098);
  CHECK_THAT(m.position->lon_deg, WithinAbs(14978 / 600.0, 1e-12));
  CHECK_THAT(m.position->lat_deg, WithinAbs(36098 / 600.0, 1e-12));
  CHECK(*m.speed_knots == 1);
  CHECK(*m.course_compass_deg == 30);
  CHECK(m.nav_status == NavigationStatus::kUnderWayUsingEngine);
  CHECK(m.position_not_current);

  const auto none = DecodeAs<LongRangeReport>(test::Type27Bits({}));
  CHECK_FALSE(none.position);
  CHECK_FALSE(none.speed_knots);
  CHECK_FALSE(none.course_compass_deg);
  test::Type27Fields f;
  f.course = 360;
  f.lat = -1;
  f.lon = -1;
  const auto odd = DecodeAs<LongRangeReport>(test::Type27Bits(f));
  CHECK_FALSE(odd.course_compass_deg);
  CHECK_THAT(odd.position->lat_deg, WithinAbs(-1 / 600.0, 1e-15));
  CHECK_FALSE(DecodeBits(test::Type27Bits({}).substr(0, 95)));
}

TEST_CASE("Types not decoded here are reported as unsupported: undefined types are errors") {
  // Type 4 (base station report), 168 bits.
  const auto m = DecodeBits(test::BitWriter().U(4, 6).U(0, 2).U(2393200, 30).U(0, 130).bits());
  REQUIRE(m);
  REQUIRE(std::holds_alternative<UnsupportedMessage>(*m));
  CHECK(HeaderOf(*m).mmsi == 2393200);
  CHECK_FALSE(IsSupported(*m));
  for (int type : {0, 28, 63}) {
    const auto bad = DecodeBits(test::BitWriter().U(static_cast<std::uint64_t>(type), 6).U(0, 162).bits());
    REQUIRE_FALSE(bad);
    CHECK(bad.errors()[0].where == "message");
  }
  CHECK_FALSE(DecodeBits(std::string(37, '0')));
}

TEST_CASE("Code tables: texts as gpsd words them") {
  CHECK(NavigationStatusText(0) == "Under way using engine");
  CHECK(NavigationStatusText(15) == "Not defined");
  CHECK(ShipTypeText(0) == "Not available");
  CHECK(ShipTypeText(37) == "Pleasure Craft");
  CHECK(ShipTypeText(52) == "Tug");
  CHECK(ShipTypeText(70) == "Cargo - all ships of this type");
  CHECK(ShipTypeText(99) == "Other Type - no additional information");
  CHECK(ShipTypeText(9) == "Reserved for future use");
  CHECK(ShipTypeText(100) == "INVALID SHIP TYPE");
  CHECK(EpfdText(7) == "Surveyed");
  CHECK(EpfdText(15) == "INVALID EPFD");
  CHECK(AidTypeText(14) == "Beacon, Starboard hand");
  CHECK(AidTypeText(31) == "Light Vessel / LANBY / Rigs");
}
