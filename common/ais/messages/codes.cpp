#include "common/ais/messages/codes.hpp"

#include <array>

namespace vfleet::ais {

std::string_view NavigationStatusText(std::uint8_t code) noexcept {
  static constexpr std::array<std::string_view, 16> kText = {
      "Under way using engine", "At anchor", "Not under command", "Restricted manoeuverability",
      "Constrained by her draught", "Moored", "Aground", "Engaged in fishing", "Under way sailing",
      "Reserved for HSC", "Reserved for WIG", "Reserved", "Reserved", "Reserved", "Reserved",
      "Not defined"};
  return code < kText.size() ? kText[code] : std::string_view("Not defined");
}

std::string_view ShipTypeText(std::uint8_t code) noexcept {
  // 20-99 are a category (tens) and a detail (units); 30-39 and 50-59 are single activities.
  static constexpr std::array<std::string_view, 10> kActivity30 = {
      "Fishing", "Towing", "Towing: length exceeds 200m or breadth exceeds 25m",
      "Dredging or underwater ops", "Diving ops", "Military ops", "Sailing", "Pleasure Craft",
      "Reserved", "Reserved"};
  static constexpr std::array<std::string_view, 10> kService50 = {
      "Pilot Vessel", "Search and Rescue vessel", "Tug", "Port Tender", "Anti-pollution equipment",
      "Law Enforcement", "Spare - Local Vessel", "Spare - Local Vessel", "Medical Transport",
      "Ship according to RR Resolution No. 18"};
  // The composed "category - detail" texts are spelled out: they are data, not logic.
  static constexpr std::array<std::string_view, 10> kWig = {
      "Wing in ground (WIG) - all ships of this type", "Wing in ground (WIG) - Hazardous category A",
      "Wing in ground (WIG) - Hazardous category B", "Wing in ground (WIG) - Hazardous category C",
      "Wing in ground (WIG) - Hazardous category D", "Wing in ground (WIG) - Reserved for future use",
      "Wing in ground (WIG) - Reserved for future use", "Wing in ground (WIG) - Reserved for future use",
      "Wing in ground (WIG) - Reserved for future use", "Wing in ground (WIG) - Reserved for future use"};
  static constexpr std::array<std::string_view, 10> kHsc = {
      "High speed craft (HSC) - all ships of this type", "High speed craft (HSC) - Hazardous category A",
      "High speed craft (HSC) - Hazardous category B", "High speed craft (HSC) - Hazardous category C",
      "High speed craft (HSC) - Hazardous category D", "High speed craft (HSC) - Reserved for future use",
      "High speed craft (HSC) - Reserved for future use", "High speed craft (HSC) - Reserved for future use",
      "High speed craft (HSC) - Reserved for future use", "High speed craft (HSC) - No additional information"};
  static constexpr std::array<std::string_view, 10> kPassenger = {
      "Passenger - all ships of this type", "Passenger - Hazardous category A",
      "Passenger - Hazardous category B", "Passenger - Hazardous category C",
      "Passenger - Hazardous category D", "Passenger - Reserved for future use",
      "Passenger - Reserved for future use", "Passenger - Reserved for future use",
      "Passenger - Reserved for future use", "Passenger - No additional information"};
  static constexpr std::array<std::string_view, 10> kCargo = {
      "Cargo - all ships of this type", "Cargo - Hazardous category A", "Cargo - Hazardous category B",
      "Cargo - Hazardous category C", "Cargo - Hazardous category D", "Cargo - Reserved for future use",
      "Cargo - Reserved for future use", "Cargo - Reserved for future use",
      "Cargo - Reserved for future use", "Cargo - No additional information"};
  static constexpr std::array<std::string_view, 10> kTanker = {
      "Tanker - all ships of this type", "Tanker - Hazardous category A", "Tanker - Hazardous category B",
      "Tanker - Hazardous category C", "Tanker - Hazardous category D", "Tanker - Reserved for future use",
      "Tanker - Reserved for future use", "Tanker - Reserved for future use",
      "Tanker - Reserved for future use", "Tanker - No additional information"};
  static constexpr std::array<std::string_view, 10> kOther = {
      "Other Type - all ships of this type", "Other Type - Hazardous category A",
      "Other Type - Hazardous category B", "Other Type - Hazardous category C",
      "Other Type - Hazardous category D", "Other Type - Reserved for future use",
      "Other Type - Reserved for future use", "Other Type - Reserved for future use",
      "Other Type - Reserved for future use", "Other Type - no additional information"};

  if (code == 0) return "Not available";
  if (code < 20) return "Reserved for future use";
  if (code >= 100) return "INVALID SHIP TYPE";
  const std::size_t unit = code % 10;
  switch (code / 10) {
    case 2: return kWig[unit];
    case 3: return kActivity30[unit];
    case 4: return kHsc[unit];
    case 5: return kService50[unit];
    case 6: return kPassenger[unit];
    case 7: return kCargo[unit];
    case 8: return kTanker[unit];
    default: return kOther[unit];
  }
}

std::string_view EpfdText(std::uint8_t code) noexcept {
  static constexpr std::array<std::string_view, 9> kText = {
      "Undefined", "GPS", "GLONASS", "Combined GPS/GLONASS", "Loran-C", "Chayka",
      "Integrated navigation system", "Surveyed", "Galileo"};
  return code < kText.size() ? kText[code] : std::string_view("INVALID EPFD");
}

std::string_view AidTypeText(std::uint8_t code) noexcept {
  static constexpr std::array<std::string_view, 32> kText = {
      "Unspecified", "Reference point", "RACON", "Fixed offshore structure",
      "Spare, Reserved for future use.", "Light, without sectors", "Light, with sectors",
      "Leading Light Front", "Leading Light Rear", "Beacon, Cardinal N", "Beacon, Cardinal E",
      "Beacon, Cardinal S", "Beacon, Cardinal W", "Beacon, Port hand", "Beacon, Starboard hand",
      "Beacon, Preferred Channel port hand", "Beacon, Preferred Channel starboard hand",
      "Beacon, Isolated danger", "Beacon, Safe water", "Beacon, Special mark", "Cardinal Mark N",
      "Cardinal Mark E", "Cardinal Mark S", "Cardinal Mark W", "Port hand Mark", "Starboard hand Mark",
      "Preferred Channel Port hand", "Preferred Channel Starboard hand", "Isolated danger",
      "Safe Water", "Special Mark", "Light Vessel / LANBY / Rigs"};
  return code < kText.size() ? kText[code] : std::string_view("Unspecified");
}

}  // namespace vfleet::ais
