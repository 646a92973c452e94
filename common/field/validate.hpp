#pragma once
// Validate(spec): every problem of a spec, each with the path of the node it concerns, e.g.
// "add[1].rotate.deg: must be finite, got nan". An empty list means Compile() will accept it.

#include <cstddef>
#include <string>

#include "common/core/error.hpp"
#include "common/field/spec.hpp"

namespace vfleet::field {

// Limits that keep evaluation bounded (and match the wire's FieldTree bound).
inline constexpr std::size_t kMaxNodes = 1024;
inline constexpr std::size_t kMaxDepth = 64;

Errors Validate(const FieldSpec& spec);

// The checks on one node (arity, parameter ranges) given its path. Shared by Validate() and the
// YAML parser, so that both say the same thing about the same mistake.
void CheckNode(const SpecNode& node, const std::string& path, Errors& out);
// The parameter ranges alone (CheckNode without the arity): for a node whose child is in error.
void CheckParams(const SpecNode& node, const std::string& path, Errors& out);

// Paths as the text format spells them. The root is "(root)"; the child i of an add at P is
// "P.add[i]"; the child of an operation `op` at P is "P.op.of"; a parameter is "P.kind.name"
// (leading dots dropped).
std::string ChildPath(const std::string& parent, std::string_view kind, std::size_t child_index,
                      bool is_list);
std::string ParamPath(const std::string& node, std::string_view kind, std::string_view param);
inline const char* kRootPath = "(root)";

// "1.5", "-30", "1e-09": the shortest text that reads back as the same double.
std::string FormatNumber(double v);

}  // namespace vfleet::field
