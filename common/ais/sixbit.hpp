#pragma once
// The AIS payload as a bit string: six-bit "armour" characters undone into bits, most significant
// first, with the fill bits of the last character dropped. Fields are then read by bit offset and
// width as ITU-R M.1371 lays them out.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/core/result.hpp"

namespace vfleet::ais {

class Bits {
 public:
  // `armoured` may contain only armour characters (see IsArmourCharacter); `fill_bits` (0..5) are
  // removed from the end and must leave at least one bit.
  static Result<Bits> FromArmoured(std::string_view armoured, int fill_bits);

  std::size_t size() const noexcept { return bits_.size(); }

  // Fields read past the end read as zero bits: transmitters pad short messages with zeros, and it
  // keeps a reader that forgot a length check from ever leaving the buffer. Message decoders still
  // check the length they need before reading.
  std::uint32_t Unsigned(std::size_t start, std::size_t width) const noexcept;  // width <= 32
  std::int32_t Signed(std::size_t start, std::size_t width) const noexcept;     // two's complement
  bool Flag(std::size_t start) const noexcept { return Unsigned(start, 1) != 0; }

  // `chars` six-bit ASCII characters exactly as sent, '@' padding included.
  std::string RawText(std::size_t start, std::size_t chars) const;

 private:
  std::vector<std::uint8_t> bits_;  // one bit per element: simple, and messages are < 1100 bits
};

// Six-bit ASCII text as people expect it: cut at the first '@' (the padding character, never part
// of a name), trailing spaces removed. Leading spaces are kept; some stations really send them.
std::string CleanText(std::string_view raw);

}  // namespace vfleet::ais
