#pragma once
// FieldSpec <-> the wire's FieldTree. FromWire treats the tree as untrusted: a kind index out
// of range, a child index that does not fit, or any Validate() error is refused with its path.

#include <string>

#include "common/core/result.hpp"
#include "common/field/spec.hpp"
#include "common/msgs/messages.hpp"

namespace vfleet::msgs {

FieldTree ToWire(const field::FieldSpec& spec);
Result<field::FieldSpec> FromWire(const FieldTree& tree, const std::string& where);

}  // namespace vfleet::msgs
