#include "common/field/yaml_codec.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

#include "common/config/yaml_reader.hpp"
#include "common/field/kinds.hpp"
#include "common/field/validate.hpp"

namespace vfleet::field {
namespace {

std::string LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return std::string();
  return " (line " + std::to_string(mark.line + 1) + ")";
}

std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Scalar:
      return node.Tag() == "!" ? "the string \"" + node.Scalar() + "\"" : "'" + node.Scalar() + "'";
    case YAML::NodeType::Undefined: return "nothing";
  }
  return "?";
}

// A parameter's number: config::ReadYamlNumber's, non-finite ones included (validation names
// them: "must be finite").
bool ReadNumber(const YAML::Node& node, double& out, std::string& why) {
  return config::ReadYamlNumber(node, out, &why);
}

class Parser {
 public:
  explicit Parser(Errors& errors, const std::vector<std::string>* variables = nullptr)
      : errors_(errors), variables_(variables) {}
  std::vector<ParamRef> TakeRefs() { return std::move(refs_); }

  // Appends the subtree at `node` (pre-order) and returns its index, or -1 where it is unusable.
  long Parse(const YAML::Node& node, const std::string& path, std::size_t depth) {
    if (depth > kMaxDepth) {
      Fail(path, "tree deeper than " + std::to_string(kMaxDepth) + " levels", node);
      return -1;
    }
    if (spec_.nodes.size() >= kMaxNodes) {
      if (!too_many_reported_) Fail(path, "tree has more than " + std::to_string(kMaxNodes) + " nodes", node);
      too_many_reported_ = true;
      return -1;
    }
    switch (node.Type()) {
      case YAML::NodeType::Scalar: return ParseNamed(node, node.Scalar(), YAML::Node(), path, depth);
      case YAML::NodeType::Map: {
        if (node.size() != 1) {
          std::string keys;
          for (const auto& kv : node) keys += (keys.empty() ? "'" : ", '") + kv.first.Scalar() + "'";
          Fail(path, "a node is a map of exactly one key (its kind), got " +
                         std::to_string(node.size()) + " keys: " + keys, node);
          return -1;
        }
        const auto kv = *node.begin();
        if (!kv.first.IsScalar()) {
          Fail(path, "a node's key must be a kind name, got " + Describe(kv.first), node);
          return -1;
        }
        return ParseNamed(node, kv.first.Scalar(), kv.second, path, depth);
      }
      default:
        Fail(path, "expected a field node (a kind name or a map of one kind), got " + Describe(node), node);
        return -1;
    }
  }

  FieldSpec Take() { return std::move(spec_); }

 private:
  void Fail(const std::string& path, const std::string& message, const YAML::Node& at) {
    errors_.push_back({path, message + LineOf(at)});
  }

  long ParseNamed(const YAML::Node& node, const std::string& name, const YAML::Node& body,
                  const std::string& path, std::size_t depth) {
    std::optional<NodeParams> params = NodeParamsForName(name);
    if (!params) {
      Fail(path, "unknown field '" + name + "' (known: " + std::string(AllKindNames()) + ")", node);
      return -1;
    }
    const auto index = static_cast<long>(spec_.nodes.size());
    spec_.nodes.push_back(SpecNode{*params, {}});
    const std::size_t errors_before = errors_.size();
    std::vector<std::uint32_t> children;
    if (ArityOf(*params) == Arity::kTwoOrMore) {
      children = ParseList(node, name, body, path, depth);
    } else {
      children = ParseBody(node, name, body, path, depth, *params, static_cast<std::uint32_t>(index));
    }
    spec_.nodes[static_cast<std::size_t>(index)].params = *params;
    spec_.nodes[static_cast<std::size_t>(index)].children = children;
    // A node whose subtree is in error still has its own parameters checked, unless they are in
    // error themselves (a missing or unreadable one would be reported twice); its arity is not
    // (a child that failed to parse is no child).
    bool own_errors = false;
    const std::string child_prefix = ChildPath(path, name, 0, false);
    for (std::size_t i = errors_before; i < errors_.size(); ++i) {
      own_errors = own_errors || errors_[i].where.rfind(child_prefix, 0) != 0;
    }
    const std::size_t checked_from = errors_.size();
    if (errors_.size() == errors_before) {
      CheckNode(spec_.nodes[static_cast<std::size_t>(index)], path, errors_);
    } else if (!own_errors && ArityOf(*params) == Arity::kOne) {
      CheckParams(spec_.nodes[static_cast<std::size_t>(index)], path, errors_);
    }
    for (std::size_t i = checked_from; i < errors_.size(); ++i) errors_[i].message += LineOf(node);
    return index;
  }

