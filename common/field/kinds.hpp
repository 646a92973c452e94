#pragma once
// One description per node kind: its name in the text format, how many children it takes, and
// its parameters (name, member, default, allowed range). The YAML codec, the validator and spec
// equality all read this table, so a kind is described once.

#include <array>
#include <optional>
#include <string_view>

#include "common/field/spec.hpp"

namespace vfleet::field {

enum class Arity { kAtom, kOne, kTwoOrMore };

// Allowed values of a parameter (all parameters must also be finite).
enum class Range {
  kAny,
  kPositive,       // > 0
  kUnitInterval,   // ]0, 1]
  kOpenRightAngle,  // ]0, 90[ degrees: a no-go half angle
  kNonNegative      // >= 0 (0: off)
};

template <typename K>
struct Param {
  std::string_view name;
  double K::*member;
  std::optional<double> default_value;  // nullopt: required
  Range range;
};

template <typename K>
struct Describe;

template <>
struct Describe<AttractCircle> {
  static constexpr std::string_view name = "attract_circle";
  static constexpr Arity arity = Arity::kAtom;
  static constexpr std::array<Param<AttractCircle>, 2> params{{
      {"rho", &AttractCircle::rho, std::nullopt, Range::kUnitInterval},
      {"r0", &AttractCircle::r0, std::nullopt, Range::kPositive},
  }};
};

template <typename K>
struct NoParams {
  static constexpr std::array<Param<K>, 0> params{};
};

template <> struct Describe<Circular> : NoParams<Circular> {
  static constexpr std::string_view name = "circular";
  static constexpr Arity arity = Arity::kAtom;
};
template <> struct Describe<AttractLine> : NoParams<AttractLine> {
  static constexpr std::string_view name = "attract_line";
  static constexpr Arity arity = Arity::kAtom;
};
template <> struct Describe<GoX> : NoParams<GoX> {
  static constexpr std::string_view name = "go_x";
  static constexpr Arity arity = Arity::kAtom;
};
template <> struct Describe<AttractPointLong> : NoParams<AttractPointLong> {
  static constexpr std::string_view name = "attract_point_long";
  static constexpr Arity arity = Arity::kAtom;
};
template <> struct Describe<AttractPointShort> : NoParams<AttractPointShort> {
  static constexpr std::string_view name = "attract_point_short";
  static constexpr Arity arity = Arity::kAtom;
};
template <> struct Describe<RepelPoint> : NoParams<RepelPoint> {
  static constexpr std::string_view name = "repel_point";
  static constexpr Arity arity = Arity::kAtom;
};
template <> struct Describe<RepelLine> : NoParams<RepelLine> {
  static constexpr std::string_view name = "repel_line";
  static constexpr Arity arity = Arity::kAtom;
};
template <> struct Describe<Add> : NoParams<Add> {
  static constexpr std::string_view name = "add";
  static constexpr Arity arity = Arity::kTwoOrMore;
};
template <>
struct Describe<Rotate> {
  static constexpr std::string_view name = "rotate";
  static constexpr Arity arity = Arity::kOne;
  static constexpr std::array<Param<Rotate>, 1> params{{
      {"deg", &Rotate::deg, std::nullopt, Range::kAny},
  }};
};
template <>
struct Describe<Scale> {
  static constexpr std::string_view name = "scale";
  static constexpr Arity arity = Arity::kOne;
  static constexpr std::array<Param<Scale>, 1> params{{
      {"k", &Scale::k, std::nullopt, Range::kPositive},
  }};
};
template <>
struct Describe<Gain> {
  static constexpr std::string_view name = "gain";
  static constexpr Arity arity = Arity::kOne;
  static constexpr std::array<Param<Gain>, 1> params{{
      {"g", &Gain::g, std::nullopt, Range::kAny},
  }};
};
template <>
struct Describe<Shift> {
  static constexpr std::string_view name = "shift";
  static constexpr Arity arity = Arity::kOne;
  static constexpr std::array<Param<Shift>, 2> params{{
      {"x", &Shift::x, 0.0, Range::kAny},
      {"y", &Shift::y, 0.0, Range::kAny},
  }};
};
template <>
struct Describe<Project> {
  static constexpr std::string_view name = "project";
  static constexpr Arity arity = Arity::kOne;
  static constexpr std::array<Param<Project>, 2> params{{
      {"wind_from_deg", &Project::wind_from_deg, std::nullopt, Range::kAny},
      {"half_angle_deg", &Project::half_angle_deg, 45.0, Range::kOpenRightAngle},
  }};
};

template <>
struct Describe<RepelContacts> {
  static constexpr std::string_view name = "repel_contacts";
  static constexpr Arity arity = Arity::kAtom;
  static constexpr std::array<Param<RepelContacts>, 2> params{{
      {"k", &RepelContacts::k, std::nullopt, Range::kPositive},
      {"range_m", &RepelContacts::range_m, std::nullopt, Range::kPositive},
  }};
};
template <>
struct Describe<ProjectWind> {
  static constexpr std::string_view name = "project_wind";
  static constexpr Arity arity = Arity::kOne;
  static constexpr std::array<Param<ProjectWind>, 2> params{{
      {"half_angle_deg", &ProjectWind::half_angle_deg, 45.0, Range::kOpenRightAngle},
      {"open_tack_s", &ProjectWind::open_tack_s, 0.0, Range::kNonNegative},
  }};
};

template <>
struct Describe<PredictContacts> {
  static constexpr std::string_view name = "predict_contacts";
  static constexpr Arity arity = Arity::kOne;
  static constexpr std::array<Param<PredictContacts>, 1> params{{
      {"horizon_s", &PredictContacts::horizon_s, 60.0, Range::kPositive},
  }};
};
template <>
struct Describe<Colregs> {
  static constexpr std::string_view name = "colregs";
  static constexpr Arity arity = Arity::kOne;
  static constexpr std::array<Param<Colregs>, 1> params{{
      {"deg", &Colregs::deg, 45.0, Range::kOpenRightAngle},
  }};
};

// Arity of the kind held by `params`.
Arity ArityOf(const NodeParams& params) noexcept;

// The range's description for error messages, e.g. "in ]0, 1]".
std::string_view RangeText(Range range) noexcept;
bool InRange(Range range, double value) noexcept;

}  // namespace vfleet::field

