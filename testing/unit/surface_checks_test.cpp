#include "human/surface_checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "human/io.h"
#include "human/tessellate.h"
#include "human/triangle_intersection.h"
#include "human/triangle_tree.h"
#include "test_models.h"

using namespace human;
using V = Eigen::Vector3d;

namespace {

// An axis-aligned box, triangles counter-clockwise seen from outside.
void addBox(Mesh& m, const V& lo, const V& hi) {
  const int base = static_cast<int>(m.positions.size());
  for (int k = 0; k < 8; ++k) {
    m.positions.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(),
                             k & 4 ? hi.z() : lo.z());
  }
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({base + q[0], base + q[1], base + q[2]});
    m.triangles.push_back({base + q[0], base + q[2], base + q[3]});
  }
}

// A latitude-longitude sphere with one vertex at each pole.
Mesh uvSphere(double r, int around, int along) {
  Mesh m;
  m.positions.emplace_back(0, 0, -r);
  for (int i = 1; i < along; ++i) {
    const double theta = M_PI * i / along;
    for (int j = 0; j < around; ++j) {
      const double phi = 2 * M_PI * j / around;
      m.positions.emplace_back(r * std::sin(theta) * std::cos(phi),
                               r * std::sin(theta) * std::sin(phi), -r * std::cos(theta));
    }
  }
  m.positions.emplace_back(0, 0, r);
  const int top = static_cast<int>(m.positions.size()) - 1;
  const auto at = [&](int i, int j) { return 1 + (i - 1) * around + (j % around); };
  for (int j = 0; j < around; ++j) {
    m.triangles.push_back({0, at(1, j + 1), at(1, j)});
    m.triangles.push_back({top, at(along - 1, j), at(along - 1, j + 1)});
    for (int i = 1; i + 1 < along; ++i) {
      m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  }
  return m;
}

}  // namespace

TEST(ExactPredicates, Orient2dDecidesPointsOneUlpFromALine) {
  // (12,12)-(24,24) is the line y = x; the point's side is sign(j - i) exactly, although a
  // plain double evaluation gets many of these wrong.
  const double e = std::ldexp(1.0, -53);
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j < 12; ++j) {
      const V p(0.5 + i * e, 0.5 + j * e, 0);
      const int expected = (j > i) - (j < i);
      EXPECT_EQ(orient2dSign(V(12, 12, 0), V(24, 24, 0), p, 2), expected) << i << " " << j;
    }
  }
}

TEST(ExactPredicates, Orient3dDecidesPointsOneUlpFromAPlane) {
  // The plane through a, b, c is z = x with normal (-12, 0, 12): the side is sign(j - i).
  const double e = std::ldexp(1.0, -53);
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j < 12; ++j) {
      const V d(0.5 + i * e, 0.25, 0.5 + j * e);
      const int expected = (j > i) - (j < i);
      EXPECT_EQ(orient3dSign(V(12, 0, 12), V(24, 0, 24), V(12, 1, 12), d), expected);
    }
  }
}

TEST(TriangleIntersection, CrossingTrianglesIntersect) {
  EXPECT_TRUE(trianglesIntersect(V(0, 0, 0), V(2, 0, 0), V(0, 2, 0), V(0.5, 0.5, -1),
                                 V(0.5, 0.5, 1), V(1.5, 3, 0.2)));
}

TEST(TriangleIntersection, TouchingCountsAndANearMissDoesNot) {
  // A corner of the second triangle lies on the first one's face: closed triangles meet.
  EXPECT_TRUE(trianglesIntersect(V(0, 0, 0), V(2, 0, 0), V(0, 2, 0), V(0.5, 0.5, 0), V(0.5, 0.5, 1),
                                 V(1, 0.7, 1)));
  EXPECT_FALSE(trianglesIntersect(V(0, 0, 0), V(2, 0, 0), V(0, 2, 0), V(0.5, 0.5, 1e-300),
                                  V(0.5, 0.5, 1), V(1, 0.7, 1)));
  // Edge on edge, crossing at one point.
  EXPECT_TRUE(
      trianglesIntersect(V(0, 0, 0), V(2, 0, 0), V(0, 2, 0), V(1, -1, 0), V(1, 1, 0), V(1, 0, 1)));
}

