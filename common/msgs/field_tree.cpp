#include "common/msgs/field_tree.hpp"

#include <limits>

#include "common/field/kinds.hpp"
#include "common/field/validate.hpp"

namespace vfleet::msgs {
namespace {

template <std::size_t... I>
field::NodeParams DefaultOfIndex(std::size_t index, std::index_sequence<I...>) {
  field::NodeParams out;
  ((index == I ? (out = std::variant_alternative_t<I, field::NodeParams>{}, 0) : 0), ...);
  return out;
}

}  // namespace

FieldTree ToWire(const field::FieldSpec& spec) {
  FieldTree tree;
  tree.nodes.reserve(spec.nodes.size());
  for (const auto& node : spec.nodes) {
    FieldNode wire;
    wire.kind = static_cast<std::uint8_t>(node.params.index());
    wire.a = field::GetParam(node.params, 0);
    wire.b = field::GetParam(node.params, 1);
    for (auto child : node.children) wire.children.push_back(static_cast<std::uint16_t>(child));
    tree.nodes.push_back(std::move(wire));
  }
  return tree;
}

Result<field::FieldSpec> FromWire(const FieldTree& tree, const std::string& where) {
  field::FieldSpec spec;
  Errors errors;
  const std::string prefix = where.empty() ? std::string() : where + ".";
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const FieldNode& wire = tree.nodes[i];
    if (wire.kind >= field::kKindCount) {
      errors.push_back({prefix + "nodes[" + std::to_string(i) + "].kind",
                        "unknown kind " + std::to_string(wire.kind)});
      continue;
    }
    field::SpecNode node{DefaultOfIndex(wire.kind, std::make_index_sequence<field::kKindCount>{}), {}};
    field::SetParam(node.params, 0, wire.a);
    field::SetParam(node.params, 1, wire.b);
    for (auto child : wire.children) node.children.push_back(child);
    spec.nodes.push_back(std::move(node));
  }
  if (!errors.empty()) return errors;
  for (auto e : field::Validate(spec)) {
    e.where = e.where == field::kRootPath ? prefix + "field" : prefix + "field." + e.where;
    errors.push_back(std::move(e));
  }
  if (!errors.empty()) return errors;
  return spec;
}

}  // namespace vfleet::msgs
