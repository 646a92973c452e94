#pragma once
// Errors about untrusted input: each names where (a node path, a line, a key) and what.

#include <string>
#include <utility>
#include <vector>

namespace vfleet {

struct Error {
  std::string where;    // e.g. "add[1].rotate.of", "line 12", "(document)"
  std::string message;  // what is wrong, e.g. "unknown field 'repel_pont'"

  std::string ToString() const { return where.empty() ? message : where + ": " + message; }
  friend bool operator==(const Error& a, const Error& b) {
    return a.where == b.where && a.message == b.message;
  }
};

using Errors = std::vector<Error>;

// Says that `errors` are about file `path`: "PATH: WHERE" ("PATH" alone for the file as a whole),
// leaving those that name it already.
inline void InFile(Errors& errors, const std::string& path) {
  for (auto& e : errors) {
    if (e.where.rfind(path, 0) != 0) e.where = e.where.empty() ? path : path + ": " + e.where;
  }
}

// Joins errors one per line, as the command-line tools print them.
inline std::string ToString(const Errors& errors) {
  std::string out;
  for (const auto& e : errors) {
    if (!out.empty()) out += '\n';
    out += e.ToString();
  }
  return out;
}

}  // namespace vfleet
