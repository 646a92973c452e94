#pragma once
// The field tree's text form (docs/conventions.md), YAML or JSON:
//   circular                                     an atom by name
//   {attract_circle: {rho: 0.5, r0: 1.0}}        an atom with parameters
//   {rotate: {deg: 30, of: NODE}}                an operation with its child under `of`
//   {add: [NODE, NODE, ...]}                     two or more nodes added (a left fold)
//
// ParseFieldYaml accepts only valid trees: every problem is reported, each with its node path and
// line. Unknown keys, duplicate keys, quoted numbers and non-finite values are errors.
// PrintFieldYaml gives the canonical form: block style, parameters in a fixed order, defaults
// written out, numbers in their shortest exact form, so Parse(Print(s)) == s.

#include <string>
#include <string_view>
#include <vector>

#include "common/core/result.hpp"
#include "common/field/spec.hpp"

namespace YAML {
class Node;
}

namespace vfleet::field {

Result<FieldSpec> ParseFieldYaml(std::string_view text);
Result<FieldSpec> ParseFieldYamlFile(const std::string& path);

// For trees embedded in a larger YAML document (missions, scenarios): `where` prefixes every path.
Result<FieldSpec> ParseFieldNode(const YAML::Node& node, const std::string& where);

// Missions may write a parameter as `$name`, a value computed when its phase starts. Such a
// parameter is set to a placeholder inside its range and reported as a ParamRef; a `$name`
// not in `variables` is an error.
struct ParamRef {
  std::string variable;
  std::uint32_t node = 0;
  std::uint8_t param = 0;
};
struct ParsedField {
  FieldSpec spec;
  std::vector<ParamRef> refs;
};
Result<ParsedField> ParseFieldNodeWithVariables(const YAML::Node& node, const std::string& where,
                                                const std::vector<std::string>& variables);

std::string PrintFieldYaml(const FieldSpec& spec);
// One line, flow style, e.g. "{add: [attract_line, go_x]}": for titles and logs.
std::string PrintFieldYamlFlow(const FieldSpec& spec);

}  // namespace vfleet::field
