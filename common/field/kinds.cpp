#include "common/field/kinds.hpp"

#include <cmath>
#include <string>
#include <utility>

namespace vfleet::field {
namespace {

template <std::size_t... I>
std::optional<NodeParams> ParamsForName(std::string_view name, std::index_sequence<I...>) {
  std::optional<NodeParams> found;
  auto try_one = [&](auto kind) {
    using K = decltype(kind);
    if (!found && Describe<K>::name == name) {
      for (const auto& param : Describe<K>::params) {
        if (param.default_value) kind.*param.member = *param.default_value;
      }
      found = NodeParams(kind);
    }
  };
  (try_one(std::variant_alternative_t<I, NodeParams>{}), ...);
  return found;
}

template <std::size_t... I>
std::string JoinNames(std::index_sequence<I...>) {
  std::string out;
  ((out += (out.empty() ? "" : ", "), out += Describe<std::variant_alternative_t<I, NodeParams>>::name), ...);
  return out;
}

template <std::size_t... I>
std::string_view NameAt(std::size_t index, std::index_sequence<I...>) {
  std::string_view out = "?";
  ((index == I ? (out = Describe<std::variant_alternative_t<I, NodeParams>>::name, 0) : 0), ...);
  return out;
}

template <std::size_t... I>
NodeParams DefaultOfIndex(std::size_t index, std::index_sequence<I...>) {
  NodeParams out;
  ((index == I ? (out = std::variant_alternative_t<I, NodeParams>{}, 0) : 0), ...);
  return out;
}

}  // namespace

std::optional<NodeParams> NodeParamsForIndex(std::size_t kind) {
  if (kind >= kKindCount) return std::nullopt;
  return DefaultOfIndex(kind, std::make_index_sequence<kKindCount>{});
}

std::optional<NodeParams> NodeParamsForName(std::string_view name) {
  return ParamsForName(name, std::make_index_sequence<kKindCount>{});
}

std::string_view AllKindNames() {
  static const std::string names = JoinNames(std::make_index_sequence<kKindCount>{});
  return names;
}

std::string_view KindName(std::size_t variant_index) noexcept {
  return NameAt(variant_index, std::make_index_sequence<kKindCount>{});
}

std::string_view KindName(const NodeParams& params) noexcept { return KindName(params.index()); }

Arity ArityOf(const NodeParams& params) noexcept {
  return VisitKind(params, [](const auto&, auto desc) { return decltype(desc)::arity; });
}

std::size_t ParamCount(const NodeParams& params) noexcept {
  return VisitKind(params, [](const auto&, auto desc) { return decltype(desc)::params.size(); });
}

double GetParam(const NodeParams& params, std::size_t index) noexcept {
  return VisitKind(params, [&](const auto& kind, auto desc) {
    const auto& list = decltype(desc)::params;
    return index < list.size() ? kind.*(list[index].member) : 0.0;
  });
}

bool SetParam(NodeParams& params, std::size_t index, double value) noexcept {
  return VisitKind(params, [&](auto& kind, auto desc) {
    const auto& list = decltype(desc)::params;
    if (index >= list.size()) return false;
    kind.*(list[index].member) = value;
    return true;
  });
}

double PlaceholderValue(const NodeParams& params, std::size_t index) noexcept {
  return VisitKind(params, [&](const auto&, auto desc) {
    const auto& list = decltype(desc)::params;
    if (index >= list.size()) return 0.0;
    if (list[index].default_value) return *list[index].default_value;
    switch (list[index].range) {
      case Range::kAny: return 0.0;
      case Range::kPositive: return 1.0;
      case Range::kUnitInterval: return 1.0;
      case Range::kOpenRightAngle: return 45.0;
      case Range::kNonNegative: return 0.0;
    }
    return 0.0;
  });
}

std::string_view RangeText(Range range) noexcept {
  switch (range) {
    case Range::kAny: return "finite";
    case Range::kPositive: return "finite and > 0";
    case Range::kUnitInterval: return "in ]0, 1]";
    case Range::kOpenRightAngle: return "in ]0, 90[ degrees";
    case Range::kNonNegative: return "finite and >= 0";
  }
  return "?";
}

bool InRange(Range range, double v) noexcept {
  if (!std::isfinite(v)) return false;
  switch (range) {
    case Range::kAny: return true;
    case Range::kPositive: return v > 0.0;
    case Range::kUnitInterval: return v > 0.0 && v <= 1.0;
    case Range::kOpenRightAngle: return v > 0.0 && v < 90.0;
    case Range::kNonNegative: return v >= 0.0;
  }
  return false;
}

}  // namespace vfleet::field
