// Field evaluation speed: a compiled tree (virtual nodes, constants precomputed) against the
// naive baseline of walking the spec table and recomputing every constant (Interpret), for trees
// of 1, 8, 64 and 512 nodes and for a 1000 x 1000 grid. Prints ns per point and ns per node and
// the baseline / compiled ratio, all measured in this one process.
//
//   build/tests/bench/vfleet-bench-field [--benchmark_min_time=0.2]

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "common/field/field.hpp"
#include "common/field/interpret.hpp"
#include "common/field/yaml_codec.hpp"

namespace vfleet::field {
namespace {

// A balanced tree of exactly n nodes that uses every kind: adds inside, an operation above each
// atom where there is room.
std::uint32_t Build(FieldSpec& spec, std::size_t n, std::size_t& salt) {
  const auto index = static_cast<std::uint32_t>(spec.nodes.size());
  spec.nodes.push_back({});
  const double s = static_cast<double>(salt++ % 17);
  if (n == 1) {
    static const NodeParams atoms[] = {AttractCircle{0.5, 3}, Circular{}, AttractLine{}, GoX{},
                                       AttractPointLong{}, AttractPointShort{}, RepelPoint{}, RepelLine{}};
    spec.nodes[index].params = atoms[salt % 8];
  } else if (n == 2) {
    const NodeParams ops[] = {Rotate{10 + s}, Shift{s, -s}, Scale{1.5 + s}, Gain{0.5 + s}, Project{s * 20, 45}};
    spec.nodes[index].params = ops[salt % 5];
    const auto child = Build(spec, 1, salt);
    spec.nodes[index].children = {child};
  } else {
    spec.nodes[index].params = Add{};
    const std::size_t left = (n - 1) / 2;
    const auto a = Build(spec, left, salt);
    const auto b = Build(spec, n - 1 - left, salt);
    spec.nodes[index].children = {a, b};
  }
  return index;
}

FieldSpec TreeOfSize(std::size_t n) {
  FieldSpec spec;
  std::size_t salt = 0;
  Build(spec, n, salt);
  return spec;
}

std::vector<Vec2> Points(std::size_t count) {
  std::vector<Vec2> points;
  for (std::size_t i = 0; i < count; ++i) {
    points.emplace_back(-50.0 + 100.0 * static_cast<double>((i * 7919) % 1000) / 1000.0,
                        -50.0 + 100.0 * static_cast<double>((i * 104729) % 997) / 997.0);
  }
  return points;
}

void Report(benchmark::State& state, std::size_t points, std::size_t nodes) {
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * points));
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["points"] = static_cast<double>(points);
}

void BM_Compiled(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const Field f = Compile(TreeOfSize(n)).value();
  const auto points = Points(1024);
  for (auto _ : state) {
    for (const Vec2& p : points) benchmark::DoNotOptimize(f.Evaluate(p));
  }
  Report(state, points.size(), n);
}

void BM_Interpreted(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const FieldSpec spec = TreeOfSize(n);
  const auto points = Points(1024);
  for (auto _ : state) {
    for (const Vec2& p : points) benchmark::DoNotOptimize(Interpret(spec, p));
  }
  Report(state, points.size(), n);
}

// The paper's obstacle-task field: a 200 m square of repulsive lines, line following out of it
// and a repulsive obstacle, on a 1000 x 1000 grid over 300 m x 300 m.
const char* kMissionTree = R"(
add:
  - shift: {y: 100, of: {scale: {k: 100, of: repel_line}}}
  - shift: {y: -100, of: {scale: {k: 100, of: repel_line}}}
  - shift: {x: 100, of: {rotate: {deg: 90, of: {scale: {k: 100, of: repel_line}}}}}
  - shift: {x: -100, of: {rotate: {deg: 90, of: {scale: {k: 100, of: repel_line}}}}}
  - shift: {x: -20, y: 35, of: {scale: {k: 150, of: repel_point}}}
  - shift: {x: 0, y: 0, of: {rotate: {deg: 30, of: {add: [attract_line, go_x]}}}}
)";

template <bool kCompiled>
void BM_Grid(benchmark::State& state) {
  const FieldSpec spec = ParseFieldYaml(kMissionTree).value();
  const Field f = Compile(spec).value();
  constexpr int kSide = 1000;
  for (auto _ : state) {
    for (int j = 0; j < kSide; ++j) {
      for (int i = 0; i < kSide; ++i) {
        const Vec2 p(-150.0 + 0.3 * i, -150.0 + 0.3 * j);
        benchmark::DoNotOptimize(kCompiled ? f.Evaluate(p) : Interpret(spec, p));
      }
    }
  }
  Report(state, static_cast<std::size_t>(kSide) * kSide, spec.nodes.size());
}

BENCHMARK(BM_Compiled)->Arg(1)->Arg(8)->Arg(64)->Arg(512);
BENCHMARK(BM_Interpreted)->Arg(1)->Arg(8)->Arg(64)->Arg(512);
BENCHMARK_TEMPLATE(BM_Grid, true)->Name("BM_Grid1000x1000/compiled")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Grid, false)->Name("BM_Grid1000x1000/interpreted")->Unit(benchmark::kMillisecond);

// Collects every run so that the summary can put compiled and baseline side by side.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  struct Row {
    double ns_per_point;
    double nodes;
  };
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.iterations == 0) continue;
      const double points = run.counters.at("points");
      const double seconds = run.GetAdjustedRealTime() * TimeUnitScale(run) ;
      rows_[run.benchmark_name()] = {seconds * 1e9 / points, run.counters.at("nodes")};
    }
  }
  void PrintSummary() const {
    std::printf("\n%-34s %8s %14s %14s %10s\n", "case", "nodes", "ns/point", "ns/node", "baseline/x");
    for (const auto& [name, row] : rows_) {
      std::string base = name;
      const auto pos = base.find("BM_Compiled");
      const auto gpos = base.find("/compiled");
      double ratio = 0.0;
      if (pos != std::string::npos) base.replace(pos, 11, "BM_Interpreted");
      if (gpos != std::string::npos) base.replace(gpos, 9, "/interpreted");
      if (base != name && rows_.count(base)) ratio = rows_.at(base).ns_per_point / row.ns_per_point;
      std::printf("%-34s %8.0f %14.2f %14.3f", name.c_str(), row.nodes, row.ns_per_point,
                  row.ns_per_point / row.nodes);
      if (ratio > 0) std::printf(" %9.2fx", ratio);
      std::printf("\n");
    }
    std::printf("(baseline/x: the naive spec interpreter's time divided by the compiled tree's)\n");
  }

 private:
  static double TimeUnitScale(const Run& run) {
    switch (run.time_unit) {
      case benchmark::kNanosecond: return 1e-9;
      case benchmark::kMicrosecond: return 1e-6;
      case benchmark::kMillisecond: return 1e-3;
      case benchmark::kSecond: return 1.0;
    }
    return 1e-9;
  }
  std::map<std::string, Row> rows_;
};

}  // namespace
}  // namespace vfleet::field

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  vfleet::field::SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintSummary();
  benchmark::Shutdown();
  return 0;
}
