#include "common/mission/mission_digest.hpp"

#include <string>

#include "common/field/kinds.hpp"

namespace vfleet::mission {
namespace {

class Fnv {
 public:
  void Bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      hash_ ^= p[i];
      hash_ *= 1099511628211ULL;
    }
  }
  void Number(double v) { Bytes(&v, sizeof v); }
  void Integer(std::uint64_t v) { Bytes(&v, sizeof v); }
  // Its length first, so that "ab" + "c" and "a" + "bc" differ.
  void Text(const std::string& s) {
    Integer(s.size());
    Bytes(s.data(), s.size());
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

}  // namespace

std::uint64_t MissionDigest(const MissionSpec& m) {
  Fnv h;
  h.Text(m.name);
  h.Integer(m.phases.size());
  for (const auto& p : m.phases) {
    h.Text(p.name);
    h.Integer(p.stop_motor);
    h.Integer(p.field.nodes.size());
    for (const auto& n : p.field.nodes) {
      h.Integer(n.params.index());
      for (std::size_t i = 0; i < field::ParamCount(n.params); ++i) h.Number(field::GetParam(n.params, i));
      h.Integer(n.children.size());
      for (auto c : n.children) h.Integer(c);
    }
    h.Integer(p.transitions.size());
    for (const auto& t : p.transitions) {
      h.Integer(static_cast<std::uint64_t>(t.condition));
      for (double v : {t.x, t.y, t.radius_m, t.distance_m, t.seconds}) h.Number(v);
      h.Integer(t.polygon.size());
      for (const auto& v : t.polygon) {
        h.Number(v.x);
        h.Number(v.y);
      }
      h.Text(t.contact_id);
      h.Text(t.command);
      h.Text(t.target_phase);
      h.Integer(t.stop_motor);
    }
    h.Integer(p.bindings.size());
    for (const auto& b : p.bindings) {
      h.Text(b.name);
      h.Integer(static_cast<std::uint64_t>(b.kind));
      h.Text(b.contact_id);
      h.Number(b.offset_deg);
      h.Integer(b.node);
      h.Integer(b.param);
    }
  }
  h.Integer(m.failsafes.size());
  for (const auto& f : m.failsafes) {
    h.Integer(static_cast<std::uint64_t>(f.trigger));
    h.Number(f.after_s);
    h.Integer(static_cast<std::uint64_t>(f.action));
    h.Text(f.phase);
    h.Integer(f.resume);
  }
  return h.value();
}

}  // namespace vfleet::mission
