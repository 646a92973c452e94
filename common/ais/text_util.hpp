#pragma once
// Small helpers for quoting untrusted text in error messages.

#include <string>
#include <string_view>

namespace vfleet::ais {

// At most `max_chars` characters, non-printable bytes as \xNN, so that a hostile line cannot
// flood or garble the terminal that shows the error.
std::string Excerpt(std::string_view text, std::size_t max_chars = 40);

bool IsAllDigits(std::string_view text) noexcept;

}  // namespace vfleet::ais
