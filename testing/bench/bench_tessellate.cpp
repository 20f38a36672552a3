// Benchmarks of the cardinal tessellation of the default figure. Vertices are the items, so
// Google Benchmark prints vertices per second; ratios against the full rebuild and against a
// plain per-vertex patch evaluator, measured in the same process, are printed at the end.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>

#include "human/io.h"
#include "human/joined_surface.h"
#include "human/shapes.h"
#include "human/tessellate.h"
#include "test_models.h"

using namespace human;

namespace {

const Body& figure() {
  static const Body b = loadBody(models::defaultFigurePath());
  return b;
}

void FullTessellation(benchmark::State& state) {
  const Body& b = figure();
  Tessellator tess(static_cast<int>(state.range(0)));
  size_t vertices = 0;
  for (auto _ : state) {
    const Mesh& m = tess.build(b);
    vertices = m.positions.size();
    benchmark::DoNotOptimize(m.positions.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * vertices));
  state.counters["vertices"] = static_cast<double>(vertices);
  state.counters["ns_per_vertex"] =
      benchmark::Counter(static_cast<double>(state.iterations() * vertices),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(FullTessellation)->Arg(9)->Unit(benchmark::kMicrosecond);

// The one closed surface (human/joined_surface.h): the junctions planned, the tubes cut and
// joined by sleeves. The tubes' tessellation is kept between iterations, as for a figure that
// does not move; everything of the junctions is made again.
void JoinedSurfaceFull(benchmark::State& state) {
  const Body& b = figure();
  JoinOptions o;
  o.samples = static_cast<int>(state.range(0));
  JoinedTessellator joined(o);
  size_t vertices = 0;
  for (auto _ : state) {
    const JoinedSurface& s = joined.build(b);
    vertices = s.mesh.positions.size();
    benchmark::DoNotOptimize(s.mesh.positions.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * vertices));
  state.counters["vertices"] = static_cast<double>(vertices);
  state.counters["ns_per_vertex"] =
      benchmark::Counter(static_cast<double>(state.iterations() * vertices),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(JoinedSurfaceFull)->Arg(9)->Unit(benchmark::kMicrosecond);

// Only the planning of the junctions: where each child is cut and each hole lies.
void JoinedSurfacePlan(benchmark::State& state) {
  const Body& b = figure();
  const auto world = b.worldTransforms();
  Tessellator tess(9);
  const Mesh& tubes = tess.build(b);
  for (auto _ : state) {
    benchmark::DoNotOptimize(planJunctions(b, world, JoinOptions(), tubes).junctions.data());
  }
}
BENCHMARK(JoinedSurfacePlan)->Unit(benchmark::kMicrosecond);

// The same surface, one vertex at a time with the 16-point sums of evaluatePatch: the plain
// scalar evaluator that the measured reference on this machine describes.
void ReferencePerVertexEvaluation(benchmark::State& state) {
  const Body& b = figure();
  const int S = 9;
  const auto world = b.worldTransforms();
  std::vector<ChainTable> tables;
  for (const Chain& c : b.chains()) tables.push_back(chainTable(b, c, world));
  size_t vertices = 0;
  for (auto _ : state) {
    vertices = 0;
    for (const ChainTable& t : tables) {
      for (int i = 0; i + 1 < t.rings; ++i) {
        for (int j = 0; j < t.points; ++j) {
          const PatchControl g = extractPatch(t, i, j);
          for (int u = 0; u < S - 1; ++u) {
            for (int v = 0; v < S - 1; ++v) {
              const PatchSample s = evaluatePatch(g, u / (S - 1.0), v / (S - 1.0), b.tension);
              Eigen::Vector3d n = s.dv.cross(s.du);
              benchmark::DoNotOptimize(n.normalized());
              ++vertices;
            }
          }
        }
      }
    }
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * vertices));
  state.counters["ns_per_vertex"] =
      benchmark::Counter(static_cast<double>(state.iterations() * vertices),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(ReferencePerVertexEvaluation)->Unit(benchmark::kMicrosecond);

// One joint rotation, then the incremental update. Alternates between two angles so that
// every iteration is a real change.
void IncrementalUpdateAfterOneRotation(benchmark::State& state, const char* segment) {
  Body b = figure();
  const int s = b.find(segment);
  Tessellator tess(9);
  tess.build(b);
  const Eigen::Vector3d base = b.segment(s).pose;
  bool flip = false;
  size_t vertices = tess.mesh().positions.size();
  int evaluated = 0, transformed = 0;
  for (auto _ : state) {
    flip = !flip;
    b.segment(s).pose = base + Eigen::Vector3d(flip ? -0.3 : -0.2, 0.05, 0);
    const Mesh& m = tess.update(b);
    benchmark::DoNotOptimize(m.positions.data());
    evaluated = tess.stats().patchesEvaluated;
    transformed = tess.stats().patchesTransformed;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * vertices));
  state.counters["patches_evaluated"] = evaluated;
  state.counters["patches_transformed"] = transformed;
  state.counters["patches_total"] = tess.stats().patchesTotal;
}
BENCHMARK_CAPTURE(IncrementalUpdateAfterOneRotation, knee, "right_shank")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(IncrementalUpdateAfterOneRotation, shoulder, "right_upper_arm")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(IncrementalUpdateAfterOneRotation, neck, "neck")->Unit(benchmark::kMicrosecond);

// A knee rotation with its SHAPE (thesis 4.3.3): the interpolated standard is written into the
// thigh and shank, then the surface is brought up to date.
void KneeRotationWithShape(benchmark::State& state, Interpolator method) {
  Body b = figure();
  std::vector<JointShapes> shapes = loadBodyJointShapes(b, models::defaultFigurePath());
  JointShapes* knee = nullptr;
  for (JointShapes& js : shapes) {
    if (js.child == "right_shank") knee = &js;
  }
  if (!knee) {
    state.SkipWithError("the default figure has no right knee standards");
    return;
  }
  knee->method = method;
  knee->prepare();
  const int s = b.find("right_shank");
  Tessellator tess(9);
  tess.build(b);
  bool flip = false;
  for (auto _ : state) {
    flip = !flip;
    b.segment(s).pose.x() = flip ? 1.1 : 1.3;  // 63 and 74 degrees of flexion
    knee->apply(b);
    benchmark::DoNotOptimize(tess.update(b).positions.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * tess.mesh().positions.size()));
  state.counters["patches_evaluated"] = tess.stats().patchesEvaluated;
  state.counters["patches_transformed"] = tess.stats().patchesTransformed;
}
BENCHMARK_CAPTURE(KneeRotationWithShape, multilinear, Interpolator::Multilinear)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(KneeRotationWithShape, inverse_square, Interpolator::InverseSquare)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(KneeRotationWithShape, cubic, Interpolator::Cubic)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(KneeRotationWithShape, radial_basis, Interpolator::RadialBasis)
    ->Unit(benchmark::kMicrosecond);

// Collects real times so the ratios can be printed once everything has run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> times;  // median (or only) real time per iteration, ns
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
        times[name] = r.GetAdjustedRealTime();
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
  const auto full = t.find("FullTessellation/9");
  if (full != t.end()) {
    std::printf("\nRatios (same process; medians when --benchmark_repetitions is given):\n");
    const auto ref = t.find("ReferencePerVertexEvaluation");
    if (ref != t.end()) {
      std::printf("  full tessellation is %.1fx faster than the per-vertex reference\n",
                  ref->second / full->second);
    }
    const auto joined = t.find("JoinedSurfaceFull/9");
    if (joined != t.end()) {
      std::printf("  the joined surface takes %.2fx the time of the full tessellation\n",
                  joined->second / full->second);
    }
    for (const auto& [name, time] : t) {
      if (name.rfind("IncrementalUpdateAfterOneRotation", 0) == 0 ||
          name.rfind("KneeRotationWithShape", 0) == 0) {
        std::printf("  %-45s %.1fx faster than a full rebuild\n", name.c_str(),
                    full->second / time);
      }
    }
  }
  benchmark::Shutdown();
  return 0;
}
