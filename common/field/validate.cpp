#include "common/field/validate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "common/field/kinds.hpp"

namespace vfleet::field {
namespace {

std::string Prefix(const std::string& path) { return path == kRootPath ? std::string() : path + "."; }

std::string ArityText(Arity arity) {
  switch (arity) {
    case Arity::kAtom: return "no children";
    case Arity::kOne: return "exactly one child";
    case Arity::kTwoOrMore: return "two or more children";
  }
  return "?";
}

bool ArityAccepts(Arity arity, std::size_t n) {
  switch (arity) {
    case Arity::kAtom: return n == 0;
    case Arity::kOne: return n == 1;
    case Arity::kTwoOrMore: return n >= 2;
  }
  return false;
}

struct Walker {
  const FieldSpec& spec;
  Errors& errors;
  std::vector<int> parents;  // number of parents of each node

  void Walk(std::uint32_t index, const std::string& path, std::size_t depth) {
    const SpecNode& node = spec.nodes[index];
    if (depth > kMaxDepth) {
      errors.push_back({path, "tree deeper than " + std::to_string(kMaxDepth) + " levels"});
      return;
    }
    CheckNode(node, path, errors);
    const std::string_view kind = KindName(node.params);
    const bool is_list = ArityOf(node.params) == Arity::kTwoOrMore;
    for (std::size_t i = 0; i < node.children.size(); ++i) {
      const std::uint32_t child = node.children[i];
      const std::string child_path = ChildPath(path, kind, i, is_list);
      if (child <= index || child >= spec.nodes.size()) {
        errors.push_back({child_path, "child index " + std::to_string(child) +
                                          " must lie after its parent (" + std::to_string(index) +
                                          ") and before the end of the table (" +
                                          std::to_string(spec.nodes.size()) + ")"});
        continue;
      }
      if (++parents[child] > 1) {
        errors.push_back({child_path, "node " + std::to_string(child) + " has more than one parent"});
        continue;
      }
      Walk(child, child_path, depth + 1);
    }
  }
};

}  // namespace

std::string ChildPath(const std::string& parent, std::string_view kind, std::size_t child_index,
                      bool is_list) {
  std::string out = Prefix(parent);
  out += kind;
  out += is_list ? "[" + std::to_string(child_index) + "]" : std::string(".of");
  return out;
}

std::string ParamPath(const std::string& node, std::string_view kind, std::string_view param) {
  std::string out = Prefix(node);
  out += kind;
  out += '.';
  out += param;
  return out;
}

std::string FormatNumber(double v) {
  char buf[48];
  int precision = 1;
  for (; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  // %g switches to an exponent early ("3e+01" for 30): write ordinary magnitudes in fixed
  // notation with the same significant digits.
  if (std::isfinite(v) && v != 0.0) {
    const int exponent = static_cast<int>(std::floor(std::log10(std::abs(v))));
    if (exponent >= -5 && exponent < 16) {
      char fixed[48];
      std::snprintf(fixed, sizeof fixed, "%.*f", std::max(0, precision - 1 - exponent), v);
      if (std::strtod(fixed, nullptr) == v) return fixed;
    }
  }
  return buf;
}

void CheckNode(const SpecNode& node, const std::string& path, Errors& out) {
  const Arity arity = ArityOf(node.params);
  if (!ArityAccepts(arity, node.children.size())) {
    out.push_back({path, std::string(KindName(node.params)) + " takes " + ArityText(arity) + ", got " +
                             std::to_string(node.children.size())});
  }
  CheckParams(node, path, out);
}

void CheckParams(const SpecNode& node, const std::string& path, Errors& out) {
  const std::string_view kind = KindName(node.params);
  VisitKind(node.params, [&](const auto& params, auto desc) {
    for (const auto& param : decltype(desc)::params) {
      const double v = params.*param.member;
      if (!InRange(param.range, v)) {
        out.push_back({ParamPath(path, kind, param.name),
                       "must be " + std::string(RangeText(param.range)) + ", got " + FormatNumber(v)});
      }
    }
  });
}

Errors Validate(const FieldSpec& spec) {
  Errors errors;
  if (spec.nodes.empty()) {
    errors.push_back({kRootPath, "empty tree: no root node"});
    return errors;
  }
  if (spec.nodes.size() > kMaxNodes) {
    errors.push_back({kRootPath, "tree has " + std::to_string(spec.nodes.size()) +
                                     " nodes, more than the limit of " + std::to_string(kMaxNodes)});
    return errors;
  }
  Walker walker{spec, errors, std::vector<int>(spec.nodes.size(), 0)};
  walker.Walk(0, kRootPath, 1);
  for (std::size_t i = 1; i < spec.nodes.size(); ++i) {
    if (walker.parents[i] == 0) {
      errors.push_back({"node " + std::to_string(i), "not reachable from the root"});
    }
  }
  return errors;
}

}  // namespace vfleet::field
