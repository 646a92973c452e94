#pragma once
// The vendor-neutral half of converting between the plain messages and a backend's generated
// wire types: bound checks, enumerator ranges and whole-message conversion, each problem reported
// with the field's path. Each backend adds what depends on its generated types (strings and
// sequences: fastdds/wire_bounds.hpp, cyclonedds/wire_bounds.hpp).

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

#include "common/core/error.hpp"
#include "common/core/result.hpp"
#include "common/transport/wire_support/field_path.hpp"

namespace vfleet::transport {

// True if `count` elements fit `bound`; otherwise records why ("33 vertices exceed ...").
inline bool CheckCount(std::size_t count, std::size_t bound, const char* elements, const FieldPath& path,
                       Errors& errors) {
  if (count <= bound) return true;
  errors.push_back({path.ToString(), std::to_string(count) + " " + elements + " exceed the wire bound of " +
                                         std::to_string(bound)});
  return false;
}

// Converts between a message enum and its wire enum by value. Both sides list their enumerators
// 0..last in the same order (checked with static_assert where each pair is converted).
template <typename To, typename From>
void ConvertEnum(From in, From last, To& out, const FieldPath& path, Errors& errors) {
  const auto value = static_cast<std::uint32_t>(in);
  if (value > static_cast<std::uint32_t>(last)) {
    errors.push_back({path.ToString(), "enumerator value " + std::to_string(value) + " is out of range (0.." +
                                           std::to_string(static_cast<std::uint32_t>(last)) + ")"});
    return;
  }
  out = static_cast<To>(value);
}

// Runs `convert(in, out, path, errors)` on a whole message: the value, or every problem found.
template <typename Out, typename In, typename Convert>
Result<Out> ConvertMessage(const In& in, const char* type_name, Convert convert) {
  Errors errors;
  Out out{};
  convert(in, out, FieldPath(type_name), errors);
  if (!errors.empty()) return errors;
  return Result<Out>(std::move(out));
}

}  // namespace vfleet::transport