TEST(TriangleIntersection, CoplanarTriangles) {
  EXPECT_TRUE(trianglesIntersect(V(0, 0, 0), V(2, 0, 0), V(0, 2, 0), V(0.5, 0.5, 0), V(3, 0.5, 0),
                                 V(0.5, 3, 0)));
  // One inside the other, no edges crossing.
  EXPECT_TRUE(trianglesIntersect(V(0, 0, 0), V(4, 0, 0), V(0, 4, 0), V(0.5, 0.5, 0), V(1, 0.5, 0),
                                 V(0.5, 1, 0)));
  EXPECT_TRUE(trianglesIntersect(V(0.5, 0.5, 0), V(1, 0.5, 0), V(0.5, 1, 0), V(0, 0, 0), V(4, 0, 0),
                                 V(0, 4, 0)));
  EXPECT_FALSE(
      trianglesIntersect(V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(1, 1, 0), V(2, 1, 0), V(1, 2, 0)));
}

// The separating-axis theorem, in plain doubles: closed triangles are disjoint exactly when
// their projections onto one of 11 axes (two normals, nine edge-edge crosses) do not overlap.
bool separatingAxisIntersect(const V* a, const V* b) {
  std::vector<V> axes = {(a[1] - a[0]).cross(a[2] - a[0]), (b[1] - b[0]).cross(b[2] - b[0])};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      axes.push_back((a[(i + 1) % 3] - a[i]).cross(b[(j + 1) % 3] - b[j]));
    }
  }
  for (const V& axis : axes) {
    if (axis.squaredNorm() < 1e-20) continue;
    double alo = 1e300, ahi = -1e300, blo = 1e300, bhi = -1e300;
    for (int k = 0; k < 3; ++k) {
      alo = std::min(alo, axis.dot(a[k]));
      ahi = std::max(ahi, axis.dot(a[k]));
      blo = std::min(blo, axis.dot(b[k]));
      bhi = std::max(bhi, axis.dot(b[k]));
    }
    if (ahi < blo || bhi < alo) return false;
  }
  return true;
}

TEST(TriangleIntersection, AgreesWithTheSeparatingAxisTestOnRandomTriangles) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int meeting = 0;
  for (int k = 0; k < 20000; ++k) {
    V a[3], b[3];
    for (int c = 0; c < 3; ++c) {
      a[c] = V(u(rng), u(rng), u(rng));
      b[c] = V(u(rng), u(rng), u(rng)) + V(0.8, 0, 0);
    }
    const bool expected = separatingAxisIntersect(a, b);
    meeting += expected;
    ASSERT_EQ(trianglesIntersect(a[0], a[1], a[2], b[0], b[1], b[2]), expected) << k;
    ASSERT_EQ(trianglesIntersect(b[2], b[0], b[1], a[1], a[0], a[2]), expected) << k;
  }
  EXPECT_GT(meeting, 2000);
  EXPECT_LT(meeting, 18000);
}

TEST(TriangleIntersection, MeshNeighboursAreNotIntersections) {
  const std::vector<V> p = {V(0, 0, 0),     V(1, 0, 0),      V(0, 1, 0),     V(1, 1, 0.3),
                            V(0.2, 0.2, 0), V(0.3, 0.3, -1), V(0.3, 0.3, 1), V(-1, -1, 0)};
  const int a[3] = {0, 1, 2};
  const int sharedEdge[3] = {1, 3, 2};
  EXPECT_FALSE(meshTrianglesIntersect(p.data(), a, sharedEdge));
  const int foldedBack[3] = {1, 4, 2};  // coplanar, on the same side of edge 1-2: a fold
  EXPECT_TRUE(meshTrianglesIntersect(p.data(), a, foldedBack));
  const int fan[3] = {0, 2, 7};
  EXPECT_FALSE(meshTrianglesIntersect(p.data(), a, fan));
  // Sharing vertex 0, but its opposite edge pierces the first triangle.
  const int pierce[3] = {0, 5, 6};
  EXPECT_TRUE(meshTrianglesIntersect(p.data(), a, pierce));
  EXPECT_TRUE(meshTrianglesIntersect(p.data(), a, a));
}

