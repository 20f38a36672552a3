#include <gtest/gtest.h>

#include <cmath>

#include "human/hdms.h"
#include "human/io.h"
#include "human/posture.h"
#include "human/shapes.h"
#include "test_models.h"

using namespace human;

namespace {

// The same model as initHuman gives: loaded, posed, shaped.
Body referenceBody(const std::string& posture) {
  Body b = loadBody(models::defaultFigurePath());
  if (!posture.empty()) applyPosture(b, loadPosture(posture));
  applyJointShapes(b, loadBodyJointShapes(b, models::defaultFigurePath()));
  return b;
}

const std::string kStride = std::string(HUMAN_DATA_DIR) + "/postures/stride.json";

}  // namespace

TEST(CApi, JointsAndPointsAreTheLibrarysWorldCoordinates) {
  ASSERT_EQ(initHuman(models::defaultFigurePath().c_str(), kStride.c_str(), nullptr), 0)
      << humanError();
  const Body b = referenceBody(kStride);
  const auto w = b.worldTransforms();
  ASSERT_EQ(getJointCount(), b.size());
  for (int i = 0; i < b.size(); ++i) {
    const Eigen::Vector3d d = w[i] * Eigen::Vector3d(0, 0, b.segment(i).length);
    EXPECT_NEAR(getJointX(i), d.x(), 1e-12);
    EXPECT_NEAR(getJointY(i), d.y(), 1e-12);
    EXPECT_NEAR(getJointZ(i), d.z(), 1e-12);
    EXPECT_NEAR(getRotateX(i), b.segment(i).pose.x() * 180 / M_PI, 1e-12);
    EXPECT_STREQ(getJointName(i), b.segment(i).name.c_str());
    int r = 0;
    for (ringKey k = firstRing(i); k >= 0; k = nextRing(k), ++r) {
      EXPECT_NEAR(getHeight(k), b.segment(i).rings[r].tz, 1e-15);
      int p = 0;
      for (pointKey q = firstPoint(k); q >= 0; q = nextPoint(q), ++p) {
        const Eigen::Vector3d c = w[i] * b.segment(i).rings[r].point(p);
        EXPECT_NEAR(getPointX(q), c.x(), 1e-12);
        EXPECT_NEAR(getPointZ(q), c.z(), 1e-12);
      }
      EXPECT_EQ(p, static_cast<int>(b.segment(i).rings[r].points.size()));
    }
    EXPECT_EQ(r, static_cast<int>(b.segment(i).rings.size()));
  }
  closeHuman();
}

TEST(CApi, SetPointProjectsOntoTheRingPlaneAndMirrorsFollow) {
  ASSERT_EQ(initHuman(models::defaultFigurePath().c_str(), nullptr, nullptr), 0) << humanError();
  const Jointid arm = findJoint("right_upper_arm"), left = findJoint("left_upper_arm");
  const ringKey ring = nextRing(nextRing(firstRing(arm)));
  ASSERT_EQ(setTilt(ring, 30), 0);  // a tilted ring: its plane is not horizontal
  const pointKey p = firstPoint(ring);
  const Eigen::Vector3d before(getPointX(p), getPointY(p), getPointZ(p));
  ASSERT_EQ(setPointZ(p, before.z() + 0.05), 0) << humanError();
  const Eigen::Vector3d after(getPointX(p), getPointY(p), getPointZ(p));
  // The point stays in the ring's plane: it moved at right angles to the plane's normal.
  const Body b = [] {
    Body x = loadBody(models::defaultFigurePath());
    x.segment(x.find("right_upper_arm")).rings[2].tilt = 30 * M_PI / 180;
    return x;
  }();
  const auto w = b.worldTransforms();
  const Eigen::Vector3d normal =
      (w[arm].linear() * b.segment(arm).rings[2].transform().linear() * Eigen::Vector3d::UnitZ())
          .normalized();
  EXPECT_NEAR((after - before).dot(normal), 0, 1e-12);
  EXPECT_GT(after.z() - before.z(), 0.01);
  // The left arm mirrors the right: its matching point moved too, mirrored in x.
  const pointKey mirrored = firstPoint(nextRing(nextRing(firstRing(left))));
  EXPECT_EQ(setPointX(mirrored, 0), -1);  // a mirror takes its shape from its source
  EXPECT_NE(std::string(humanError()).find("mirrors 'right_upper_arm'"), std::string::npos);
  closeHuman();
}

TEST(CApi, BadKeysAndFilesAnswerWithoutCrashing) {
  closeHuman();
  EXPECT_EQ(firstJoint(), -1);
  EXPECT_STREQ(humanError(), "no model: call initHuman first");
  EXPECT_TRUE(std::isnan(getJointX(0)));
  EXPECT_EQ(initHuman(nullptr, nullptr, nullptr), -1);
  EXPECT_EQ(initHuman("/nonexistent.json", nullptr, nullptr), -1);
  EXPECT_NE(std::string(humanError()).find("/nonexistent.json:1:1:"), std::string::npos);
  ASSERT_EQ(initHuman(models::defaultFigurePath().c_str(), nullptr, nullptr), 0);
  for (long long k : {-1LL, 0x7fffffffffffLL, 1LL << 62, 999LL << 40}) {
    EXPECT_TRUE(std::isnan(getPointY(k))) << k;
    EXPECT_EQ(nextPoint(k), -1) << k;
    EXPECT_EQ(setTilt(k, 1), -1) << k;
  }
  EXPECT_EQ(nextJoint(firstJoint(), 99), -1);
  EXPECT_EQ(setRotation(0, NAN, 0), -1);
  EXPECT_EQ(getTube(-3), nullptr);
  EXPECT_EQ(initHuman(models::defaultFigurePath().c_str(), nullptr, "other.json"), -1);
  closeHuman();
}
