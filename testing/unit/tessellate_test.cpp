#include "human/tessellate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "human/io.h"
#include "human/shapes.h"
#include "test_models.h"

using namespace human;
using Eigen::Vector3d;

namespace {

// Largest gap and tangent mismatch between all neighbouring patches of every chain.
struct Seams {
  double gap = 0, tangent = 0;
};

Seams seams(const Body& body) {
  Seams out;
  const auto world = body.worldTransforms();
  for (const Chain& c : body.chains()) {
    const ChainTable t = chainTable(body, c, world);
    for (int i = 0; i + 1 < t.rings; ++i) {
      for (int j = 0; j < t.points; ++j) {
        const PatchControl g = extractPatch(t, i, j);
        const PatchControl right = extractPatch(t, i, j + 1);  // wraps at j = n - 1
        for (double s = 0; s <= 1.0001; s += 0.1) {
          const PatchSample a = evaluatePatch(g, s, 1, body.tension);
          const PatchSample b = evaluatePatch(right, s, 0, body.tension);
          out.gap = std::max(out.gap, (a.position - b.position).norm());
          out.tangent = std::max(out.tangent, (a.du - b.du).norm());
          out.tangent = std::max(out.tangent, (a.dv - b.dv).norm());
          if (i + 2 < t.rings) {
            const PatchControl up = extractPatch(t, i + 1, j);
            const PatchSample c = evaluatePatch(g, 1, s, body.tension);
            const PatchSample d = evaluatePatch(up, 0, s, body.tension);
            out.gap = std::max(out.gap, (c.position - d.position).norm());
            out.tangent = std::max(out.tangent, (c.du - d.du).norm());
            out.tangent = std::max(out.tangent, (c.dv - d.dv).norm());
          }
        }
      }
    }
  }
  return out;
}

// Every vertex normal agrees with the triangles around it and the mesh encloses positive volume,
// so the normals point out of the body.
void expectOutwardNormals(const Mesh& m) {
  std::vector<Vector3d> faceSum(m.positions.size(), Vector3d::Zero());
  for (const auto& t : m.triangles) {
    const Vector3d n =
        (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
    for (int k : t) faceSum[k] += n;
  }
  int disagree = 0;
  for (size_t v = 0; v < m.positions.size(); ++v) {
    ASSERT_NEAR(m.normals[v].norm(), 1, 1e-9) << "vertex " << v;
    if (faceSum[v].dot(m.normals[v]) <= 0) ++disagree;
  }
  EXPECT_EQ(disagree, 0);
  EXPECT_GT(measure(m).volume, 0);
}

double maxDifference(const Mesh& a, const Mesh& b) {
  double d = 0;
  EXPECT_EQ(a.positions.size(), b.positions.size());
  for (size_t v = 0; v < a.positions.size() && v < b.positions.size(); ++v) {
    d = std::max(d, (a.positions[v] - b.positions[v]).norm());
    d = std::max(d, (a.normals[v] - b.normals[v]).norm());
  }
  return d;
}

}  // namespace

TEST(Tube, NeighbouringPatchesMeetWithEqualPositionsAndTangentsOnRandomTubes) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Body b = models::randomTube(rng, 3, 5, 4 + trial % 5);
    const Seams s = seams(b);
    EXPECT_LT(s.gap, 1e-12) << "trial " << trial;
    EXPECT_LT(s.tangent, 1e-12) << "trial " << trial;
  }
}

TEST(Tube, ExtractionWrapsAroundTheRing) {
  const Body b = models::straightTube(6, 6, 1, 2, false);
  const ChainTable t = chainTable(b, b.chains()[0], b.worldTransforms());
  const PatchControl g = extractPatch(t, 1, 5);  // columns 4, 5, 0, 1
  EXPECT_EQ(g.g[1][0], t.at(1, 4));
  EXPECT_EQ(g.g[1][2], t.at(1, 0));
  EXPECT_EQ(g.g[1][3], t.at(1, 1));
  EXPECT_EQ(g.g[0][1], t.at(0, 5));
}

TEST(Tube, EveryRingLiesOnTheSurface) {
  std::mt19937 rng(2);
  const Body b = models::randomTube(rng, 2, 5, 6);
  Tessellator tess(5);
  const Mesh& m = tess.build(b);
  const auto world = b.worldTransforms();
  for (const Chain& c : b.chains()) {
    for (const auto& ref : c.rings) {
      const Ring& r = b.segment(ref.segment).rings[ref.ring];
      for (int j = 0; j < static_cast<int>(r.points.size()); ++j) {
        const Vector3d p = world[ref.segment] * r.point(j);
        double best = 1e9;
        for (const auto& q : m.positions) best = std::min(best, (q - p).norm());
        EXPECT_LT(best, 1e-12);
      }
    }
  }
}

