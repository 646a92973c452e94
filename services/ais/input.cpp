#include "services/ais/input.hpp"

#include <cerrno>
#include <cstring>
#include <iostream>
#include <sys/stat.h>

namespace vfleet::ais_cli {

bool ReadBoundedLine(std::istream& in, std::string& line, std::size_t max_chars) {
  line.clear();
  std::streambuf* buf = in.rdbuf();
  bool any = false;
  while (true) {
    const auto c = buf->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(std::ios::eofbit);
      return any;
    }
    any = true;
    if (c == '\n') return true;
    if (line.size() < max_chars) line.push_back(static_cast<char>(c));
  }
}

std::unique_ptr<Input> Input::Open(const std::string& path, std::string& error) {
  auto input = std::make_unique<Input>();
  if (path == "-") {
    input->stdin_ = &std::cin;
    input->name_ = "standard input";
    return input;
  }
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) {
    error = path + ": is a directory";
    return nullptr;
  }
  input->file_ = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*input->file_) {
    error = path + ": " + std::strerror(errno);
    return nullptr;
  }
  input->name_ = path;
  return input;
}

}  // namespace vfleet::ais_cli
