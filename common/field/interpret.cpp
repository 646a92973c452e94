#include "common/field/interpret.hpp"

#include "common/field/atoms/atoms.hpp"
#include "common/field/ops/live.hpp"
#include "common/field/ops/project.hpp"
#include "common/field/ops/rotate.hpp"

namespace vfleet::field {
namespace {

struct Interpreter {
  const FieldSpec& spec;
  const EvalContext& ctx;

  Vec2 At(std::uint32_t index, const Vec2& p) const {
    const SpecNode& node = spec.nodes[index];
    return std::visit([&](const auto& params) { return Apply(params, node, p); }, node.params);
  }

  template <typename Atom>
  Vec2 Apply(const Atom& atom, const SpecNode&, const Vec2& p) const { return EvaluateAtom(atom, p); }
  Vec2 Apply(const Add&, const SpecNode& node, const Vec2& p) const {
    Vec2 sum = At(node.children[0], p);
    for (std::size_t i = 1; i < node.children.size(); ++i) sum += At(node.children[i], p);
    return sum;
  }
  Vec2 Apply(const Rotate& op, const SpecNode& node, const Vec2& p) const {
    const Rotation r(op.deg);
    return r.Forward(At(node.children[0], r.Inverse(p)));
  }
  Vec2 Apply(const Scale& op, const SpecNode& node, const Vec2& p) const {
    return At(node.children[0], p / op.k);
  }
  Vec2 Apply(const Gain& op, const SpecNode& node, const Vec2& p) const {
    return op.g * At(node.children[0], p);
  }
  Vec2 Apply(const Shift& op, const SpecNode& node, const Vec2& p) const {
    return At(node.children[0], p - Vec2(op.x, op.y));
  }
  Vec2 Apply(const Project& op, const SpecNode& node, const Vec2& p) const {
    return NoGoCone(op.wind_from_deg, op.half_angle_deg).Project(At(node.children[0], p));
  }
  Vec2 Apply(const RepelContacts& op, const SpecNode&, const Vec2& p) const {
    return RepelFromContacts(op.k, op.range_m, p, ctx);
  }
  Vec2 Apply(const ProjectWind& op, const SpecNode& node, const Vec2& p) const {
    return ProjectOnMeasuredWind(op.half_angle_deg, op.open_tack_s, p, At(node.children[0], p), ctx);
  }
  Vec2 Apply(const PredictContacts& op, const SpecNode& node, const Vec2& p) const {
    return Interpreter{spec, With(ctx, &EvalContext::horizon_s, op.horizon_s)}.At(node.children[0], p);
  }
  Vec2 Apply(const Colregs& op, const SpecNode& node, const Vec2& p) const {
    return Interpreter{spec, With(ctx, &EvalContext::give_way_deg, op.deg)}.At(node.children[0], p);
  }
};

}  // namespace

Vec2 Interpret(const FieldSpec& spec, const Vec2& p, const EvalContext& ctx) {
  return Interpreter{spec, ctx}.At(0, p);
}

}  // namespace vfleet::field