TEST(Tube, ABentChainHasNoGapAndIsClosed) {
  for (double bend : {0.0, 30.0, 60.0, 90.0}) {
    const Body b = models::bentChain(3, 5, 8, bend);
    Tessellator tess(9);
    const Mesh& m = tess.build(b);
    const MeshMeasures mm = measure(m);
    EXPECT_EQ(mm.boundaryEdges, 0) << bend;
    EXPECT_EQ(mm.nonManifoldEdges, 0) << bend;
    const Seams s = seams(b);
    EXPECT_LT(s.gap, 1e-12) << bend;
    EXPECT_LT(s.tangent, 1e-12) << bend;
    expectOutwardNormals(m);
  }
}

TEST(Tube, AnOpenTubeHasBoundaryOnlyAtItsEnds) {
  const Body b = models::straightTube(5, 6, 1, 2, false);
  Tessellator tess(9);
  const MeshMeasures mm = measure(tess.build(b));
  EXPECT_EQ(mm.boundaryEdges, 2 * 6 * 8);  // two end rings of n (S - 1) edges
}

TEST(Tube, NormalsOfAStraightTubePointAwayFromTheAxis) {
  const Body b = models::straightTube(8, 8, 0.5, 3, true);
  Tessellator tess(9);
  const Mesh& m = tess.build(b);
  for (size_t v = 0; v < m.positions.size(); ++v) {
    const Vector3d& p = m.positions[v];
    Vector3d out(p.x(), p.y(), 0);
    if (out.norm() < 1e-9) out = Vector3d(0, 0, p.z() > 1.5 ? 1 : -1);  // the poles
    EXPECT_GT(m.normals[v].dot(out), 0) << "vertex " << v;
  }
  expectOutwardNormals(m);
}

namespace {

// A capsule: hemispherical caps of radius r on a cylinder of height h, as rings.
Body capsule(double r, double h, int points, int capRings) {
  Body b;
  Segment s;
  s.name = "capsule";
  s.length = h + 2 * r;
  auto add = [&](double z, double radius) {
    Ring ring;
    ring.tz = z;
    ring.points = models::ellipse(points, radius, radius);
    if (radius < 1e-15) ring.sx = ring.sy = 0;
    s.rings.push_back(ring);
  };
  for (int k = 0; k <= capRings; ++k) {  // lower cap from the pole to the equator
    const double a = -M_PI / 2 + (M_PI / 2) * k / capRings;
    add(r + r * std::sin(a), k == 0 ? 0 : r * std::cos(a));
  }
  const int body = 8;
  for (int k = 1; k < body; ++k) add(r + h * k / body, r);
  for (int k = 0; k <= capRings; ++k) {
    const double a = (M_PI / 2) * k / capRings;
    add(r + h + r * std::sin(a), k == capRings ? 0 : r * std::cos(a));
  }
  b.addSegment(s);
  return b;
}

}  // namespace

TEST(Measures, CapsuleVolumeAndAreaMatchTheFormulaWithinHalfAPercent) {
  const double r = 0.3, h = 1.2;
  const Body b = capsule(r, h, 16, 8);
  Tessellator tess(9);
  const MeshMeasures mm = measure(tess.build(b));
  const double volume = M_PI * r * r * h + 4.0 / 3 * M_PI * r * r * r;
  const double area = 2 * M_PI * r * h + 4 * M_PI * r * r;
  EXPECT_NEAR(mm.volume / volume, 1, 0.005);
  EXPECT_NEAR(mm.area / area, 1, 0.005);
  EXPECT_EQ(mm.boundaryEdges, 0);
}

TEST(Incremental, OneRotationReevaluatesOnlyTheBandsAtThatJointAndMatchesAFullBuild) {
  std::mt19937 rng(4);
  Body b = models::randomTube(rng, 6, 5, 6);
  Tessellator inc(9), full(9);
  inc.build(b);
  b.setPose(3, b.segment(3).pose + Eigen::Vector3d(0.3, -0.2, 0.1));
  const Mesh& m = inc.update(b);
  const Tessellator::Stats st = inc.stats();
  EXPECT_FALSE(st.full);
  // The bands whose control rings straddle the joint: at most 3 of the 29.
  EXPECT_LE(st.patchesEvaluated, 3 * 6);
  EXPECT_GT(st.patchesTransformed, 0);
  EXPECT_LT(maxDifference(m, full.build(b)), 1e-12);
}

