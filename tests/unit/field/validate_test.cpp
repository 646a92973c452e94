// Validate() on spec tables that no text could produce (as they may come over the wire).
#include <catch2/catch.hpp>

#include "common/field/validate.hpp"
#include "tests/unit/field/field_test_support.hpp"

namespace vfleet::field::test {
namespace {

bool Mentions(const Errors& errors, const std::string& where, const std::string& fragment) {
  for (const auto& e : errors) {
    if (e.where == where && e.message.find(fragment) != std::string::npos) return true;
  }
  return false;
}

TEST_CASE("Validate refuses tables that break the tree's shape", "[field][validate]") {
  SECTION("empty") { CHECK(Mentions(Validate(FieldSpec{}), "(root)", "empty tree")); }
  SECTION("a child numbered before its parent (a possible cycle)") {
    FieldSpec s{{{Add{}, {1, 0}}, {GoX{}, {}}}};
    CHECK(Mentions(Validate(s), "add[1]", "must lie after its parent"));
  }
  SECTION("a child index past the end") {
    FieldSpec s{{{Rotate{10}, {5}}, {GoX{}, {}}}};
    CHECK(Mentions(Validate(s), "rotate.of", "before the end of the table"));
  }
  SECTION("a node shared by two parents") {
    FieldSpec s{{{Add{}, {1, 1}}, {GoX{}, {}}}};
    CHECK(Mentions(Validate(s), "add[1]", "more than one parent"));
  }
  SECTION("a node nobody points to") {
    FieldSpec s{{{Gain{2}, {1}}, {GoX{}, {}}, {Circular{}, {}}}};
    CHECK(Mentions(Validate(s), "node 2", "not reachable"));
  }
  SECTION("an atom with children, an operation without") {
    FieldSpec s{{{Add{}, {1, 2}}, {GoX{}, {2}}, {Scale{2}, {}}}};
    const Errors e = Validate(s);
    CHECK_FALSE(e.empty());
    FieldSpec t{{{Scale{2}, {}}}};
    CHECK(Mentions(Validate(t), "(root)", "exactly one child, got 0"));
  }
  SECTION("Compile refuses what Validate refuses") {
    FieldSpec s{{{Scale{-1}, {1}}, {GoX{}, {}}}};
    const Result<Field> f = Compile(s);
    REQUIRE_FALSE(f.ok());
    CHECK(f.errors().front().where == "scale.k");
  }
}

TEST_CASE("a compiled field keeps its own copy of the spec", "[field][compile]") {
  FieldSpec s{{{Gain{2}, {1}}, {GoX{}, {}}}};
  const Result<Field> f = Compile(s);
  REQUIRE(f.ok());
  s.nodes[0].params = Gain{-5};
  CHECK(f->Evaluate({0, 0}) == Vec2(20, 0));
  CHECK(std::get<Gain>(f->spec().nodes[0].params).g == 2);
}

}  // namespace
}  // namespace vfleet::field::test