namespace vfleet::field {

// Calls f(kind_value, Describe<Kind>{}) for the kind held by params.
template <typename Params, typename F>
decltype(auto) VisitKind(Params&& params, F&& f) {
  return std::visit(
      [&](auto&& kind) -> decltype(auto) {
        using K = std::decay_t<decltype(kind)>;
        return f(kind, Describe<K>{});
      },
      std::forward<Params>(params));
}

// The parameters of the kind named `name` with every parameter at its default (required ones
// at zero), or nullopt for an unknown name.
std::optional<NodeParams> NodeParamsForName(std::string_view name);
// The same for the kind's index in NodeParams (the wire's FieldNode.kind), nullopt past the end.
std::optional<NodeParams> NodeParamsForIndex(std::size_t kind);

// The kind's parameters as a list in table order (at most 2 for every kind: the wire's a, b).
inline constexpr std::size_t kMaxParams = 2;
std::size_t ParamCount(const NodeParams& params) noexcept;
double GetParam(const NodeParams& params, std::size_t index) noexcept;   // 0 past the end
bool SetParam(NodeParams& params, std::size_t index, double value) noexcept;  // false past the end
// A value inside the parameter's range, for placeholders that are bound later.
double PlaceholderValue(const NodeParams& params, std::size_t index) noexcept;

// Names of all kinds, comma separated, for error messages.
std::string_view AllKindNames();

}  // namespace vfleet::field