TEST(Incremental, ManyUpdatesStayEqualToAFullBuild) {
  std::mt19937 rng(9);
  Body b = models::randomTube(rng, 5, 4, 5);
  Tessellator inc(7), full(7);
  inc.build(b);
  std::uniform_int_distribution<int> pick(0, b.size() - 1);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int step = 0; step < 300; ++step) {
    const int s = pick(rng);
    if (step % 3 == 0) {
      Ring& r = b.segment(s).rings[step % b.segment(s).rings.size()];
      if (r.sx != 0) r.points[step % r.points.size()] += Eigen::Vector2d(u(rng), u(rng)) * 0.1;
    } else {
      b.setPose(s, b.segment(s).pose + Eigen::Vector3d(u(rng), u(rng), u(rng)));
    }
    inc.update(b);
  }
  EXPECT_LT(maxDifference(inc.mesh(), full.build(b)), 1e-10);
}

TEST(Incremental, AShapeEditReevaluatesOnlyTheBandsThatRingShapes) {
  Body b = models::bentChain(4, 5, 6, 20);
  Tessellator inc(9);
  inc.build(b);
  b.segment(2).rings[2].points[1] *= 1.1;
  inc.update(b);
  EXPECT_EQ(inc.stats().patchesEvaluated, 4 * 6);  // the 4 bands whose patches use that ring
  EXPECT_EQ(inc.stats().patchesTransformed, 0);
}

TEST(Incremental, ChangingThePointCountRebuildsEverything) {
  Body b = models::straightTube(6, 6, 1, 2, true);
  Tessellator inc(5);
  inc.build(b);
  for (Ring& r : b.segment(0).rings) r.points = models::ellipse(8, 1, 1);
  const Mesh& m = inc.update(b);
  EXPECT_TRUE(inc.stats().full);
  EXPECT_EQ(measure(m).boundaryEdges, 0);
}

TEST(DefaultFigure, HasNoFoldedTriangles) {
  // A folded triangle faces against the analytic normals of its own corners. The default
  // figure, with its knees and elbows shaped, has none standing, with both knees bent to 115
  // degrees, or with an elbow bent to 90. (Known exceptions, in the README: at 150 degrees of
  // knee flexion two triangles of a few square millimetres fold where a hip meets its
  // thigh, and at 40 degrees of elbow flexion two of 0.2 square millimetres at the elbow.)
  const std::pair<double, double> poses[] = {{0, 0}, {0.7, 0}, {1.4, -1.4}, {2.0, -M_PI / 2}};
  for (const auto& [knee, elbow] : poses) {
    Body b = loadBody(models::defaultFigurePath());
    b.segment(b.find("right_shank")).pose.x() = knee;
    b.segment(b.find("left_shank")).pose.x() = knee;
    b.segment(b.find("right_forearm")).pose.x() = elbow;
    b.segment(b.find("left_forearm")).pose.x() = elbow;
    applyJointShapes(b, loadBodyJointShapes(b, models::defaultFigurePath()));
    Tessellator tess(9);
    const Mesh& m = tess.build(b);
    int folded = 0;
    for (const auto& t : m.triangles) {
      const Vector3d n =
          (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
      if (n.dot(m.normals[t[0]] + m.normals[t[1]] + m.normals[t[2]]) < 0) ++folded;
    }
    EXPECT_EQ(folded, 0) << "knees " << knee << " rad, elbows " << elbow << " rad";
  }
}

TEST(DefaultFigure, EveryChainIsClosedWithOutwardNormals) {
  const Body b = loadBody(models::defaultFigurePath());
  EXPECT_GE(b.size(), 17);
  Tessellator tess(9);
  const Mesh& m = tess.build(b);
  const MeshMeasures mm = measure(m);
  EXPECT_EQ(mm.boundaryEdges, 0);
  EXPECT_EQ(mm.nonManifoldEdges, 0);
  expectOutwardNormals(m);
  for (const auto& p : m.positions) ASSERT_TRUE(p.allFinite());
  // Each chain on its own encloses a positive volume (a closed, outward surface).
  std::vector<double> vol(b.chains().size(), 0);
  for (const auto& t : m.triangles) {
    vol[m.chainOfVertex[t[0]]] +=
        m.positions[t[0]].dot(m.positions[t[1]].cross(m.positions[t[2]])) / 6;
  }
  for (size_t c = 0; c < vol.size(); ++c) EXPECT_GT(vol[c], 0) << "chain " << c;
}
