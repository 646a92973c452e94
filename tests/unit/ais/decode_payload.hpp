#pragma once
// The message of one armoured payload, for tests that start from published payloads; the test
// fails where it does not decode.

#include <catch2/catch.hpp>

#include <string>

#include "common/ais/message.hpp"

namespace vfleet::ais::test {

inline Message DecodePayload(const std::string& armoured, int fill = 0) {
  const auto bits = Bits::FromArmoured(armoured, fill);
  REQUIRE(bits);
  const auto m = DecodeMessage(*bits);
  if (!m) FAIL(vfleet::ToString(m.errors()));
  return m.value();
}

}  // namespace vfleet::ais::test
