#pragma once
// The number of members of an aggregate (a plain message struct), so that each converter can pin
// the shape of the messages it converts: a member added to common/msgs/messages.hpp then fails
// the build at the converter that must carry it, instead of being silently dropped on the wire.

#include <cstddef>

namespace vfleet::transport {
namespace detail {

struct AnyMember {
  template <typename T>
  operator T() const;  // only in unevaluated contexts: never defined
};

template <typename T, typename... Members>
constexpr std::size_t CountMembers(long) {
  return sizeof...(Members);
}

// Chosen while T{AnyMember, ...} with one more initializer still compiles.
template <typename T, typename... Members>
constexpr auto CountMembers(int) -> decltype(T{Members{}..., AnyMember{}}, std::size_t{}) {
  return CountMembers<T, Members..., AnyMember>(0);
}

}  // namespace detail

template <typename T>
inline constexpr std::size_t kMemberCount = detail::CountMembers<T>(0);

#define VFLEET_ASSERT_MEMBERS(Type, count)                       \
  static_assert(::vfleet::transport::kMemberCount<Type> == (count), \
                #Type " changed: mirror it in idl/vfleet.idl and convert it here")

}  // namespace vfleet::transport
