#pragma once
// Copying strings and sequences between the plain messages and idlc's C wire types while
// enforcing the IDL's bounds (the vendor-neutral checks are in wire_support/checks.hpp).
//  - Outgoing: a string<N> is a char[N + 1] and a sequence a {_maximum, _length, _buffer,
//    _release} block; both are filled here, never overrun, and a value beyond its bound is an
//    error naming the field instead of a sample Cyclone refuses deep inside dds_write.
//  - Incoming: another vendor's writer, or a corrupt one, can send any enumerator value; lengths
//    are checked again so that a converter never trusts the wire.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "common/core/error.hpp"
#include "common/core/result.hpp"
#include "common/transport/cyclonedds/wire_arena.hpp"
#include "common/transport/wire_support/checks.hpp"
#include "common/transport/wire_support/field_path.hpp"

namespace vfleet::transport::cyclonedds {

// Fails the build if vfleet.idl's bound of Type.field is not `bound` (a messages.hpp limit):
// idlc makes a string<N> member a char[N + 1].
#define VFLEET_ASSERT_WIRE_STRING(Type, field, bound)                  \
  static_assert(sizeof(::vfleet_wire_##Type::field) == (bound) + 1, \
                #Type "." #field ": its string bound in vfleet.idl differs from messages.hpp")

template <std::size_t Size>
void PutString(const std::string& in, char (&out)[Size], const FieldPath& path, Errors& errors) {
  constexpr std::size_t kBound = Size - 1;
  if (in.size() > kBound) {
    errors.push_back({path.ToString(), std::to_string(in.size()) + " characters exceed the wire bound of " +
                                           std::to_string(kBound)});
    return;
  }
  if (in.find('\0') != std::string::npos) {
    errors.push_back({path.ToString(), "contains a NUL character, which a wire string cannot carry"});
    return;
  }
  std::memcpy(out, in.data(), in.size());
  out[in.size()] = '\0';
}

// Up to the first NUL, never beyond the bound (Cyclone terminates what it deserializes; a sample
// built by hand may not be).
template <std::size_t Size>
std::string GetString(const char (&in)[Size]) {
  return std::string(in, ::strnlen(in, Size - 1));
}

// Fills an idlc sequence from a vector: buffer from the arena, each element by
// `convert(in, out, arena, path, errors)`.
template <typename Sequence, typename In, typename Convert>
void PutSequence(const std::vector<In>& in, std::size_t bound, const char* elements, Sequence& out,
                 WireArena& arena, const FieldPath& path, Errors& errors, Convert convert) {
  out = Sequence{};
  if (!CheckCount(in.size(), bound, elements, path, errors)) return;
  using Element = std::remove_pointer_t<decltype(out._buffer)>;
  out._buffer = in.empty() ? nullptr : arena.Allocate<Element>(in.size());
  out._maximum = static_cast<std::uint32_t>(in.size());
  out._length = static_cast<std::uint32_t>(in.size());
  out._release = false;
  for (std::size_t i = 0; i < in.size(); ++i) convert(in[i], out._buffer[i], arena, path.Item(i), errors);
}

// Reads an idlc sequence into a vector, each element by `convert(in, out, path, errors)`.
template <typename Out, typename Sequence, typename Convert>
void GetSequence(const Sequence& in, std::size_t bound, const char* elements, std::vector<Out>& out,
                 const FieldPath& path, Errors& errors, Convert convert) {
  if (!CheckCount(in._length, bound, elements, path, errors)) return;
  out.resize(in._length);
  for (std::size_t i = 0; i < in._length; ++i) convert(in._buffer[i], out[i], path.Item(i), errors);
}

// Runs `put(in, out, arena, path, errors)` on a whole message; empty if it converted.
template <typename Wire, typename In, typename Put>
Errors PutMessage(const In& in, const char* type_name, Wire& out, WireArena& arena, Put put) {
  Errors errors;
  out = Wire{};
  put(in, out, arena, FieldPath(type_name), errors);
  return errors;
}

}  // namespace vfleet::transport::cyclonedds
