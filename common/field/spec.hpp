#pragma once
// FieldSpec: a field tree as plain data. A flat table of nodes, root first; every child index is
// greater than its parent's, so a spec can hold no cycle. It maps one-to-one onto the YAML text
// form (common/field/yaml_codec.hpp) and onto the wire's FieldTree.
//
// A spec is not yet a field: Validate() says what is wrong with it, and Compile() turns a valid
// one into an immutable, evaluable tree (common/field/field.hpp).

#include <cstdint>
#include <string_view>
#include <variant>
#include <vector>

namespace vfleet::field {

// Atoms in their canonical frame, exactly as the paper's equations (1)-(8).
struct AttractCircle { double rho = 0.0; double r0 = 0.0; };  // (1), rho in ]0,1], r0 > 0
struct Circular {};                                          // (2)
struct AttractLine {};                                       // (3)
struct GoX {};                                               // (4)
struct AttractPointLong {};                                  // (5)
struct AttractPointShort {};                                 // (6)
struct RepelPoint {};                                        // (7)
struct RepelLine {};                                         // (8), the text's reading

// Operations. Each has one child (`of`) except Add, which has two or more.
struct Add {};
struct Rotate { double deg = 0.0; };
struct Scale { double k = 1.0; };       // f'(p) = f(p / k): spatial enlargement
struct Gain { double g = 1.0; };        // f'(p) = g f(p): magnitude weight
struct Shift { double x = 0.0; double y = 0.0; };
struct Project { double wind_from_deg = 0.0; double half_angle_deg = 45.0; };

// Live nodes (beyond the paper): they read run-time data from the EvalContext.
// Every current contact within range_m as a repulsive point enlarged k times (magnitude k/d).
struct RepelContacts { double k = 0.0; double range_m = 0.0; };
// `project` with the measured wind's from-direction instead of a fixed one. With open_tack_s > 0,
// a vector inside the no-go zone goes to the tack whose course opens the closest approach to the
// contacts over the next open_tack_s seconds, not to the nearer edge; when both tacks meet a
// contact, to a beam reach (bearing away) on the better side. 0: the nearer edge, as `project`.
struct ProjectWind { double half_angle_deg = 45.0; double open_tack_s = 0.0; };
// The repel_contacts below predict: each moving contact also repels from where it will be at its
// closest approach, if that is within horizon_s.
struct PredictContacts { double horizon_s = 60.0; };
// The repel_contacts below follow the passing rules: a contact to keep clear of has its
// repulsion turned by deg to the give-way side.
struct Colregs { double deg = 45.0; };

// The order is part of the wire format (FieldNode.kind is the index): append, never reorder.
using NodeParams = std::variant<AttractCircle, Circular, AttractLine, GoX, AttractPointLong,
                                AttractPointShort, RepelPoint, RepelLine,  //
                                Add, Rotate, Scale, Gain, Shift, Project,  //
                                RepelContacts, ProjectWind, PredictContacts, Colregs>;

struct SpecNode {
  NodeParams params;
  std::vector<std::uint32_t> children;  // indices into FieldSpec::nodes
};

struct FieldSpec {
  std::vector<SpecNode> nodes;  // nodes[0] is the root
};

// The kind's name as written in the text format, e.g. "attract_circle".
std::string_view KindName(const NodeParams& params) noexcept;
std::string_view KindName(std::size_t variant_index) noexcept;
inline constexpr std::size_t kKindCount = std::variant_size_v<NodeParams>;


// Structural equality: same shape, same kinds, bit-equal parameters.
bool operator==(const FieldSpec& a, const FieldSpec& b);
inline bool operator!=(const FieldSpec& a, const FieldSpec& b) { return !(a == b); }

// Number of nodes and depth (a lone atom has depth 1).
std::size_t Depth(const FieldSpec& spec);

}  // namespace vfleet::field
