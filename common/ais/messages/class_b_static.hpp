#pragma once
// Type 24: class B static data, sent as two independent messages: part A (name) and part B
// (ship type, vendor, call sign, dimensions). Pairing them is the consumer's business.

#include <cstdint>
#include <optional>
#include <string>

#include "common/ais/messages/fields.hpp"
#include "common/core/result.hpp"

namespace vfleet::ais {

struct ClassBStaticA {
  MessageHeader header;
  std::string name;
};

struct ClassBStaticB {
  MessageHeader header;
  std::uint8_t ship_type = 0;
  // The 42-bit vendor field read as 7 characters, its meaning up to ITU-R M.1371-3. Since -4 the
  // first 3 characters are the manufacturer and the rest holds the model and serial below.
  std::string vendor_id;
  std::uint8_t unit_model = 0;      // 4 bits
  std::uint32_t serial_number = 0;  // 20 bits
  std::string callsign;
  // An auxiliary craft (MMSI 98xxxxxxx, a ship's boat) sends its mother ship's MMSI in the place
  // of dimensions.
  std::optional<Dimensions> dimensions;
  std::optional<std::uint32_t> mothership_mmsi;
};

bool IsAuxiliaryCraft(std::uint32_t mmsi) noexcept;

inline constexpr std::size_t kClassBStaticAMinBits = 160;
inline constexpr std::size_t kClassBStaticAMaxBits = 168;
inline constexpr std::size_t kClassBStaticBBits = 168;

// The part number, bits 38-39: 0 = A, 1 = B; 2 and 3 are not defined.
std::uint32_t ClassBStaticPart(const Bits& bits) noexcept;
Result<ClassBStaticA> DecodeClassBStaticA(const Bits& bits);
Result<ClassBStaticB> DecodeClassBStaticB(const Bits& bits);

}  // namespace vfleet::ais
