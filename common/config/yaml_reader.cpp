#include "common/config/yaml_reader.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/core/decimal.hpp"

namespace vfleet::config {

std::string LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line < 0 ? std::string() : " (line " + std::to_string(mark.line + 1) + ")";
}

namespace {

// Where each document of a stream starts, and whether it is nothing but a null: enough to count
// the documents and to see the parser stuck. yaml-cpp 0.7 (Debian 12's) returns another empty
// document at the same place for ever when a token is left it cannot place, e.g. a ',' after a
// block sequence (jbeder/yaml-cpp issue 1040, fixed upstream by pull request 1319), and its
// LoadAll then fills the memory; a stream is therefore walked here, not handed to LoadAll.
class DocumentStarts final : public YAML::EventHandler {
 public:
  struct Start {
    YAML::Mark mark;
    bool lone_null = false;
  };
  const std::vector<Start>& starts() const { return starts_; }

  void OnDocumentStart(const YAML::Mark&) override { first_ = true; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Note(mark, true); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Note(mark, false); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override {
    Note(mark, false);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    Note(mark, false);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    Note(mark, false);
  }
  void OnMapEnd() override {}

 private:
  void Note(const YAML::Mark& mark, bool null) {
    if (first_) starts_.push_back({mark, null});
    first_ = false;
  }
  std::vector<Start> starts_;
  bool first_ = false;
};

std::string Where(const YAML::Mark& mark) {
  return "line " + std::to_string(mark.line + 1) + ", column " + std::to_string(mark.column + 1);
}

}  // namespace

std::optional<YAML::Node> LoadText(const std::string& text, const std::string& name, Errors& errors) {
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts documents;
    while (parser.HandleNextDocument(documents)) {
      const auto& starts = documents.starts();
      const std::size_t n = starts.size();
      if (n >= 2 && starts[n - 1].lone_null && starts[n - 2].lone_null && starts[n - 1].mark.pos == starts[n - 2].mark.pos) {
        const auto at = static_cast<std::size_t>(starts[n - 1].mark.pos);
        errors.push_back({name, "not valid YAML: " + Where(starts[n - 1].mark) + ": unexpected '" +
                                    (at < text.size() ? text.substr(at, 1) : std::string()) + "'"});
        return std::nullopt;
      }
    }
    const std::size_t count = documents.starts().size();
    if (count > 1) {
      errors.push_back({name, "holds " + std::to_string(count) + " YAML documents, expected one"});
      return std::nullopt;
    }
    YAML::Node root = count == 0 ? YAML::Node() : YAML::Load(text);
    if (root.IsNull()) {
      errors.push_back({name, "empty: holds no YAML document"});
      return std::nullopt;
    }
    return root;
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp says only "bad file" for this.
    errors.push_back({name, "not valid YAML: " + Where(e.mark) + ": nested " + std::to_string(e.depth()) +
                                " levels deep, deeper than the YAML reader goes"});
    return std::nullopt;
  } catch (const YAML::Exception& e) {
    errors.push_back({name, "not valid YAML: " + Where(e.mark) + ": " + e.msg});
    return std::nullopt;
  }
}

std::optional<std::string> ReadTextFile(const std::string& path, Errors& errors) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    errors.push_back({path, "is a folder, not a file"});
    return std::nullopt;
  }
  // Opened without waiting: a named pipe that no one writes to reads as empty instead of holding
  // the program for ever in open(); then read as usual (a pipe with a writer waits for its data).
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    errors.push_back({path, std::string("cannot open file: ") + std::strerror(errno)});
    return std::nullopt;
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  // Read in blocks up to the bound, so that /dev/zero or a runaway pipe is refused, not swallowed.
  std::string text;
  char block[65536];
  for (;;) {
    const ssize_t n = ::read(fd, block, sizeof block);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      errors.push_back({path, std::string("cannot read file: ") + std::strerror(errno)});
      return std::nullopt;
    }
    if (n == 0) break;
    text.append(block, static_cast<std::size_t>(n));
    if (text.size() > kMaxTextFileBytes) {
      errors.push_back({path, "is larger than " + std::to_string(kMaxTextFileBytes >> 20) +
                                  " MiB: not a configuration file"});
      return std::nullopt;
    }
  }
  return text;
}

std::optional<YAML::Node> LoadFile(const std::string& path, Errors& errors) {
  auto text = ReadTextFile(path, errors);
  if (!text) return std::nullopt;
  return LoadText(*text, path, errors);
}

bool ReadYamlNumber(const YAML::Node& node, double& out, std::string* why) {
  // "?": a plain scalar with no tag; "!": a quoted one; a number may also carry YAML's own tags.
  const std::string& tag = node.IsScalar() ? node.Tag() : std::string();
  if (!node.IsScalar() || (tag != "?" && tag != "tag:yaml.org,2002:float" && tag != "tag:yaml.org,2002:int")) {
    return false;
  }
  const std::string& text = node.Scalar();
  for (const char* inf : {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"}) {
    if (text == inf) return out = HUGE_VAL, true;
  }
  for (const char* inf : {"-.inf", "-.Inf", "-.INF"}) {
    if (text == inf) return out = -HUGE_VAL, true;
  }
  if (text == ".nan" || text == ".NaN" || text == ".NAN") return out = std::nan(""), true;
  const std::optional<double> v = ParseDecimal(text, why);
  if (v) out = *v;
  return v.has_value();
}

bool ReadFiniteNumber(const YAML::Node& node, double& out, std::string* why) {
  return ReadYamlNumber(node, out, why) && std::isfinite(out);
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
  std::string why;
  if (!ReadFiniteNumber(n, v, &why)) {
    Fail(key, "expected a finite number, got '" + (n.IsScalar() ? n.Scalar() : std::string("a structure")) + "'" +
                  (why.empty() ? "" : " (" + why + ")") + LineOf(n));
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
