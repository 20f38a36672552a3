#include "human/compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "human/io.h"
#include "human/subdivision.h"
#include "human/tessellate.h"
#include "test_models.h"

using namespace human;
using Eigen::Vector3d;

TEST(TriangleDistance, OneTriangleByRegion) {
  Mesh m;
  m.positions = {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0)};
  m.triangles = {{0, 1, 2}};
  m.chainOfVertex = {0, 0, 0};
  const TriangleDistance d(m);
  EXPECT_DOUBLE_EQ(d.distance(Vector3d(0.2, 0.2, 0.5)), 0.5);         // above the face
  EXPECT_DOUBLE_EQ(d.distance(Vector3d(-3, -4, 0)), 5);               // beyond a corner
  EXPECT_DOUBLE_EQ(d.distance(Vector3d(0.5, -2, 0)), 2);              // beyond an edge
  EXPECT_NEAR(d.distance(Vector3d(1, 1, 0)), std::sqrt(0.5), 1e-15);  // beyond the hypotenuse
  EXPECT_TRUE(std::isinf(TriangleDistance(m, 3).distance(Vector3d::Zero())));  // no such chain
}

TEST(TriangleDistance, AgreesWithBruteForceOnTheDefaultFigure) {
  const Body b = loadBody(models::defaultFigurePath());
  Tessellator tess(5);
  const Mesh& m = tess.build(b);
  const TriangleDistance tree(m, 2);
  Mesh chain = m;
  chain.triangles.clear();
  for (const auto& t : m.triangles) {
    if (m.chainOfVertex[t[0]] == 2) chain.triangles.push_back(t);
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    const Vector3d p(0.4 * u(rng), 0.3 * u(rng), 1 + 0.8 * u(rng));
    double best = 1e300;
    for (const auto& t : chain.triangles) {
      // One triangle at a time through the same class: the tree must find the minimum.
      Mesh one;
      one.positions = {m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]};
      one.triangles = {{0, 1, 2}};
      one.chainOfVertex = {0, 0, 0};
      best = std::min(best, TriangleDistance(one).distance(p));
    }
    EXPECT_DOUBLE_EQ(tree.distance(p), best) << "point " << i;
  }
}

TEST(SegmentMeasures, PartsAddUpToTheChainAndAStraightPartIsACylinder) {
  // Three segments of length 1 with elliptic rings of radii 0.2 x 0.15, straight.
  const Body b = models::bentChain(3, 5, 16, 0);
  Tessellator tess(9);
  const Mesh& m = tess.build(b);
  const std::vector<SegmentMeasure> parts = segmentMeasures(m, b.size());
  const MeshMeasures whole = measure(m);
  double area = 0, volume = 0;
  for (const SegmentMeasure& p : parts) {
    area += p.area;
    volume += p.volume;
  }
  EXPECT_NEAR(area, whole.area, 1e-12);
  EXPECT_NEAR(volume, whole.volume, 1e-12);
  // The middle part is cut one sample row past each joint: a length of 1 of an elliptic tube.
  EXPECT_NEAR(parts[1].volume / (M_PI * 0.2 * 0.15), 1, 0.005);
  EXPECT_NEAR(
      parts[1].area / (M_PI * (3 * (0.2 + 0.15) - std::sqrt((3 * 0.2 + 0.15) * (0.2 + 3 * 0.15)))),
      1, 0.005);  // Ramanujan's perimeter of the ellipse times the length
}

TEST(CompareSurfaces, TheCardinalSurfacePassesThroughItsControlPoints) {
  const Body b = loadBody(models::defaultFigurePath());
  Tessellator tess(9);
  const Mesh& m = tess.build(b);
  const SurfaceComparison c = compareSurfaces(b, m, m);
  EXPECT_LT(c.controlPointsAll.max, 1e-12);
  EXPECT_EQ(c.toReferenceAll.max, 0);
  EXPECT_EQ(c.controlPointsAll.count, 21 * 6 * 6);
  EXPECT_NEAR(c.area, measure(m).area, 1e-12);
}

// On a straight open tube the Catmull-Clark surface is the B-spline of the rings everywhere
// (the boundary rule extends the evenly spaced rings linearly), so every control point is
// R (1 - cos theta) / 3 off it, at its own angle.
TEST(CompareSurfaces, SubdivisionMissesTheControlPointsOfATubeByTheKnownShrinkage) {
  const int n = 8;
  const double R = 0.5;
  const Body b = models::straightTube(9, n, R, 2, false);
  Tessellator tess(9);
  SubdivisionSurface sub(9);
  const Mesh& c = tess.build(b);
  const SurfaceComparison s = compareSurfaces(b, sub.build(b), c);
  const double expected = R * (1 - std::cos(2 * M_PI / n)) / 3;
  EXPECT_NEAR(s.controlPointsAll.max, expected, 1e-12);
  EXPECT_NEAR(s.controlPointsAll.rms, expected, 1e-12);
  EXPECT_GE(s.toReferenceAll.max, expected - 1e-12);
  EXPECT_GT(s.toReferenceAll.rms, 0);
  EXPECT_LT(s.volume, measure(c).volume);
}

TEST(CompareSurfaces, TheInterpolatingSurfaceMeetsTheControlPoints) {
  const Body b = loadBody(models::defaultFigurePath());
  Tessellator tess(9);
  SubdivisionSurface interp(9, true);
  const Mesh& c = tess.build(b);
  const SurfaceComparison s = compareSurfaces(b, interp.build(b), c);
  const MeshMeasures mm = measure(c);
  EXPECT_LT(s.controlPointsAll.max, 1e-6 * (mm.boundsMax - mm.boundsMin).norm());
  EXPECT_GT(s.toReferenceAll.max, 0);
}
