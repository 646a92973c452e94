#pragma once
// Field: a compiled, immutable vector field, cheap to copy and safe to share between threads.
// Compile() is the only way to make one, and it refuses whatever Validate() refuses, so a Field
// in hand is always whole: services swap a Field for another, never edit one.

#include <memory>

#include "common/core/result.hpp"
#include "common/field/node.hpp"
#include "common/field/spec.hpp"

namespace vfleet::field {

class Field {
 public:
  // The vector at p; allocation-free, never throws, finite wherever the paper's equations are
  // (singular points: common/field/atoms/singular.hpp).
  Vec2 Evaluate(const Vec2& p) const noexcept { return root_->Evaluate(p, EvalContext{}); }
  Vec2 Evaluate(const Vec2& p, const EvalContext& ctx) const noexcept { return root_->Evaluate(p, ctx); }

  // The spec this field was compiled from.
  const FieldSpec& spec() const noexcept { return *spec_; }

 private:
  friend Result<Field> Compile(const FieldSpec& spec);
  Field(std::shared_ptr<const FieldSpec> spec, std::shared_ptr<const Node> root)
      : spec_(std::move(spec)), root_(std::move(root)) {}

  std::shared_ptr<const FieldSpec> spec_;
  std::shared_ptr<const Node> root_;
};

Result<Field> Compile(const FieldSpec& spec);

}  // namespace vfleet::field
