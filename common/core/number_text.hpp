#pragma once
// A number in a message as a person would write it: 1000000, 0.001, 31622400, 1e+300 (at most 12
// significant digits, no trailing zeros).

#include <cstdio>
#include <string>

namespace vfleet {

inline std::string ShortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", v);
  return text;
}

// A number that reads back as the same double, for a value one program passes another on its
// command line (1500, 0.10000000000000001).
inline std::string ExactNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

}  // namespace vfleet
