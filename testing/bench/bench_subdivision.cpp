// Benchmarks of the two smoothing paths on the default figure at equal vertex counts: the
// cardinal tessellation and the Catmull-Clark limit surface (OpenSubdiv stencils), approximating
// and interpolating. Vertices are the items; the ratios, measured in the same process, are
// printed at the end.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>

#include "human/io.h"
#include "human/subdivision.h"
#include "human/tessellate.h"
#include "test_models.h"

using namespace human;

namespace {

const Body& figure() {
  static const Body b = loadBody(models::defaultFigurePath());
  return b;
}

void report(benchmark::State& state, size_t vertices) {
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * vertices));
  state.counters["vertices"] = static_cast<double>(vertices);
  state.counters["ns_per_vertex"] =
      benchmark::Counter(static_cast<double>(state.iterations() * vertices),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Every patch of the figure, positions and normals.
void Cardinal(benchmark::State& state) {
  Tessellator tess(static_cast<int>(state.range(0)));
  size_t vertices = 0;
  for (auto _ : state) {
    const Mesh& m = tess.build(figure());
    vertices = m.positions.size();
    benchmark::DoNotOptimize(m.positions.data());
  }
  report(state, vertices);
}

// The limit surface of every vertex from its stencil; the topology made before the loop.
void Subdivision(benchmark::State& state, bool interpolating) {
  SubdivisionSurface sub(static_cast<int>(state.range(0)), interpolating);
  sub.build(figure());
  size_t vertices = 0;
  for (auto _ : state) {
    const Mesh& m = sub.build(figure());
    vertices = m.positions.size();
    benchmark::DoNotOptimize(m.positions.data());
  }
  report(state, vertices);
}

// Making the topology: OpenSubdiv's refiner, the limit stencils of every vertex and, when
// interpolating, the factorisation of the cage system; then one evaluation.
void SubdivisionTopology(benchmark::State& state, bool interpolating) {
  size_t vertices = 0;
  for (auto _ : state) {
    SubdivisionSurface sub(static_cast<int>(state.range(0)), interpolating);
    const Mesh& m = sub.build(figure());
    vertices = m.positions.size();
    benchmark::DoNotOptimize(m.positions.data());
  }
  report(state, vertices);
}

// One knee rotation, then the surface again: the cardinal path's incremental update against
// the subdivision surface with its topology kept.
void AfterKneeRotation(benchmark::State& state, Smoothing smoothing) {
  Body b = figure();
  const int knee = b.find("right_shank");
  Surfacer surfacer(smoothing, static_cast<int>(state.range(0)));
  surfacer.build(b);
  const Eigen::Vector3d base = b.segment(knee).pose;
  bool flip = false;
  size_t vertices = 0;
  for (auto _ : state) {
    flip = !flip;
    b.segment(knee).pose = base + Eigen::Vector3d(flip ? 0.6 : 0.5, 0, 0);
    const Mesh& m = surfacer.build(b);
    vertices = m.positions.size();
    benchmark::DoNotOptimize(m.positions.data());
  }
  report(state, vertices);
}

BENCHMARK(Cardinal)->Arg(5)->Arg(9)->Arg(17)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Subdivision, approximating, false)
    ->Arg(5)
    ->Arg(9)
    ->Arg(17)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Subdivision, interpolating, true)
    ->Arg(5)
    ->Arg(9)
    ->Arg(17)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(SubdivisionTopology, approximating, false)
    ->Arg(9)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK_CAPTURE(SubdivisionTopology, interpolating, true)
    ->Arg(9)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK_CAPTURE(AfterKneeRotation, cardinal, Smoothing::Cardinal)
    ->Arg(9)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(AfterKneeRotation, subdivision, Smoothing::Subdivision)
    ->Arg(9)
    ->Unit(benchmark::kMicrosecond);

// Collects CPU times so the ratios can be printed once everything has run. Every path is
// single-threaded; CPU time is steadier than real time on a machine shared with other work.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> times;  // median (or only) CPU seconds per iteration
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      std::string name = r.benchmark_name();
      if (r.run_type == Run::RT_Aggregate) {
        if (r.aggregate_name != "median") continue;
        name = name.substr(0, name.size() - std::string("_median").size());
      }
      // With repetitions the median wins over the single runs.
      if (r.run_type == Run::RT_Aggregate || !times.count(name)) {
        times[name] = r.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(r.time_unit);
      }
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto& t = reporter.times;
  auto ratio = [&](const std::string& slow, const std::string& fast, const char* what) {
    const auto a = t.find(slow), b = t.find(fast);
    if (a == t.end() || b == t.end()) return;
    std::printf("  %-58s %6.1fx slower than %s\n", slow.c_str(), a->second / b->second, what);
  };
  std::printf(
      "\nRatios of CPU times at equal vertex counts (same process; medians with repetitions):\n");
  for (const char* s : {"5", "9", "17"}) {
    const std::string card = std::string("Cardinal/") + s;
    ratio(std::string("Subdivision/approximating/") + s, card, "the cardinal path");
    ratio(std::string("Subdivision/interpolating/") + s, card, "the cardinal path");
  }
  // Benchmark names of fixed-iteration runs carry the count.
  ratio("SubdivisionTopology/approximating/9/iterations:5", "Cardinal/9", "the cardinal path");
  ratio("SubdivisionTopology/interpolating/9/iterations:5", "Cardinal/9", "the cardinal path");
  ratio("AfterKneeRotation/subdivision/9", "AfterKneeRotation/cardinal/9",
        "the cardinal incremental update");
  benchmark::Shutdown();
  return 0;
}