TEST(SurfaceChecks, NormalAngleOfTwoSamples) {
  PatchSample a{V::Zero(), V(1, 0, 0), V(0, 1, 0)}, b = a;
  EXPECT_NEAR(normalAngleDeg(a, b), 0, 1e-12);
  b.dv = V(0, std::cos(0.3), std::sin(0.3));  // the tangent plane turned 0.3 rad about du
  EXPECT_NEAR(normalAngleDeg(a, b), 0.3 * 180 / M_PI, 1e-10);
  b.du = V(3, 0, 0);  // the length of a derivative does not matter
  EXPECT_NEAR(normalAngleDeg(a, b), 0.3 * 180 / M_PI, 1e-10);
}

TEST(SurfaceChecks, BoxVolumeAndTopology) {
  Mesh m;
  addBox(m, V(0, 0, 0), V(2, 3, 0.5));
  const SurfaceReport r = checkMesh(m);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.boundaryEdges, 0);
  EXPECT_EQ(r.nonManifoldEdges, 0);
  EXPECT_EQ(r.selfIntersections, 0);
  EXPECT_NEAR(r.volume, 3.0, 1e-12);
}

TEST(SurfaceChecks, SphereVolumeApproachesTheFormula) {
  // An inscribed polyhedron falls short of 4/3 pi r^3 by about (pi^2/6)(1/around^2+...)
  const SurfaceReport r = checkMesh(uvSphere(0.3, 128, 64));
  const double exact = 4.0 / 3 * M_PI * 0.027;
  EXPECT_NEAR(r.volume / exact, 1.0, 2e-3);
  EXPECT_LT(r.volume, exact);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.boundaryEdges, 0);
  EXPECT_EQ(r.selfIntersections, 0);
}

TEST(SurfaceChecks, HoleGivesBoundaryEdges) {
  Mesh m;
  addBox(m, V(0, 0, 0), V(1, 1, 1));
  m.triangles.pop_back();
  const SurfaceReport r = checkMesh(m);
  EXPECT_EQ(r.boundaryEdges, 3);
  EXPECT_EQ(r.componentList.at(0).boundaryEdges, 3);
  EXPECT_FALSE(r.componentList[0].closed());
}

TEST(SurfaceChecks, TwoDisjointBoxesAreTwoComponents) {
  Mesh m;
  addBox(m, V(0, 0, 0), V(1, 1, 1));
  addBox(m, V(2, 0, 0), V(3, 2, 1));
  const SurfaceReport r = checkMesh(m);
  EXPECT_EQ(r.components, 2);
  EXPECT_NEAR(r.componentList.at(1).volume, 2.0, 1e-12);
  EXPECT_NEAR(r.volume, 3.0, 1e-12);
  EXPECT_EQ(r.selfIntersections, 0);
}

TEST(SurfaceChecks, OverlappingBoxesIntersectAndTheTreeFindsWhatBruteForceFinds) {
  Mesh m;
  addBox(m, V(0, 0, 0), V(1, 1, 1));
  addBox(m, V(0.5, 0.25, 0.3), V(1.5, 0.75, 0.6));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 2);
  for (int k = 0; k < 150; ++k) {  // a triangle soup, some touching the boxes exactly
    const int base = static_cast<int>(m.positions.size());
    for (int c = 0; c < 3; ++c) m.positions.emplace_back(u(rng), u(rng), c == 0 ? 1.0 : u(rng));
    m.triangles.push_back({base, base + 1, base + 2});
  }
  std::vector<std::pair<int32_t, int32_t>> brute;
  for (int32_t i = 0; i < static_cast<int32_t>(m.triangles.size()); ++i) {
    for (int32_t j = i + 1; j < static_cast<int32_t>(m.triangles.size()); ++j) {
      if (meshTrianglesIntersect(m.positions.data(), m.triangles[i].data(),
                                 m.triangles[j].data())) {
        brute.emplace_back(i, j);
      }
    }
  }
  EXPECT_GT(brute.size(), 100u);
  EXPECT_EQ(selfIntersectingPairs(m), brute);
}

TEST(SurfaceChecks, ThreeTrianglesOnOneEdgeAreNonManifold) {
  Mesh m;
  m.positions = {V(0, 0, 0), V(1, 0, 0), V(0.5, 1, 0), V(0.5, -1, 0), V(0.5, 0, 1)};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const SurfaceReport r = checkMesh(m);
  EXPECT_EQ(r.nonManifoldEdges, 1);
  EXPECT_EQ(r.boundaryEdges, 6);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.selfIntersections, 0);
}

