#include "human/subdivision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>

#include "human/io.h"
#include "human/tessellate.h"
#include "test_models.h"

using namespace human;
using Eigen::Vector3d;

namespace {

// The uniform cubic B-spline basis: on a regular part of a Catmull-Clark cage (all faces quads,
// all vertices of valence 4) the limit surface is the tensor product of these, so they give the
// expected surface independently of OpenSubdiv.
std::array<double, 4> bspline(double t) {
  const double s = 1 - t;
  return {s * s * s / 6, (3 * t * t * t - 6 * t * t + 4) / 6,
          (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6, t * t * t / 6};
}

std::array<double, 4> bsplineDerivative(double t) {
  const double s = 1 - t;
  return {-s * s / 2, (9 * t * t - 12 * t) / 6, (-9 * t * t + 6 * t + 3) / 6, t * t / 2};
}

// The closed uniform cubic B-spline of a regular n-gon of radius R (points at angles j theta,
// theta = 2 pi / n) at parameter t of span j, as a point of the complex plane, and its outward
// normal (the tangent turned a quarter clockwise).
std::complex<double> bsplineRing(int n, double R, int j, double t) {
  const double theta = 2 * M_PI / n;
  const std::array<double, 4> b = bspline(t);
  std::complex<double> p = 0;
  for (int c = 0; c < 4; ++c) p += b[c] * std::polar(R, theta * (j + c - 1));
  return p;
}
std::complex<double> bsplineRingNormal(int n, int j, double t) {
  const double theta = 2 * M_PI / n;
  const std::array<double, 4> d = bsplineDerivative(t);
  std::complex<double> tangent = 0;
  for (int c = 0; c < 4; ++c) tangent += d[c] * std::polar(1.0, theta * (j + c - 1));
  return tangent * std::complex<double>(0, -1) / std::abs(tangent);
}
// Its radius: at t = 0 this is the limit point (P_-1 + 4 P_0 + P_1) / 6 of a vertex,
// R (2 + cos theta) / 3.
double bsplineRingRadius(int n, double R, double t) { return std::abs(bsplineRing(n, R, 0, t)); }

// Closed (every edge shared by two triangles), finite, unit normals, and each chain encloses a
// positive volume: its triangles face outward.
void expectClosed(const Mesh& m, int chains) {
  const MeshMeasures mm = measure(m);
  EXPECT_EQ(mm.boundaryEdges, 0);
  EXPECT_EQ(mm.nonManifoldEdges, 0);
  std::vector<double> volume(chains, 0);
  for (const auto& t : m.triangles) {
    const Vector3d &a = m.positions[t[0]], &b = m.positions[t[1]], &c = m.positions[t[2]];
    volume[m.chainOfVertex[t[0]]] += a.dot(b.cross(c)) / 6;
  }
  for (int c = 0; c < chains; ++c) EXPECT_GT(volume[c], 0) << "chain " << c;
  for (size_t v = 0; v < m.positions.size(); ++v) {
    ASSERT_TRUE(m.positions[v].allFinite()) << "vertex " << v;
    ASSERT_NEAR(m.normals[v].norm(), 1, 1e-9) << "vertex " << v;
  }
}

// Every vertex normal agrees with the triangles around it (their area-weighted normal).
void expectNormalsAgreeWithTriangles(const Mesh& m) {
  std::vector<Vector3d> faceSum(m.positions.size(), Vector3d::Zero());
  for (const auto& t : m.triangles) {
    const Vector3d &a = m.positions[t[0]], &b = m.positions[t[1]], &c = m.positions[t[2]];
    for (int k : t) faceSum[k] += (b - a).cross(c - a);
  }
  int disagree = 0;
  for (size_t v = 0; v < m.positions.size(); ++v) {
    if (faceSum[v].dot(m.normals[v]) <= 0) ++disagree;
  }
  EXPECT_EQ(disagree, 0) << "vertex normals against their triangles";
}

void expectClosedAndOutward(const Mesh& m, int chains) {
  expectClosed(m, chains);
  expectNormalsAgreeWithTriangles(m);
}

// Largest distance from a control point to the nearest vertex of the mesh.
double farthestControlPoint(const Body& b, const Mesh& m) {
  const auto world = b.worldTransforms();
  double worst = 0;
  for (int s = 0; s < b.size(); ++s) {
    for (const Ring& r : b.segment(s).rings) {
      for (int j = 0; j < static_cast<int>(r.points.size()); ++j) {
        const Vector3d p = world[s] * r.point(j);
        double best = 1e300;
        for (const auto& q : m.positions) best = std::min(best, (q - p).squaredNorm());
        worst = std::max(worst, std::sqrt(best));
      }
    }
  }
  return worst;
}

double figureSize(const Mesh& m) {
  const MeshMeasures mm = measure(m);
  return (mm.boundsMax - mm.boundsMin).norm();
}

}  // namespace

TEST(Smoothing, NamesRoundTrip) {
  for (Smoothing s :
       {Smoothing::Cardinal, Smoothing::Subdivision, Smoothing::SubdivisionInterpolating}) {
    EXPECT_EQ(parseSmoothing(smoothingName(s)), s);
  }
  EXPECT_FALSE(parseSmoothing("catmull-clark"));
  EXPECT_FALSE(parseSmoothing(""));
}

// A straight circular tube: rings of radius R, n points, spaced h apart along z. Where the cage
// is regular the limit surface is the bicubic B-spline: along z it reproduces the evenly spaced
// rings linearly (z = z_b + s h), around it is the cubic B-spline of the n-gon, whose radius is
// R (2 + cos theta) / 3 at the control points and R (23 cos(theta/2) + cos(3 theta/2)) / 24
// half way between them. That is the known shrinkage of Catmull-Clark: 0.9024 R for n = 8.
TEST(Subdivision, CircularTubeHasTheRadiusOfTheCubicBSplineOfItsRings) {
  EXPECT_NEAR(bsplineRingRadius(8, 1, 0), (2 + std::cos(M_PI / 4)) / 3, 1e-15);
  EXPECT_NEAR(bsplineRingRadius(8, 1, 0.5), (23 * std::cos(M_PI / 8) + std::cos(3 * M_PI / 8)) / 24,
              1e-15);
  for (int n : {4, 6, 8, 12}) {
    for (bool closed : {true, false}) {
      const int rings = 12;
      const double R = 0.3, h = 0.25;
      const Body b = models::straightTube(rings, n, R, h * (rings - 1), closed);
      SubdivisionSurface sub(9);
      const Mesh& m = sub.build(b);
      int checked = 0;
      double worstRadius = 0, worstPosition = 0, worstNormal = 0;
      for (size_t v = 0; v < m.positions.size(); ++v) {
        // Bands 2 .. rings - 4 have only quads of valence-4 vertices in their 4 x 4 support.
        const double u = m.uv[v].x();
        if (u < 2 || u > rings - 3) continue;
        const int j = static_cast<int>(std::floor(m.uv[v].y()));
        const double t = m.uv[v].y() - j;
        const std::complex<double> q = bsplineRing(n, R, j, t), qn = bsplineRingNormal(n, j, t);
        const Vector3d& p = m.positions[v];
        worstRadius =
            std::max(worstRadius, std::abs(std::hypot(p.x(), p.y()) - bsplineRingRadius(n, R, t)));
        worstPosition = std::max(worstPosition, (p - Vector3d(q.real(), q.imag(), h * u)).norm());
        worstNormal =
            std::max(worstNormal, (m.normals[v] - Vector3d(qn.real(), qn.imag(), 0)).norm());
        ++checked;
      }
      EXPECT_EQ(checked, (rings - 4 - 1) * 8 * n * 8 + n * 8);
      EXPECT_LT(worstRadius, 1e-12) << "n " << n << (closed ? " closed" : " open");
      EXPECT_LT(worstPosition, 1e-12) << "n " << n << (closed ? " closed" : " open");
      EXPECT_LT(worstNormal, 1e-12) << "n " << n << (closed ? " closed" : " open");
    }
  }
}

// An open end is a boundary: with VTX_BOUNDARY_EDGE_ONLY its limit is the cubic B-spline of the
// end ring alone, so the end ring stays in its plane and shrinks by (2 + cos theta) / 3 at its
// points (0.902 for an octagon).
TEST(Subdivision, AnOpenEndBecomesTheBSplineCurveOfItsRing) {
  const int n = 8;
  const double R = 1;
  const Body b = models::straightTube(6, n, R, 2, false);
  SubdivisionSurface sub(9);
  const Mesh& m = sub.build(b);
  EXPECT_EQ(measure(m).boundaryEdges, 2 * n * 8);
  int checked = 0;
  for (size_t v = 0; v < m.positions.size(); ++v) {
    if (m.uv[v].x() != 0) continue;
    const double t = m.uv[v].y() - std::floor(m.uv[v].y());
    EXPECT_NEAR(std::hypot(m.positions[v].x(), m.positions[v].y()), bsplineRingRadius(n, R, t),
                1e-12);
    EXPECT_NEAR(m.positions[v].z(), 0, 1e-12);
    ++checked;
  }
  EXPECT_EQ(checked, n * 8);
  EXPECT_NEAR(bsplineRingRadius(n, R, 0), 0.9024, 1e-4);
}

// A pole ring becomes one cage vertex with a fan of triangles: the cap is closed, its tip lies
// on the tube's axis and its normal there points along the axis, away from the tube.
TEST(Subdivision, PolesCloseTheTubeOnItsAxis) {
  for (int n : {4, 5, 6, 8}) {
    const Body b = models::straightTube(8, n, 0.5, 3, true);
    SubdivisionSurface sub(9);
    const Mesh& m = sub.build(b);
    expectClosedAndOutward(m, 1);
    const Vector3d& start = m.positions[sub.controlVertices().front()];
    const Vector3d& end = m.positions[sub.controlVertices().back()];
    EXPECT_NEAR(std::hypot(start.x(), start.y()), 0, 1e-12) << n;
    EXPECT_NEAR(std::hypot(end.x(), end.y()), 0, 1e-12) << n;
    EXPECT_GT(start.z(), 0) << "the cap shrinks toward the tube";
    EXPECT_LT(end.z(), 3);
    EXPECT_NEAR(m.normals[sub.controlVertices().front()].z(), -1, 1e-9) << n;
    EXPECT_NEAR(m.normals[sub.controlVertices().back()].z(), 1, 1e-9) << n;
    for (size_t v = 0; v < m.positions.size(); ++v) {
      const Vector3d& p = m.positions[v];
      Vector3d out(p.x(), p.y(), 0);
      if (out.norm() < 1e-9) out = Vector3d(0, 0, p.z() > 1.5 ? 1 : -1);
      EXPECT_GT(m.normals[v].dot(out), 0) << "vertex " << v;
    }
  }
}

// The pole triangles are sampled through their three quad sub-faces. On a circular tube each
// cap must come out symmetric: the same in every triangle (n-fold), the same at t and 1 - t
// inside a triangle (where two sub-faces of opposite orientation meet), and growing steadily
// away from the pole along every meridian.
TEST(Subdivision, PoleCapsAreSymmetricAndGrowFromThePole) {
  for (int n : {4, 5, 6, 8}) {
    const Body b = models::straightTube(8, n, 0.5, 3, true);
    SubdivisionSurface sub(9);
    const Mesh& m = sub.build(b);
    const int T = 8, cols = n * T;
    std::vector<std::vector<int>> at(T + 1, std::vector<int>(cols, -1));
    for (size_t v = 0; v < m.positions.size(); ++v) {
      if (m.uv[v].x() > 1) continue;
      const long r = std::lround(m.uv[v].x() * T), c = std::lround(m.uv[v].y() * T);
      at[r][c] = static_cast<int>(v);
    }
    auto radius = [&](int r, int c) {
      const Vector3d& p = m.positions[at[r][((c % cols) + cols) % cols]];
      return std::hypot(p.x(), p.y());
    };
    auto z = [&](int r, int c) { return m.positions[at[r][((c % cols) + cols) % cols]].z(); };
    double asymmetry = 0;
    for (int r = 1; r <= T; ++r) {
      for (int c = 0; c < cols; ++c) {
        ASSERT_GE(at[r][c], 0) << "row " << r << " column " << c;
        const int j = c / T, k = c % T;
        asymmetry = std::max(asymmetry, std::abs(radius(r, c) - radius(r, c + T)));
        asymmetry = std::max(asymmetry, std::abs(radius(r, c) - radius(r, j * T + T - k)));
        asymmetry = std::max(asymmetry, std::abs(z(r, c) - z(r, j * T + T - k)));
        if (r > 1) {
          EXPECT_GT(radius(r, c), radius(r - 1, c)) << "n " << n << " row " << r << " col " << c;
          EXPECT_GT(z(r, c), z(r - 1, c)) << "n " << n << " row " << r << " col " << c;
        }
      }
    }
    EXPECT_LT(asymmetry, 1e-12) << "n " << n;
  }
}

TEST(Subdivision, KeepsTheCardinalLayout) {
  const Body b = loadBody(models::defaultFigurePath());
  Tessellator card(9);
  const Mesh& c = card.build(b);
  for (bool interpolating : {false, true}) {
    SubdivisionSurface sub(9, interpolating);
    const Mesh& s = sub.build(b);
    ASSERT_EQ(s.positions.size(), c.positions.size());
    EXPECT_EQ(s.triangles, c.triangles);
    EXPECT_EQ(s.segment, c.segment);
    EXPECT_EQ(s.chainOfVertex, c.chainOfVertex);
    EXPECT_EQ(s.uv, c.uv);
    EXPECT_EQ(sub.stats().cageFaces, card.stats().patchesTotal);
  }
}

// The default figure's cardinal surface has sub-millimetre folds where rings of neighbouring
// segments nearly cross (the ankles, a clavicle): some of its triangles face inward there. The
// vertices of those triangles are the only ones where a normal may disagree with its triangles.
TEST(Subdivision, TheDefaultFigureIsClosedWithOutwardNormals) {
  const Body b = loadBody(models::defaultFigurePath());
  const int chains = static_cast<int>(b.chains().size());
  Tessellator card(9);
  const Mesh& c = card.build(b);
  std::vector<char> cardinalFold(c.positions.size(), 0);
  int folded = 0;
  for (const auto& t : c.triangles) {
    const Vector3d n =
        (c.positions[t[1]] - c.positions[t[0]]).cross(c.positions[t[2]] - c.positions[t[0]]);
    if (n.dot(c.normals[t[0]] + c.normals[t[1]] + c.normals[t[2]]) >= 0) continue;
    ++folded;
    for (int k : t) cardinalFold[k] = 1;
  }
  EXPECT_LT(folded, 40) << "the cardinal surface has more folds than it had";
  for (bool interpolating : {false, true}) {
    SubdivisionSurface sub(9, interpolating);
    const Mesh& m = sub.build(b);
    expectClosed(m, chains);
    std::vector<Vector3d> faceSum(m.positions.size(), Vector3d::Zero());
    for (const auto& t : m.triangles) {
      const Vector3d &p = m.positions[t[0]], &q = m.positions[t[1]], &r = m.positions[t[2]];
      for (int k : t) faceSum[k] += (q - p).cross(r - p);
    }
    int disagree = 0;
    for (size_t v = 0; v < m.positions.size(); ++v) {
      if (!cardinalFold[v] && faceSum[v].dot(m.normals[v]) <= 0) ++disagree;
    }
    EXPECT_EQ(disagree, 0) << (interpolating ? "interpolating" : "approximating");
  }
}

TEST(Subdivision, BentAndRandomChainsAreClosedWithOutwardNormals) {
  // Bends up to 45 degrees: beyond that the rings beside the joint cross on its inner side and
  // every surface through or near them creases there.
  for (double bend : {0.0, 20.0, 45.0}) {
    const Body b = models::bentChain(3, 5, 8, bend);
    for (bool interpolating : {false, true}) {
      SubdivisionSurface sub(7, interpolating);
      expectClosedAndOutward(sub.build(b), 1);
    }
  }
  std::mt19937 rng(5);
  for (int trial = 0; trial < 6; ++trial) {
    const Body b = models::randomTube(rng, 3, 5, 4 + trial % 4);
    SubdivisionSurface sub(5);
    expectClosedAndOutward(sub.build(b), 1);
  }
}

// The approximating surface misses the control points by millimetres; the interpolating one
// passes through them.
TEST(Subdivision, InterpolatingPassesThroughEveryControlPointOfTheDefaultFigure) {
  const Body b = loadBody(models::defaultFigurePath());
  SubdivisionSurface approx(9, false), interp(9, true);
  const Mesh& a = approx.build(b);
  const double size = figureSize(a);
  EXPECT_GT(farthestControlPoint(b, a), 1e-3 * size);
  const Mesh& m = interp.build(b);
  EXPECT_LT(interp.stats().maxResidual, 1e-6 * size);
  EXPECT_LT(farthestControlPoint(b, m), 1e-6 * size);
}

TEST(Subdivision, InterpolatingPassesThroughTheControlPointsOfRandomChains) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 8; ++trial) {
    const Body b = models::randomTube(rng, 3, 4, 4 + trial % 5);
    SubdivisionSurface interp(5, true);
    const Mesh& m = interp.build(b);
    EXPECT_LT(farthestControlPoint(b, m), 1e-6 * figureSize(m)) << "trial " << trial;
  }
  for (bool closed : {false, true}) {
    const Body b = models::straightTube(7, 6, 0.4, 2, closed);
    SubdivisionSurface interp(5, true);
    const Mesh& m = interp.build(b);
    EXPECT_LT(farthestControlPoint(b, m), 1e-6 * figureSize(m)) << (closed ? "closed" : "open");
  }
}