  std::vector<std::uint32_t> ParseList(const YAML::Node& node, const std::string& name,
                                       const YAML::Node& body, const std::string& path,
                                       std::size_t depth) {
    std::vector<std::uint32_t> children;
    if (!body.IsSequence()) {
      Fail(path, name + " takes a list of two or more nodes, got " + Describe(body), node);
      return children;
    }
    for (std::size_t i = 0; i < body.size(); ++i) {
      const long child = Parse(body[i], ChildPath(path, name, i, true), depth + 1);
      if (child >= 0) children.push_back(static_cast<std::uint32_t>(child));
    }
    return children;
  }

  std::vector<std::uint32_t> ParseBody(const YAML::Node& node, const std::string& name,
                                       const YAML::Node& body, const std::string& path,
                                       std::size_t depth, NodeParams& params, std::uint32_t self) {
    std::vector<std::uint32_t> children;
    const bool wants_child = ArityOf(params) == Arity::kOne;
    if (body.IsNull() || !body.IsDefined()) {
      if (wants_child) Fail(path, name + " needs its parameters and its child under 'of'", node);
      ReportMissing(node, name, path, params, {});
      return children;
    }
    if (!body.IsMap()) {
      Fail(path, name + " takes a map of parameters, got " + Describe(body), node);
      return children;
    }
    std::set<std::string> seen;
    VisitKind(params, [&](auto& kind, auto desc) {
      for (const auto& kv : body) {
        const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
        if (!seen.insert(key).second) {
          Fail(ParamPath(path, name, key), "duplicate key '" + key + "'", kv.first);
          continue;
        }
        if (wants_child && key == "of") {
          const long child = Parse(kv.second, ChildPath(path, name, 0, false), depth + 1);
          if (child >= 0) children.push_back(static_cast<std::uint32_t>(child));
          continue;
        }
        const auto* param = FindParam(decltype(desc)::params, key);
        if (!param) {
          Fail(ParamPath(path, name, key),
               "unknown parameter '" + key + "' (" + name + " takes " +
                   ParamList(decltype(desc)::params, wants_child) + ")", kv.first);
          continue;
        }
        double value = 0.0;
        if (variables_ && kv.second.IsScalar() && kv.second.Tag() != "!" &&
            !kv.second.Scalar().empty() && kv.second.Scalar()[0] == '$') {
          const std::string variable = kv.second.Scalar().substr(1);
          if (std::find(variables_->begin(), variables_->end(), variable) == variables_->end()) {
            Fail(ParamPath(path, name, key), "'$" + variable + "' is not bound by this phase", kv.second);
            continue;
          }
          const auto index = static_cast<std::size_t>(param - decltype(desc)::params.data());
          kind.*(param->member) = PlaceholderValue(NodeParams(kind), index);
          refs_.push_back({variable, self, static_cast<std::uint8_t>(index)});
          continue;
        }
        std::string why;
        if (!ReadNumber(kv.second, value, why)) {
          Fail(ParamPath(path, name, key),
               "expected a number, got " + Describe(kv.second) + (why.empty() ? "" : " (" + why + ")"), kv.second);
          continue;
        }
        kind.*(param->member) = value;
      }
    });
    if (wants_child && !seen.count("of")) Fail(path, name + " needs its child under 'of'", node);
    ReportMissing(node, name, path, params, seen);
    return children;
  }

  template <typename Array>
  static auto FindParam(const Array& params, const std::string& key) -> const typename Array::value_type* {
    for (const auto& p : params) {
      if (p.name == key) return &p;
    }
    return nullptr;
  }

  template <typename Array>
  static std::string ParamList(const Array& params, bool with_child) {
    std::string out;
    for (const auto& p : params) out += (out.empty() ? "" : ", ") + std::string(p.name);
    if (with_child) out += out.empty() ? "of" : ", of";
    return out.empty() ? "no parameters" : out;
  }

