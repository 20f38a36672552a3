#include "human/body.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_models.h"

using namespace human;
using Eigen::Vector3d;

namespace {

// Expects validate() to throw a message containing every one of `parts`.
void expectRejected(const Body& b, std::initializer_list<const char*> parts) {
  try {
    b.validate();
    FAIL() << "the body was accepted";
  } catch (const ModelError& e) {
    for (const char* p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}

Body threeSegments() {
  Body b = models::bentChain(3, 4, 6, 0);
  b.segment(0).name = "thigh";
  b.segment(1).name = "shank";
  b.segment(2).name = "foot";
  return b;
}

}  // namespace

TEST(Body, WorldTransformsFollowTheDesignConvention) {
  Body b = threeSegments();
  b.root = Eigen::Isometry3d(Eigen::Translation3d(1, 2, 3));
  b.segment(1).pose = Vector3d(M_PI / 2, 0, 0);  // flex the shank 90 degrees about x
  const auto w = b.worldTransforms();
  EXPECT_LT((w[0].translation() - Vector3d(1, 2, 3)).norm(), 1e-12);
  EXPECT_LT((w[1].translation() - Vector3d(1, 2, 4)).norm(), 1e-12);
  // R_x(90) takes +z to -y: the distal end of the shank is at (1, 1, 4).
  EXPECT_LT((w[1] * Vector3d(0, 0, 1) - Vector3d(1, 1, 4)).norm(), 1e-12);
  EXPECT_LT((w[2].translation() - Vector3d(1, 1, 4)).norm(), 1e-12);
}

TEST(Body, JointRotationAppliesTwistThenFlexionThenLateral) {
  const Vector3d a(0.3, -0.5, 0.7);
  const Eigen::Matrix3d expected =
      (Eigen::AngleAxisd(a.y(), Vector3d::UnitY()) * Eigen::AngleAxisd(a.x(), Vector3d::UnitX()) *
       Eigen::AngleAxisd(a.z(), Vector3d::UnitZ()))
          .toRotationMatrix();
  EXPECT_LT((jointRotation(a) - expected).norm(), 1e-15);
}

TEST(Body, RingTransformScalesThenTwistsThenTiltsThenLifts) {
  Ring r;
  r.tz = 2;
  r.tilt = M_PI / 2;
  r.twist = M_PI / 2;
  r.sx = 3;
  r.points = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  // (1,0) -> scale (3,0,0) -> twist (0,3,0) -> tilt about x (0,0,3) -> lift (0,0,5)
  EXPECT_LT((r.point(0) - Vector3d(0, 0, 5)).norm(), 1e-12);
}

TEST(Body, TraversalAndLookup) {
  Body b;
  Segment s;
  s.name = "pelvis";
  b.addSegment(s);
  for (const char* n : {"torso", "left_hip", "right_hip"}) {
    s.name = n;
    s.parent = 0;
    b.addSegment(s);
  }
  s.name = "left_thigh";
  s.parent = 2;
  b.addSegment(s);
  EXPECT_EQ(b.find("left_hip"), 2);
  EXPECT_EQ(b.find("nobody"), -1);
  EXPECT_EQ(b.preorder(), (std::vector<int>{0, 1, 2, 4, 3}));
  EXPECT_EQ(b.siblings(2), (std::vector<int>{1, 3}));
  EXPECT_TRUE(b.inSubtree(4, 2));
  EXPECT_FALSE(b.inSubtree(4, 3));
  const auto chains = b.chains();
  ASSERT_EQ(chains.size(), 4u);  // pelvis | torso | left hip + thigh | right hip
  EXPECT_EQ(chains[2].segments, (std::vector<int>{2, 4}));
}

TEST(Body, JointLimitsClampAndReport) {
  Body b = threeSegments();
  b.segment(1).limits[0] = std::make_pair(0.0, 2.5);
  const ClampReport r = b.setPose(1, Vector3d(3.0, 0.2, 0));
  ASSERT_TRUE(r.clamped());
  EXPECT_EQ(r.items[0].axis, 0);
  EXPECT_DOUBLE_EQ(r.items[0].requested, 3.0);
  EXPECT_DOUBLE_EQ(b.segment(1).pose.x(), 2.5);
  EXPECT_DOUBLE_EQ(b.segment(1).pose.y(), 0.2);
  EXPECT_FALSE(b.setPose(1, Vector3d(1, 0, 0)).clamped());
  EXPECT_THROW(b.setPose(1, Vector3d(NAN, 0, 0)), ModelError);
}

TEST(Body, MirrorIsTheReflectionAndKeepsRingsCounterClockwise) {
  Body b = threeSegments();
  Segment m;
  m.name = "left_thigh";
  m.parent = 2;
  m.mirrorOf = 0;
  b.addSegment(m);
  b.segment(0).rings[1].twist = 0.3;
  b.segment(0).rings[1].points[1] = Eigen::Vector2d(0.5, 0.1);
  b.syncMirrors();
  const Segment& l = b.segment(3);
  ASSERT_EQ(l.rings.size(), b.segment(0).rings.size());
  EXPECT_DOUBLE_EQ(l.rings[1].twist, -0.3);
  const int n = static_cast<int>(l.rings[1].points.size());
  for (int j = 0; j < n; ++j) {
    const Vector3d p = l.rings[1].point(j);
    const Vector3d q = b.segment(0).rings[1].point((n - j) % n);
    EXPECT_LT((p - Vector3d(-q.x(), q.y(), q.z())).norm(), 1e-12);
  }
  EXPECT_NO_THROW(b.validate());
}

TEST(Validation, RingsOfDifferentPointCountsInOneChainAreRejectedNamingTheSegment) {
  Body b = threeSegments();
  b.segment(1).rings[2].points = models::ellipse(5, 0.2, 0.2);
  expectRejected(b, {"'shank'", "ring 2", "5 points"});
}

TEST(Validation, AChainOfFewerThanFourRingsIsRejected) {
  Body b = models::straightTube(3, 6, 1, 1, true);
  b.segment(0).name = "stub";
  expectRejected(b, {"'stub'", "3 rings", "at least 4"});
}

TEST(Validation, FewerThanFourPointsAreRejected) {
  Body b = threeSegments();
  for (Ring& r : b.segment(2).rings) r.points = models::ellipse(3, 0.2, 0.2);
  expectRejected(b, {"'foot'", "3 points"});
}

TEST(Validation, NaNAndInfiniteParametersAreRejectedNamingTheSegment) {
  {
    Body b = threeSegments();
    b.segment(1).rings[1].points[2].x() = NAN;
    expectRejected(b, {"'shank'", "not a finite number"});
  }
  {
    Body b = threeSegments();
    b.segment(2).rings[0].tilt = INFINITY;
    expectRejected(b, {"'foot'", "not a finite number"});
  }
  {
    Body b = threeSegments();
    b.segment(0).pose.y() = NAN;
    expectRejected(b, {"'thigh'", "finite"});
  }
  {
    Body b = threeSegments();
    b.segment(1).length = -INFINITY;
    expectRejected(b, {"'shank'", "length"});
  }
}

TEST(Validation, ClockwiseRingsAreRejected) {
  Body b = threeSegments();
  auto& p = b.segment(1).rings[1].points;
  std::reverse(p.begin(), p.end());
  expectRejected(b, {"'shank'", "clockwise"});
}
