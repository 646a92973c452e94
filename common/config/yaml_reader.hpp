#pragma once
// Strict reading of YAML configuration (missions, scenarios): every key must be known, every
// value of the expected type, and each problem is reported with its path and line, collected
// rather than thrown, so a user sees all mistakes of a file at once.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/core/error.hpp"

namespace vfleet::config {

std::string LineOf(const YAML::Node& node);

// Loads a file (or text) as one YAML document; an error names the file (`name`) and the line. A
// text that is empty, holds several documents or is not YAML is refused.
std::optional<YAML::Node> LoadFile(const std::string& path, Errors& errors);
std::optional<YAML::Node> LoadText(const std::string& text, const std::string& name, Errors& errors);

// A configuration file's text (a scenario, a mission, a field tree), refused beyond this size.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{64} << 20;
std::optional<std::string> ReadTextFile(const std::string& path, Errors& errors);

enum class Need { kOptional, kRequired };

// A map whose keys are read one by one; Finish() reports the keys nobody asked for.
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string path, Errors& errors);

  bool ok() const noexcept { return valid_; }
  bool Has(const std::string& key) const;
  // The raw node (marked as read), or an undefined node.
  YAML::Node Node(const std::string& key);

  std::optional<double> Number(const std::string& key, Need need);
  double Number(const std::string& key, double fallback);
  std::optional<std::string> String(const std::string& key, Need need);
  std::string String(const std::string& key, const std::string& fallback);
  std::optional<bool> Bool(const std::string& key, Need need);
  bool Bool(const std::string& key, bool fallback);
  // [[x, y], ...] or [{x: , y: }, ...]
  std::optional<std::vector<Eigen::Vector2d>> Points(const std::string& key, Need need);

  std::string PathOf(const std::string& key) const;
  void Fail(const std::string& key, const std::string& message);
  // Reports unknown keys. Call once, after reading.
  void Finish();

 private:
  YAML::Node node_;
  std::string path_;
  Errors& errors_;
  bool valid_ = false;
  std::vector<std::string> read_;
};

// Reads a plain scalar (neither quoted nor tagged as anything but a number) written as a decimal
// number, as YAML's core schema writes one: [-+]digits[.digits][e[-+]digits], or .inf or .nan
// (any YAML spelling). Not numbers: "30", !!str 30, hex (0x10, 0x1p3), C's inf and nan, and a
// decimal beyond a double's range, too large (1e400) or too small (1e-400), which strtod would
// quietly make inf or 0; `why`, if given, says which.
bool ReadYamlNumber(const YAML::Node& node, double& out, std::string* why = nullptr);
// The same, finite only.
bool ReadFiniteNumber(const YAML::Node& node, double& out, std::string* why = nullptr);
std::optional<Eigen::Vector2d> ReadPoint(const YAML::Node& node, const std::string& path, Errors& errors);

}  // namespace vfleet::config
