#pragma once
// Interpret(): evaluates a spec by walking its table directly, dispatching on each node's
// variant and recomputing every trigonometric constant at each call. It is the plain reading of
// the definitions, kept as the reference for tests and the baseline for benchmarks; services
// evaluate compiled Fields. The spec must be valid (Validate() returns no error).

#include "common/field/node.hpp"
#include "common/field/spec.hpp"
#include "common/field/vec2.hpp"

namespace vfleet::field {

Vec2 Interpret(const FieldSpec& spec, const Vec2& p, const EvalContext& ctx = {});

}  // namespace vfleet::field
