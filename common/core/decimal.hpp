#pragma once
// Decimal numbers as people write them in files and on command lines: [-+]digits[.digits]
// [(e|E)[-+]digits], or [-+].digits. One reading for every input of vfleet (YAML values, number
// options, the points `vfleet-field eval` reads), so that they all refuse the same things: hex
// (0x10, 0x1p3), C's "inf" and "nan", spaces, anything after the number, and a decimal beyond a
// double's range, which strtod would quietly make something else: 1e400 (inf) and 1e-400 (0).

#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

namespace vfleet {

inline bool IsDecimalText(std::string_view t) {
  std::size_t i = !t.empty() && (t[0] == '-' || t[0] == '+') ? 1 : 0;
  const auto digits = [&] {
    const std::size_t from = i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
    return i - from;
  };
  std::size_t mantissa = digits();
  if (i < t.size() && t[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '-' || t[i] == '+')) ++i;
    if (digits() == 0) return false;
  }
  return i == t.size();
}

// The value of decimal `text`; none if it is no decimal or beyond a double's range (`why`, if
// given, then says "too large for a double" or "too small for a double (it would be 0)").
inline std::optional<double> ParseDecimal(std::string_view text, std::string* why = nullptr) {
  if (!IsDecimalText(text)) return std::nullopt;
  const std::string copy(text);  // strtod needs the terminator
  const double v = std::strtod(copy.c_str(), nullptr);
  // Zero only when every digit of the mantissa is 0 ("0.000e7"): else an underflow.
  const std::size_t exponent = copy.find_first_of("eE");
  const std::size_t nonzero = copy.find_first_of("123456789");
  const bool zero = nonzero == std::string::npos || (exponent != std::string::npos && nonzero > exponent);
  if (std::isinf(v) || (v == 0 && !zero)) {
    if (why) *why = std::isinf(v) ? "too large for a double" : "too small for a double (it would be 0)";
    return std::nullopt;
  }
  return v;
}

}  // namespace vfleet