// Moving points reuses the refiner and the stencils, and gives what a fresh build gives.
TEST(Subdivision, TopologyIsMadeOnceAndReusedWhilePointsMove) {
  Body b = loadBody(models::defaultFigurePath());
  for (bool interpolating : {false, true}) {
    SubdivisionSurface sub(9, interpolating);
    sub.build(b);
    EXPECT_TRUE(sub.stats().topologyBuilt);
    Body moved = b;
    moved.setPose(moved.find("right_shank"), Eigen::Vector3d(1.2, 0, 0));
    moved.segment(moved.find("head")).rings[2].points[1] *= 1.2;
    const Mesh& m = sub.build(moved);
    EXPECT_FALSE(sub.stats().topologyBuilt);
    SubdivisionSurface fresh(9, interpolating);
    const Mesh& f = fresh.build(moved);
    double worst = 0;
    for (size_t v = 0; v < m.positions.size(); ++v) {
      worst = std::max(worst, (m.positions[v] - f.positions[v]).norm());
      worst = std::max(worst, (m.normals[v] - f.normals[v]).norm());
    }
    EXPECT_LT(worst, 1e-12);
  }
}

TEST(Subdivision, ChangingThePointCountMakesTheTopologyAgain) {
  Body b = models::straightTube(6, 6, 1, 2, true);
  SubdivisionSurface sub(5);
  sub.build(b);
  for (Ring& r : b.segment(0).rings) r.points = models::ellipse(8, 1, 1);
  const Mesh& m = sub.build(b);
  EXPECT_TRUE(sub.stats().topologyBuilt);
  EXPECT_EQ(sub.stats().cageVertices, 4 * 8 + 2);
  EXPECT_EQ(measure(m).boundaryEdges, 0);
}

TEST(Subdivision, RejectsABadBodyLikeTheCardinalPath) {
  Body b = models::straightTube(6, 6, 1, 2, true);
  b.segment(0).rings[2].points[0].x() = std::nan("");
  SubdivisionSurface sub(5);
  EXPECT_THROW(sub.build(b), ModelError);
  EXPECT_THROW(sub.build(Body()), ModelError);
  EXPECT_THROW(SubdivisionSurface(1), std::invalid_argument);
}

TEST(Surfacer, MakesEachSmoothing) {
  const Body b = models::bentChain(2, 5, 6, 30);
  Surfacer cardinal(Smoothing::Cardinal, 5), sub(Smoothing::Subdivision, 5),
      interp(Smoothing::SubdivisionInterpolating, 5);
  const Mesh& c = cardinal.build(b);
  EXPECT_LT(farthestControlPoint(b, c), 1e-12);
  EXPECT_GT(farthestControlPoint(b, sub.build(b)), 1e-3);
  EXPECT_LT(farthestControlPoint(b, interp.build(b)), 1e-9);
  EXPECT_EQ(cardinal.patches(), sub.patches());
}
