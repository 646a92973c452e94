#include "common/config/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace vfleet::config {

std::string LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line < 0 ? std::string() : " (line " + std::to_string(mark.line + 1) + ")";
}

std::optional<YAML::Node> LoadText(const std::string& text, const std::string& name, Errors& errors) {
  try {
    std::vector<YAML::Node> docs = YAML::LoadAll(text);
    if (docs.empty() || docs[0].IsNull()) {
      errors.push_back({name, "empty file"});
      return std::nullopt;
    }
    if (docs.size() > 1) {
      errors.push_back({name, "holds " + std::to_string(docs.size()) + " YAML documents, expected one"});
      return std::nullopt;
    }
    return docs[0];
  } catch (const YAML::Exception& e) {
    errors.push_back({name, "not valid YAML: line " + std::to_string(e.mark.line + 1) + ", column " +
                                std::to_string(e.mark.column + 1) + ": " + e.msg});
    return std::nullopt;
  }
}

std::optional<YAML::Node> LoadFile(const std::string& path, Errors& errors) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    errors.push_back({path, "cannot open file"});
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return LoadText(text.str(), path, errors);
}

bool ReadFiniteNumber(const YAML::Node& node, double& out) {
  if (!node.IsScalar() || node.Tag() == "!") return false;
  const std::string& text = node.Scalar();
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out);
}

std::optional<Eigen::Vector2d> ReadPoint(const YAML::Node& node, const std::string& path, Errors& errors) {
  double x = 0, y = 0;
  if (node.IsSequence() && node.size() == 2 && ReadFiniteNumber(node[0], x) && ReadFiniteNumber(node[1], y)) {
    return Eigen::Vector2d(x, y);
  }
  if (node.IsMap() && node.size() == 2 && node["x"] && node["y"] && ReadFiniteNumber(node["x"], x) &&
      ReadFiniteNumber(node["y"], y)) {
    return Eigen::Vector2d(x, y);
  }
  errors.push_back({path, "expected a point [x, y] or {x: , y: } in metres" + LineOf(node)});
  return std::nullopt;
}

MapReader::MapReader(const YAML::Node& node, std::string path, Errors& errors)
    : node_(node), path_(std::move(path)), errors_(errors) {
  valid_ = node.IsMap();
  if (!valid_) {
    errors_.push_back({path_, std::string("expected a map of keys") +
                                  (node.IsDefined() && !node.IsNull() ? "" : ", got nothing") + LineOf(node)});
    return;
  }
  std::vector<std::string> seen;
  for (const auto& kv : node_) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
      errors_.push_back({PathOf(key), "duplicate key '" + key + "'" + LineOf(kv.first)});
    }
    seen.push_back(key);
  }
}

std::string MapReader::PathOf(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void MapReader::Fail(const std::string& key, const std::string& message) {
  errors_.push_back({PathOf(key), message});
}

bool MapReader::Has(const std::string& key) const { return valid_ && node_[key].IsDefined(); }

YAML::Node MapReader::Node(const std::string& key) {
  read_.push_back(key);
  if (!valid_) return YAML::Node(YAML::NodeType::Undefined);
  return node_[key];
}

std::optional<double> MapReader::Number(const std::string& key, Need need) {
  const YAML::Node n = Node(key);
  if (!n.IsDefined()) {
    if (need == Need::kRequired && valid_) Fail(key, "missing (a number)" + LineOf(node_));
    return std::nullopt;
  }
  double v = 0;
  if (!ReadFiniteNumber(n, v)) {
    Fail(key, "expected a finite number, got '" + (n.IsScalar() ? n.Scalar() : std::string("a structure")) + "'" + LineOf(n));
    return std::nullopt;
  }
  return v;
}

double MapReader::Number(const std::string& key, double fallback) {
  return Number(key, Need::kOptional).value_or(fallback);
}

std::optional<std::string> MapReader::String(const std::string& key, Need need) {
  const YAML::Node n = Node(key);
  if (!n.IsDefined()) {
    if (need == Need::kRequired && valid_) Fail(key, "missing (a text)" + LineOf(node_));
    return std::nullopt;
  }
  if (!n.IsScalar()) {
    Fail(key, "expected a text" + LineOf(n));
    return std::nullopt;
  }
  return n.Scalar();
}

std::string MapReader::String(const std::string& key, const std::string& fallback) {
  return String(key, Need::kOptional).value_or(fallback);
}

std::optional<bool> MapReader::Bool(const std::string& key, Need need) {
  const YAML::Node n = Node(key);
  if (!n.IsDefined()) {
    if (need == Need::kRequired && valid_) Fail(key, "missing (true or false)" + LineOf(node_));
    return std::nullopt;
  }
  if (n.IsScalar() && (n.Scalar() == "true" || n.Scalar() == "false")) return n.Scalar() == "true";
  Fail(key, "expected true or false" + LineOf(n));
  return std::nullopt;
}

bool MapReader::Bool(const std::string& key, bool fallback) { return Bool(key, Need::kOptional).value_or(fallback); }

std::optional<std::vector<Eigen::Vector2d>> MapReader::Points(const std::string& key, Need need) {
  const YAML::Node n = Node(key);
  if (!n.IsDefined()) {
    if (need == Need::kRequired && valid_) Fail(key, "missing (a list of points)" + LineOf(node_));
    return std::nullopt;
  }
  if (!n.IsSequence()) {
    Fail(key, "expected a list of points" + LineOf(n));
    return std::nullopt;
  }
  std::vector<Eigen::Vector2d> out;
  bool good = true;
  for (std::size_t i = 0; i < n.size(); ++i) {
    auto p = ReadPoint(n[i], PathOf(key) + "[" + std::to_string(i) + "]", errors_);
    if (p) out.push_back(*p); else good = false;
  }
  if (!good) return std::nullopt;
  return out;
}

void MapReader::Finish() {
  if (!valid_) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
    if (std::find(read_.begin(), read_.end(), key) == read_.end()) {
      std::string known;
      for (const auto& k : read_) known += (known.empty() ? "" : ", ") + k;
      errors_.push_back({PathOf(key), "unknown key '" + key + "' (expected: " + known + ")" + LineOf(kv.first)});
    }
  }
}

}  // namespace vfleet::config
