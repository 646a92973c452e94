#include "common/field/spec.hpp"

#include <algorithm>

#include "common/field/kinds.hpp"

namespace vfleet::field {
namespace {

bool SameParams(const NodeParams& a, const NodeParams& b) {
  if (a.index() != b.index()) return false;
  return VisitKind(a, [&](const auto& ka, auto desc) {
    using K = std::decay_t<decltype(ka)>;
    const K& kb = std::get<K>(b);
    for (const auto& param : decltype(desc)::params) {
      if (!(ka.*param.member == kb.*param.member)) return false;
    }
    return true;
  });
}

// Compares the subtrees at ia in a and ib in b (the tables may number nodes differently).
bool SameSubtree(const FieldSpec& a, std::uint32_t ia, const FieldSpec& b, std::uint32_t ib) {
  if (ia >= a.nodes.size() || ib >= b.nodes.size()) return false;
  const SpecNode& na = a.nodes[ia];
  const SpecNode& nb = b.nodes[ib];
  if (!SameParams(na.params, nb.params) || na.children.size() != nb.children.size()) return false;
  for (std::size_t i = 0; i < na.children.size(); ++i) {
    // A child numbered at or before its parent would be a cycle: such tables are never equal.
    if (na.children[i] <= ia || nb.children[i] <= ib) return false;
    if (!SameSubtree(a, na.children[i], b, nb.children[i])) return false;
  }
  return true;
}

std::size_t DepthAt(const FieldSpec& spec, std::uint32_t index) {
  std::size_t deepest = 0;
  for (auto child : spec.nodes[index].children) {
    if (child > index && child < spec.nodes.size()) deepest = std::max(deepest, DepthAt(spec, child));
  }
  return deepest + 1;
}

}  // namespace

bool operator==(const FieldSpec& a, const FieldSpec& b) {
  if (a.nodes.empty() || b.nodes.empty()) return a.nodes.empty() && b.nodes.empty();
  return SameSubtree(a, 0, b, 0);
}

std::size_t Depth(const FieldSpec& spec) { return spec.nodes.empty() ? 0 : DepthAt(spec, 0); }

}  // namespace vfleet::field
