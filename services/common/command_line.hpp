#pragma once
// The command line as every vfleet program reads it (header-only: the offline tools link no
// service support).
//
// ParseCommandLine: exit 0 after --help, 2 for bad usage (docs/conventions.md), not CLI11's
// own codes.
//
// Validators for the number options. CLI11's own (Range, PositiveNumber, NonNegativeNumber) let
// "nan" through, since it compares false with every bound, and an unchecked FLOAT option takes
// "inf" and "-1": a timeout of nan or a duration of inf then runs as something nobody asked for.
// These refuse every value that is not a finite number in range.

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

#include "common/core/decimal.hpp"
#include "common/core/number_text.hpp"

namespace vfleet::service {

// nullopt: parsed, go on. Otherwise the exit status (after CLI11 has printed help or the error).
inline std::optional<int> ParseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return std::nullopt;
}

namespace detail {

// True if all of `text` is a finite number, then in `value`.
inline bool FiniteNumber(const std::string& text, double& value) {
  const std::optional<double> v = ParseDecimal(text);
  if (v) value = *v;
  return v.has_value();
}

// A validator of a finite number that `accept` takes; `expected` says what it takes.
template <typename Accept>
CLI::Validator Number(const std::string& description, const std::string& expected, Accept accept) {
  return CLI::Validator(
      [expected, accept](std::string& text) -> std::string {
        double v = 0;
        if (FiniteNumber(text, v) && accept(v)) return {};
        return "expected " + expected + ", got '" + text + "'";
      },
      description);
}

}  // namespace detail

// A finite number from `min` to `max`, both included.
inline CLI::Validator FiniteIn(double min, double max) {
  const std::string range = "[" + ShortNumber(min) + ", " + ShortNumber(max) + "]";
  return detail::Number("in " + range, "a number in " + range, [min, max](double v) { return v >= min && v <= max; });
}

// The largest number a Positive or NonNegative option takes: a billion (seconds: 31 years, far
// from the overflow of a nanosecond clock; metres: beyond any sea).
inline constexpr double kLargestOption = 1e9;

// A finite number > 0, at most `max`.
inline CLI::Validator Positive(double max = kLargestOption) {
  const std::string range = "]0, " + ShortNumber(max) + "]";
  return detail::Number("in " + range, "a number in " + range, [max](double v) { return v > 0 && v <= max; });
}

// A finite number >= 0, at most `max`.
inline CLI::Validator NonNegative(double max = kLargestOption) {
  return FiniteIn(0, max);
}

// 0 (a mode of its own, e.g. "as fast as it goes") or a number in [min, max].
inline CLI::Validator ZeroOrIn(double min, double max) {
  const std::string range = "0 or a number in [" + ShortNumber(min) + ", " + ShortNumber(max) + "]";
  return detail::Number(range, range, [min, max](double v) { return v == 0 || (v >= min && v <= max); });
}

}  // namespace vfleet::service
