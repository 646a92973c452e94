#pragma once
// Reading NMEA logs line by line without trusting them: a line is cut (and so rejected by the
// decoder as too long) instead of growing without bound.

#include <cstddef>
#include <fstream>
#include <istream>
#include <memory>
#include <string>

namespace vfleet::ais_cli {

// Reads up to '\n'; keeps at most `max_chars` characters of the line and discards the rest.
// Returns false at end of input (with nothing read).
bool ReadBoundedLine(std::istream& in, std::string& line, std::size_t max_chars);

// "-" is standard input. Returns nullptr (and fills `error`) if the file cannot be opened.
class Input {
 public:
  static std::unique_ptr<Input> Open(const std::string& path, std::string& error);
  std::istream& stream() { return file_ ? *file_ : *stdin_; }
  const std::string& name() const { return name_; }

 private:
  std::unique_ptr<std::ifstream> file_;
  std::istream* stdin_ = nullptr;
  std::string name_;
};

}  // namespace vfleet::ais_cli