TEST(SurfaceChecks, ControlPointsAreAsFarAsTheSurfaceWasMoved) {
  // The mesh pushed out along its normals by d: every ring point of the tube's middle is then d
  // from it (the tube is thicker than d, so the offset surface has no folds).
  Body body = models::straightTube(8, 8, 0.05, 0.4, false);
  Tessellator tess(9);
  Mesh mesh = tess.build(body);
  const double d = 0.002;
  for (size_t v = 0; v < mesh.positions.size(); ++v) mesh.positions[v] += d * mesh.normals[v];
  std::vector<double> perSegment;
  SurfaceReport::Place worst;
  const double largest = controlPointDistance(body, mesh, &perSegment, &worst);
  EXPECT_NEAR(largest, d, 0.05 * d);
  EXPECT_EQ(worst.segment, 0);
  EXPECT_NEAR(perSegment.at(0), largest, 0);
}

TEST(SurfaceChecks, ClosedTubeIsOneCleanSurfaceThroughItsRings) {
  const Body body = models::bentChain(3, 4, 8, 25);
  Tessellator tess(9);
  const SurfaceReport r = checkSurface(body, tess.build(body));
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.boundaryEdges, 0);
  EXPECT_EQ(r.nonManifoldEdges, 0);
  EXPECT_EQ(r.selfIntersections, 0);
  EXPECT_EQ(r.degenerateTriangles, 0);
  EXPECT_GT(r.volume, 0);
  // Corner samples are the ring points; cardinal patches are C1 across their boundaries.
  EXPECT_LT(r.controlPointDistance, 1e-12);
  EXPECT_LT(r.seamNormalJumpDeg, 1e-5);
  EXPECT_EQ(r.segments.size(), static_cast<size_t>(body.size()));
}

TEST(SurfaceChecks, OpenTubeHasTwoBoundaryLoopsAndStaysC1WhenAPointMoves) {
  Body body = models::straightTube(6, 8, 0.05, 0.3, false);
  Tessellator tess(5);
  const SurfaceReport open = checkSurface(body, tess.build(body));
  EXPECT_EQ(open.boundaryEdges, 2 * 8 * 4);  // two end rings of n (S - 1) edges
  EXPECT_EQ(open.segments.at(0).boundaryEdges, open.boundaryEdges);
  // Pulling one control point outward keeps the surface C1 (the patches share it):
  // the seam measure stays at rounding level, the distance to the mesh stays zero.
  body.segment(0).rings[2].points[3] *= 1.5;
  const SurfaceReport moved = checkSurface(body, tess.build(body));
  EXPECT_LT(moved.seamNormalJumpDeg, 1e-5);
  EXPECT_LT(moved.controlPointDistance, 1e-12);
}

// Today's figure: one closed tube per chain (each capped by poles), pushed into each other.
TEST(SurfaceChecks, DefaultFigureAtRestIsOneClosedTubePerChain) {
  const Body body = loadBody(models::defaultFigurePath());
  Tessellator tess(9);
  const Mesh& mesh = tess.build(body);
  const SurfaceReport r = checkSurface(body, mesh);
  EXPECT_EQ(r.components, static_cast<int>(body.chains().size()));
  EXPECT_EQ(r.boundaryEdges, 0);
  EXPECT_EQ(r.nonManifoldEdges, 0);
  EXPECT_GT(r.selfIntersections, r.intersectionsWithinChains);
  double sum = 0;
  for (const SurfaceComponent& c : r.componentList) {
    EXPECT_TRUE(c.closed());
    EXPECT_GT(c.volume, 0);
    sum += c.volume;
  }
  EXPECT_NEAR(sum, r.volume, 1e-12);
  EXPECT_NEAR(r.volume, measure(mesh).volume, 1e-9);
  EXPECT_LT(r.controlPointDistance, 1e-9);
  const std::string json = surfaceReportJson(r, body);
  for (const char* key :
       {"\"components\"", "\"boundaryEdges\"", "\"nonManifoldEdges\"", "\"selfIntersections\"",
        "\"seamNormalJumpDeg\"", "\"controlPointDistance\"", "\"volume\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
  // Crossing pairs within one chain, as human info --json gives them.
  EXPECT_NE(json.find("\"intersectionsWithinChains\": " +
                      std::to_string(r.intersectionsWithinChains) + ","),
            std::string::npos);
}
