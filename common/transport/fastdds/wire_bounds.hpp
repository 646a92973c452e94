#pragma once
// Copying strings and sequences between the plain messages and fastddsgen's wire types while
// enforcing the IDL's bounds (the vendor-neutral checks are in wire_support/checks.hpp).
//  - Outgoing: fastddsgen's fixed_string silently truncates a longer string (and stops at a NUL),
//    and an oversized sequence fails deep inside serialization or, for keys, throws inside
//    DataWriter::write; so everything is checked before a sample is handed to Fast DDS.
//  - Incoming: another vendor's writer, or a corrupt one, can send any enumerator value and any
//    sequence length; fastddsgen's deserializers accept both.

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <fastrtps/utils/fixed_size_string.hpp>

#include "common/core/error.hpp"
#include "common/core/result.hpp"
#include "common/transport/wire_support/checks.hpp"
#include "common/transport/wire_support/field_path.hpp"

namespace vfleet::transport::fastdds {

// The bound N of a generated string<N> member's type (fixed_string<N>, possibly a reference).
template <typename Member>
inline constexpr std::size_t kWireStringBound = std::decay_t<Member>::max_size;

// Fails the build if vfleet.idl's bound of Type.field is not `bound` (a messages.hpp limit).
#define VFLEET_ASSERT_WIRE_STRING(Type, field, bound)                                          \
  static_assert(::vfleet::transport::fastdds::kWireStringBound<                                \
                    decltype(std::declval<const ::vfleet::wire::Type&>().field())> == (bound), \
                #Type "." #field ": its string bound in vfleet.idl differs from messages.hpp")

template <std::size_t N>
void PutString(const std::string& in, eprosima::fastrtps::fixed_string<N>& out, const FieldPath& path,
               Errors& errors) {
  if (in.size() > N) {
    errors.push_back({path.ToString(), std::to_string(in.size()) + " characters exceed the wire bound of " +
                                           std::to_string(N)});
    return;
  }
  if (in.find('\0') != std::string::npos) {
    errors.push_back({path.ToString(), "contains a NUL character, which a wire string cannot carry"});
    return;
  }
  out.assign(in.data(), in.size());
}

template <std::size_t N>
std::string GetString(const eprosima::fastrtps::fixed_string<N>& in) {
  return std::string(in.c_str(), in.size());
}

// Converts every element of a bounded sequence with `convert(in, out, path, errors)`.
template <typename Out, typename In, typename Convert>
void ConvertSequence(const std::vector<In>& in, std::size_t bound, const char* elements,
                     std::vector<Out>& out, const FieldPath& path, Errors& errors, Convert convert) {
  if (!CheckCount(in.size(), bound, elements, path, errors)) return;
  out.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) convert(in[i], out[i], path.Item(i), errors);
}

}  // namespace vfleet::transport::fastdds
