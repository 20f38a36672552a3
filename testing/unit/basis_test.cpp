#include "human/basis.h"

#include <gtest/gtest.h>

#include <random>

using Eigen::Vector3d;
using namespace human;

namespace {

Vector3d randomPoint(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-10, 10);
  return {u(rng), u(rng), u(rng)};
}

}  // namespace

TEST(CardinalBasis, EndConditionsHoldForAnyTension) {
  std::mt19937 rng(7);
  for (double a : {0.5, 0.25, 0.8, 1.0}) {
    for (int trial = 0; trial < 50; ++trial) {
      const Vector3d p1 = randomPoint(rng), p2 = randomPoint(rng), p3 = randomPoint(rng),
                     p4 = randomPoint(rng);
      EXPECT_LT((cardinalCurve(p1, p2, p3, p4, 0, a) - p2).norm(), 1e-12);
      EXPECT_LT((cardinalCurve(p1, p2, p3, p4, 1, a) - p3).norm(), 1e-12);
      EXPECT_LT((cardinalCurveTangent(p1, p2, p3, p4, 0, a) - a * (p3 - p1)).norm(), 1e-12);
      EXPECT_LT((cardinalCurveTangent(p1, p2, p3, p4, 1, a) - a * (p4 - p2)).norm(), 1e-12);
    }
  }
}

TEST(CardinalBasis, WeightsSumToOneSoTheCurveIsAffineInvariant) {
  for (double t = 0; t <= 1; t += 0.125) {
    EXPECT_NEAR(cardinalWeights(t).sum(), 1, 1e-15);
    EXPECT_NEAR(cardinalDerivativeWeights(t).sum(), 0, 1e-15);
  }
}

TEST(CardinalBasis, CollinearEvenlySpacedPointsGiveAStraightEvenLine) {
  const Vector3d o(1, 2, 3), d(0.3, -0.7, 0.2);
  for (int k = 0; k <= 16; ++k) {
    const double t = k / 16.0;
    const Vector3d c = cardinalCurve(o, o + d, o + 2 * d, o + 3 * d, t);
    // Catmull-Rom (a = 0.5) reproduces the line with uniform speed.
    EXPECT_LT((c - (o + (1 + t) * d)).norm(), 1e-12) << "t = " << t;
    EXPECT_LT((cardinalCurveTangent(o, o + d, o + 2 * d, o + 3 * d, t) - d).norm(), 1e-12);
    // Any tension keeps it on the line.
    const Vector3d c2 = cardinalCurve(o, o + d, o + 2 * d, o + 3 * d, t, 0.8) - o;
    EXPECT_LT((c2 - c2.dot(d) / d.squaredNorm() * d).norm(), 1e-12);
  }
}

TEST(CardinalBasis, PatchEqualsTheThesisMatrixForm) {
  std::mt19937 rng(3);
  PatchControl g;
  for (auto& row : g.g) {
    for (auto& p : row) p = randomPoint(rng);
  }
  const double a = 0.5;
  const Eigen::Matrix4d M = cardinalMatrix(a);
  for (double u : {0.0, 0.3, 0.77, 1.0}) {
    for (double v : {0.0, 0.5, 0.91, 1.0}) {
      const PatchSample s = evaluatePatch(g, u, v, a);
      const Eigen::RowVector4d U(u * u * u, u * u, u, 1), V(v * v * v, v * v, v, 1);
      const Eigen::RowVector4d dU(3 * u * u, 2 * u, 1, 0), dV(3 * v * v, 2 * v, 1, 0);
      for (int c = 0; c < 3; ++c) {
        Eigen::Matrix4d G;
        for (int i = 0; i < 4; ++i) {
          for (int j = 0; j < 4; ++j) G(i, j) = g.g[i][j][c];
        }
        EXPECT_NEAR(s.position[c], U * M * G * M.transpose() * V.transpose(), 1e-11);
        EXPECT_NEAR(s.du[c], dU * M * G * M.transpose() * V.transpose(), 1e-11);
        EXPECT_NEAR(s.dv[c], U * M * G * M.transpose() * dV.transpose(), 1e-11);
      }
    }
  }
}

TEST(CardinalBasis, PatchCornersAreTheInnerControlPoints) {
  std::mt19937 rng(5);
  PatchControl g;
  for (auto& row : g.g) {
    for (auto& p : row) p = randomPoint(rng);
  }
  EXPECT_LT((evaluatePatch(g, 0, 0).position - g.g[1][1]).norm(), 1e-12);
  EXPECT_LT((evaluatePatch(g, 1, 0).position - g.g[2][1]).norm(), 1e-12);
  EXPECT_LT((evaluatePatch(g, 0, 1).position - g.g[1][2]).norm(), 1e-12);
  EXPECT_LT((evaluatePatch(g, 1, 1).position - g.g[2][2]).norm(), 1e-12);
}
