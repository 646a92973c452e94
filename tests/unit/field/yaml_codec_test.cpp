// The text format: canonical printing, round trips, and rejection of malformed trees with the
// path of the node at fault.
#include <catch2/catch.hpp>

#include <dirent.h>

#include <fstream>
#include <sstream>

#include "common/field/validate.hpp"
#include "tests/unit/field/field_test_support.hpp"

namespace vfleet::field::test {
namespace {

TEST_CASE("the canonical form writes every parameter, defaults included, in a fixed order", "[field][yaml]") {
  const Result<FieldSpec> spec = ParseFieldYaml("{shift: {of: {project: {wind_from_deg: 90, of: go_x}}}}");
  REQUIRE(spec.ok());
  CHECK(PrintFieldYaml(*spec) ==
        "shift:\n"
        "  x: 0\n"
        "  y: 0\n"
        "  of:\n"
        "    project:\n"
        "      wind_from_deg: 90\n"
        "      half_angle_deg: 45\n"
        "      of: go_x\n");
  CHECK(PrintFieldYamlFlow(*spec) ==
        "{shift: {x: 0, y: 0, of: {project: {wind_from_deg: 90, half_angle_deg: 45, of: go_x}}}}");
}

TEST_CASE("numbers print in their shortest exact form", "[field][yaml]") {
  CHECK(FormatNumber(30) == "30");
  CHECK(FormatNumber(0.1) == "0.1");
  CHECK(FormatNumber(-2.5e-7) == "-2.5e-07");
  CHECK(FormatNumber(1e20) == "1e+20");
  CHECK(FormatNumber(1.0 / 3.0) == "0.3333333333333333");
  CHECK(std::strtod(FormatNumber(1.0 / 3.0).c_str(), nullptr) == 1.0 / 3.0);
}

TEST_CASE("JSON is accepted, since it is YAML", "[field][yaml]") {
  const Result<FieldSpec> json = ParseFieldYaml(R"({"add": [{"rotate": {"deg": 30, "of": "go_x"}}, "circular"]})");
  const Result<FieldSpec> yaml = ParseFieldYaml("add: [{rotate: {deg: 30, of: go_x}}, circular]");
  REQUIRE(json.ok());
  REQUIRE(yaml.ok());
  CHECK(*json == *yaml);
}

TEST_CASE("atoms without parameters may be written as a bare name, null or an empty map", "[field][yaml]") {
  const Result<FieldSpec> a = ParseFieldYaml("circular");
  const Result<FieldSpec> b = ParseFieldYaml("{circular: }");
  const Result<FieldSpec> c = ParseFieldYaml("{circular: {}}");
  REQUIRE((a.ok() && b.ok() && c.ok()));
  CHECK(*a == *b);
  CHECK(*a == *c);
}

TEST_CASE("print then parse gives an equal spec, for random trees", "[field][yaml][roundtrip]") {
  RandomTrees trees(1);
  for (int i = 0; i < 300; ++i) {
    const FieldSpec spec = trees.Make(5);
    const std::string text = PrintFieldYaml(spec);
    const Result<FieldSpec> back = ParseFieldYaml(text);
    INFO(text);
    REQUIRE(back.ok());
    CHECK(*back == spec);
    CHECK(PrintFieldYaml(*back) == text);
    const Result<FieldSpec> flow = ParseFieldYaml(PrintFieldYamlFlow(spec));
    REQUIRE(flow.ok());
    CHECK(*flow == spec);
  }
}

TEST_CASE("every example tree in deploy/examples/fields parses, validates and round-trips", "[field][yaml][examples]") {
  const std::string dir = std::string(VFLEET_SOURCE_DIR) + "/deploy/examples/fields";
  DIR* d = opendir(dir.c_str());
  REQUIRE(d != nullptr);
  int count = 0;
  while (dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    if (name.size() < 6 || name.substr(name.size() - 5) != ".yaml") continue;
    INFO(name);
    const Result<FieldSpec> spec = ParseFieldYamlFile(dir + "/" + name);
    if (!spec) FAIL(ToString(spec.errors()));
    const Result<FieldSpec> back = ParseFieldYaml(PrintFieldYaml(*spec));
    REQUIRE(back.ok());
    CHECK(*back == *spec);
    CHECK(Compile(*spec).ok());
    ++count;
  }
  closedir(d);
  CHECK(count >= 12);
}

struct Malformed {
  const char* text;
  const char* where;    // the path the first error must name
  const char* message;  // a fragment of its message
};

// Each malformed tree, the path its first error names, and what it says.
const Malformed kMalformed[] = {
    {"", "(document)", "empty"},
    {"add: [circular, go_x", "(document)", "not valid YAML"},
    {"repel_pont", "(root)", "unknown field 'repel_pont'"},
    {"{add: [circular, {rotate: {deg: 3, of: repel_pont}}]}", "add[1].rotate.of", "unknown field 'repel_pont'"},
    {"{add: [circular]}", "(root)", "two or more children, got 1"},
    {"{add: circular}", "(root)", "takes a list"},
    {"{add: []}", "(root)", "two or more children, got 0"},
    {"{rotate: {deg: 30}}", "(root)", "needs its child under 'of'"},
    {"{rotate: {of: go_x}}", "rotate.deg", "missing parameter 'deg'"},
    {"rotate", "(root)", "needs its parameters"},
    {"{rotate: {deg: abc, of: go_x}}", "rotate.deg", "expected a number, got 'abc'"},
    {"{rotate: {deg: \"30\", of: go_x}}", "rotate.deg", "got the string \"30\""},
    {"{rotate: {deg: [30], of: go_x}}", "rotate.deg", "got a list"},
    {"{rotate: {deg: 30, angle: 2, of: go_x}}", "rotate.angle", "unknown parameter 'angle'"},
    {"{rotate: {deg: .inf, of: go_x}}", "rotate.deg", "must be finite"},
    {"{scale: {k: 0, of: go_x}}", "scale.k", "> 0"},
    {"{scale: {k: -2, of: go_x}}", "scale.k", "> 0"},
    {"{attract_circle: {rho: 1.5, r0: 1}}", "attract_circle.rho", "in ]0, 1]"},
    {"{attract_circle: {rho: 0, r0: 1}}", "attract_circle.rho", "in ]0, 1]"},
    {"{attract_circle: {rho: 0.5}}", "attract_circle.r0", "missing parameter 'r0'"},
    {"attract_circle", "attract_circle.rho", "missing parameter 'rho'"},
    {"{circular: {x: 1}}", "circular.x", "unknown parameter 'x' (circular takes no parameters)"},
    {"{circular: 3}", "(root)", "takes a map of parameters"},
    {"{circular: null, go_x: null}", "(root)", "exactly one key"},
    {"[circular, go_x]", "(root)", "got a list"},
    {"{project: {wind_from_deg: 0, half_angle_deg: 90, of: go_x}}", "project.half_angle_deg", "]0, 90["},
    {"{project: {half_angle_deg: 40, of: go_x}}", "project.wind_from_deg", "missing parameter"},
    {"{shift: {x: 1, x: 2, of: go_x}}", "shift.x", "duplicate key 'x'"},
    {"{gain: {g: .nan, of: go_x}}", "gain.g", "must be finite"},
    {"{add: [go_x, {gain: {g: 1, of: {add: [circular, {shift: {y: 1, of: {scale: {k: 1, of: wobble}}}}]}}}]}",
     "add[1].gain.of.add[1].shift.of.scale.of", "unknown field 'wobble'"},
    {"circular\n---\ngo_x\n", "(document)", "2 YAML documents"},
    {"42", "(root)", "unknown field '42'"},
    {"{[a]: 1}", "(root)", "key must be a kind name"},
};

TEST_CASE("malformed trees are rejected with the path of the node at fault", "[field][yaml][errors]") {
  int n = 0;
  for (const Malformed& m : kMalformed) {
    INFO("tree: " << m.text);
    const Result<FieldSpec> r = ParseFieldYaml(m.text);
    REQUIRE_FALSE(r.ok());
    INFO("errors: " << ToString(r.errors()));
    CHECK(r.errors().front().where == m.where);
    CHECK_THAT(r.errors().front().message, Catch::Contains(m.message));
    ++n;
  }
  CHECK(n >= 20);
}

TEST_CASE("every problem of a tree is reported, not only the first", "[field][yaml][errors]") {
  const Result<FieldSpec> r = ParseFieldYaml("{add: [{scale: {k: 0, of: go_x}}, wobble, {rotate: {of: circular}}]}");
  REQUIRE_FALSE(r.ok());
  REQUIRE(r.errors().size() == 3);
  CHECK(r.errors()[0].where == "add[0].scale.k");
  CHECK(r.errors()[1].where == "add[1]");
  CHECK(r.errors()[2].where == "add[2].rotate.deg");
  CHECK_THAT(r.errors()[0].message, Catch::Contains("line 1"));
}

TEST_CASE("a node's own parameters are checked even when its child is in error", "[field][yaml][errors]") {
  const Result<FieldSpec> r =
      ParseFieldYaml("{project: {wind_from_deg: 0, half_angle_deg: 95, of: {scale: {k: -2, of: go_x}}}}");
  REQUIRE_FALSE(r.ok());
  REQUIRE(r.errors().size() == 2);
  CHECK(r.errors()[0].where == "project.of.scale.k");
  CHECK(r.errors()[1].where == "project.half_angle_deg");
  CHECK_THAT(r.errors()[1].message, Catch::Contains("line 1"));
  // A parameter that is in error itself is reported once, and a child that failed to parse
  // brings no arity error on its parent.
  const Result<FieldSpec> once = ParseFieldYaml("{rotate: {deg: x, of: wobble}}");
  REQUIRE_FALSE(once.ok());
  CHECK(once.errors().size() == 2);
  const Result<FieldSpec> bad_child = ParseFieldYaml("{rotate: {deg: 30, of: wobble}}");
  REQUIRE_FALSE(bad_child.ok());
  CHECK(bad_child.errors().size() == 1);
}

TEST_CASE("oversized and over-deep trees are refused, not evaluated", "[field][yaml][errors]") {
  std::string deep = "go_x";
  for (int i = 0; i < 100; ++i) deep = "{gain: {g: 1, of: " + deep + "}}";
  const Result<FieldSpec> r = ParseFieldYaml(deep);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.errors().front().message, Catch::Contains("deeper than"));

  std::string wide = "{add: [";
  for (std::size_t i = 0; i < kMaxNodes + 5; ++i) wide += "go_x, ";
  wide += "go_x]}";
  const Result<FieldSpec> w = ParseFieldYaml(wide);
  REQUIRE_FALSE(w.ok());
  CHECK_THAT(w.errors().front().message, Catch::Contains("more than"));
}

TEST_CASE("garbage never crashes the parser", "[field][yaml][errors]") {
  const char* junk[] = {"{", "}", "[[[[", "&a [*a]", "!!binary xyz", "\t\t", "a: b: c", "{add: [*x]}",
                        "\x01\x02\x03", "{rotate: {deg: 1e999, of: go_x}}", "- - - -", "? a\n: b"};
  for (const char* text : junk) {
    INFO(text);
    CHECK_FALSE(ParseFieldYaml(text).ok());
  }
}

}  // namespace
}  // namespace vfleet::field::test