  void ReportMissing(const YAML::Node& node, const std::string& name, const std::string& path,
                     const NodeParams& params, const std::set<std::string>& seen) {
    VisitKind(params, [&](const auto&, auto desc) {
      for (const auto& p : decltype(desc)::params) {
        if (!p.default_value && !seen.count(std::string(p.name))) {
          Fail(ParamPath(path, name, p.name), "missing parameter '" + std::string(p.name) + "'", node);
        }
      }
    });
  }

  Errors& errors_;
  const std::vector<std::string>* variables_;
  std::vector<ParamRef> refs_;
  FieldSpec spec_;
  bool too_many_reported_ = false;
};

void Emit(YAML::Emitter& out, const FieldSpec& spec, std::uint32_t index) {
  const SpecNode& node = spec.nodes[index];
  const std::string name(KindName(node.params));
  const Arity arity = ArityOf(node.params);
  if (arity == Arity::kTwoOrMore) {
    out << YAML::BeginMap << YAML::Key << name << YAML::Value << YAML::BeginSeq;
    for (auto child : node.children) Emit(out, spec, child);
    out << YAML::EndSeq << YAML::EndMap;
    return;
  }
  const bool has_params = VisitKind(node.params, [](const auto&, auto desc) {
    return !decltype(desc)::params.empty();
  });
  if (arity == Arity::kAtom && !has_params) {
    out << name;
    return;
  }
  out << YAML::BeginMap << YAML::Key << name << YAML::Value << YAML::BeginMap;
  VisitKind(node.params, [&](const auto& kind, auto desc) {
    for (const auto& p : decltype(desc)::params) {
      out << YAML::Key << std::string(p.name) << YAML::Value << FormatNumber(kind.*p.member);
    }
  });
  if (arity == Arity::kOne) {
    out << YAML::Key << "of" << YAML::Value;
    Emit(out, spec, node.children.at(0));
  }
  out << YAML::EndMap << YAML::EndMap;
}

}  // namespace

Result<FieldSpec> ParseFieldNode(const YAML::Node& node, const std::string& where) {
  Errors errors;
  Parser parser(errors);
  try {
    parser.Parse(node, where.empty() ? kRootPath : where, 1);
  } catch (const YAML::Exception& e) {  // e.g. a conversion yaml-cpp refuses
    errors.push_back({where.empty() ? kRootPath : where, e.what()});
  }
  if (!errors.empty()) return errors;
  return parser.Take();
}

Result<ParsedField> ParseFieldNodeWithVariables(const YAML::Node& node, const std::string& where,
                                                const std::vector<std::string>& variables) {
  Errors errors;
  Parser parser(errors, &variables);
  try {
    parser.Parse(node, where.empty() ? kRootPath : where, 1);
  } catch (const YAML::Exception& e) {
    errors.push_back({where.empty() ? kRootPath : where, e.what()});
  }
  if (!errors.empty()) return errors;
  std::vector<ParamRef> refs = parser.TakeRefs();
  return ParsedField{parser.Take(), std::move(refs)};
}

Result<FieldSpec> ParseFieldYaml(std::string_view text) {
  Errors errors;
  auto root = config::LoadText(std::string(text), "(document)", errors);
  if (!root) return errors;
  return ParseFieldNode(*root, "");
}

Result<FieldSpec> ParseFieldYamlFile(const std::string& path) {
  Errors errors;
  auto text = config::ReadTextFile(path, errors);
  if (!text) return errors;
  Result<FieldSpec> parsed = ParseFieldYaml(*text);
  if (parsed.ok()) return parsed;
  errors = parsed.errors();
  InFile(errors, path);
  return errors;
}

std::string PrintFieldYaml(const FieldSpec& spec) {
  YAML::Emitter out;
  out.SetIndent(2);
  Emit(out, spec, 0);
  return std::string(out.c_str()) + "\n";
}

std::string PrintFieldYamlFlow(const FieldSpec& spec) {
  YAML::Emitter out;
  out << YAML::Flow;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  Emit(out, spec, 0);
  return out.c_str();
}

}  // namespace vfleet::field
