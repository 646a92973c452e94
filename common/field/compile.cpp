#include <vector>

#include "common/field/atoms/atoms.hpp"
#include "common/field/field.hpp"
#include "common/field/ops/add.hpp"
#include "common/field/ops/gain.hpp"
#include "common/field/ops/live.hpp"
#include "common/field/ops/project.hpp"
#include "common/field/ops/rotate.hpp"
#include "common/field/ops/scale.hpp"
#include "common/field/ops/shift.hpp"
#include "common/field/validate.hpp"

namespace vfleet::field {
namespace {

template <typename Atom>
class AtomNode final : public Node {
 public:
  explicit AtomNode(const Atom& atom) : atom_(atom) {}
  Vec2 Evaluate(const Vec2& p, const EvalContext&) const noexcept override {
    return EvaluateAtom(atom_, p);
  }

 private:
  Atom atom_;
};

class Builder {
 public:
  explicit Builder(const FieldSpec& spec) : spec_(spec) {}

  NodePtr Build(std::uint32_t index) const {
    const SpecNode& node = spec_.nodes[index];
    return std::visit([&](const auto& params) { return Make(params, node); }, node.params);
  }

 private:
  template <typename Atom>
  NodePtr Make(const Atom& atom, const SpecNode&) const {
    return std::make_unique<AtomNode<Atom>>(atom);
  }
  NodePtr Make(const Add&, const SpecNode& node) const {
    std::vector<NodePtr> children;
    children.reserve(node.children.size());
    for (auto child : node.children) children.push_back(Build(child));
    return std::make_unique<AddNode>(std::move(children));
  }
  NodePtr Make(const Rotate& op, const SpecNode& node) const {
    return std::make_unique<RotateNode>(op.deg, Build(node.children[0]));
  }
  NodePtr Make(const Scale& op, const SpecNode& node) const {
    return std::make_unique<ScaleNode>(op.k, Build(node.children[0]));
  }
  NodePtr Make(const Gain& op, const SpecNode& node) const {
    return std::make_unique<GainNode>(op.g, Build(node.children[0]));
  }
  NodePtr Make(const Shift& op, const SpecNode& node) const {
    return std::make_unique<ShiftNode>(op.x, op.y, Build(node.children[0]));
  }
  NodePtr Make(const Project& op, const SpecNode& node) const {
    return std::make_unique<ProjectNode>(op.wind_from_deg, op.half_angle_deg, Build(node.children[0]));
  }

  NodePtr Make(const RepelContacts& atom, const SpecNode&) const {
    return std::make_unique<RepelContactsNode>(atom);
  }
  NodePtr Make(const ProjectWind& op, const SpecNode& node) const {
    return std::make_unique<ProjectWindNode>(op.half_angle_deg, op.open_tack_s, Build(node.children[0]));
  }
  NodePtr Make(const PredictContacts& op, const SpecNode& node) const {
    return std::make_unique<PredictContactsNode>(op.horizon_s, Build(node.children[0]));
  }
  NodePtr Make(const Colregs& op, const SpecNode& node) const {
    return std::make_unique<ColregsNode>(op.deg, Build(node.children[0]));
  }

  const FieldSpec& spec_;
};

}  // namespace

Result<Field> Compile(const FieldSpec& spec) {
  Errors errors = Validate(spec);
  if (!errors.empty()) return errors;
  auto kept = std::make_shared<const FieldSpec>(spec);
  std::shared_ptr<const Node> root = Builder(*kept).Build(0);
  return Field(std::move(kept), std::move(root));
}

}  // namespace vfleet::field
