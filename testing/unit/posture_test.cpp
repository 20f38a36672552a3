#include "human/posture.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "human/io.h"
#include "test_models.h"

using namespace human;

namespace {

constexpr double kDeg = M_PI / 180;

// Largest element difference; element by element (GCC 12 warns falsely on a 4x4 norm here).
double maxDifference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  double d = 0;
  for (int i = 0; i < 16; ++i) d = std::max(d, std::abs(a.data()[i] - b.data()[i]));
  return d;
}

std::string errorOf(const std::string& text) {
  try {
    parsePosture(text, "p.json");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string applyError(Body body, const std::string& text) {
  try {
    applyPosture(body, parsePosture(text, "p.json"));
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(JointAngles, InvertJointRotationEverywhereIncludingGimbalLock) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> any(-M_PI, M_PI), half(-M_PI / 2, M_PI / 2);
  for (int k = 0; k < 2000; ++k) {
    Eigen::Vector3d a(half(rng), any(rng), any(rng));
    if (k % 10 == 0) a.x() = (k % 20 == 0 ? 1 : -1) * M_PI / 2;                       // gimbal lock
    if (k % 10 == 5) a.x() = (k % 20 == 5 ? 1 : -1) * (M_PI / 2 - 1e-5 * half(rng));  // near it
    const Eigen::Matrix3d r = jointRotation(a);
    const Eigen::Vector3d b = jointAngles(r);
    EXPECT_LT((jointRotation(b) - r).norm(), 1e-12) << a.transpose();
    if (std::abs(std::cos(a.x())) > 1e-3) {
      EXPECT_LT((a - b).norm(), 1e-9) << a.transpose();
    }
  }
}

TEST(PostureFile, LoadSaveLoadIsExactAndCloseToWhatWasSaved) {
  Body body = loadBody(models::defaultFigurePath());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int i = 0; i < body.size(); ++i)
    body.segment(i).pose = Eigen::Vector3d(u(rng), u(rng), u(rng));
  body.root.translate(Eigen::Vector3d(0.25, -1.0 / 3, 0.1));
  body.root.rotate(jointRotation(Eigen::Vector3d(0.1, 0.7, -0.3)));
  const Posture p = postureOfBody(body);
  const Posture q = parsePosture(formatPosture(p), "saved.json");
  const Posture r = parsePosture(formatPosture(q), "saved-again.json");
  EXPECT_EQ(formatPosture(r), formatPosture(q));
  ASSERT_EQ(q.joints.size(), p.joints.size());
  for (size_t k = 0; k < p.joints.size(); ++k) {
    EXPECT_EQ(q.joints[k].segment, p.joints[k].segment);
    EXPECT_LT((q.joints[k].angles - p.joints[k].angles).norm(), 1e-14);
    EXPECT_EQ(r.joints[k].angles, q.joints[k].angles);  // bit for bit
  }
  EXPECT_LT(maxDifference(q.root->transform(), p.root->transform()), 1e-14);
  EXPECT_EQ(r.root->position, q.root->position);
  EXPECT_EQ(r.root->angles, q.root->angles);
  EXPECT_EQ(q.joints[1].line, 9);  // the line of "lower_torso" in the text
}

TEST(PostureFile, ApplySetsListedJointsKeepsTheOthersAndClampsToLimits) {
  Body body = loadBody(models::defaultFigurePath());
  const int shank = body.find("right_shank"), thigh = body.find("right_thigh");
  ASSERT_TRUE(body.segment(shank).limits[0]);
  const double hi = body.segment(shank).limits[0]->second;  // the knee's largest flexion
  body.segment(thigh).pose = Eigen::Vector3d(0.2, 0, 0);
  char text[200];
  std::snprintf(text, sizeof text,
                "{\"format\": \"human-posture\", \"version\": 1,\n"
                "    \"joints\": {\"right_shank\": [%.17g, 0, 10]}}",
                hi / kDeg + 40);
  std::vector<std::string> warnings;
  applyPosture(body, parsePosture(text, "p.json"), &warnings);
  EXPECT_NEAR(body.segment(shank).pose.x(), hi, 1e-12);
  EXPECT_NEAR(body.segment(shank).pose.z(), 10 * kDeg, 1e-12);
  EXPECT_NEAR(body.segment(thigh).pose.x(), 0.2, 1e-15);
  ASSERT_EQ(warnings.size(), 1u);
  char want[200];
  std::snprintf(want, sizeof want,
                "p.json:2:16: rx of 'right_shank' clamped from %g to %g degrees (its limit)",
                hi / kDeg + 40, hi / kDeg);
  EXPECT_EQ(warnings[0], want);

  std::string unclamped = text;
  unclamped.replace(unclamped.find("\"joints\""), 0, "\"clamp_to_limits\": false, ");
  applyPosture(body, parsePosture(unclamped, "p.json"));
  EXPECT_NEAR(body.segment(shank).pose.x(), hi + 40 * kDeg, 1e-12);
}

TEST(PostureFile, UnknownSegmentNamesItsPlaceAndLeavesTheBodyAlone) {
  Body body = loadBody(models::defaultFigurePath());
  const std::string before = formatBody(body);
  const std::string text =
      "{\"format\": \"human-posture\", \"version\": 1,\n"
      " \"root\": {\"position\": [5, 5, 5], \"rotation_deg\": [0, 0, 0]},\n"
      " \"joints\": {\"right_shank\": [-30, 0, 0],\n"
      "            \"right_shin\": [10, 0, 0]}}";
  try {
    applyPosture(body, parsePosture(text, "p.json"));
    FAIL() << "accepted";
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()),
              "p.json:4:13: segment 'right_shin' is not in the model 'default figure'");
  }
  EXPECT_EQ(formatBody(body), before);
}

TEST(PostureFile, ErrorsNameFileLineAndColumn) {
  EXPECT_EQ(errorOf(""), "p.json:1:1: the file is empty; expected a JSON object");
  EXPECT_EQ(errorOf("{\"format\": \"human-model\", \"version\": 1, \"joints\": {}}"),
            "p.json:1:12: \"format\" must be \"human-posture\"");
  EXPECT_EQ(errorOf("{\"format\": \"human-posture\", \"version\": 3, \"joints\": {}}"),
            "p.json:1:40: version 3 is not supported (this program reads 1)");
  EXPECT_EQ(
      errorOf("{\"format\": \"human-posture\", \"version\": 1,\n \"joints\": {\"a\": [1, 2]}}"),
      "p.json:2:18: the angles of 'a' must have 3 numbers, not 2");
  EXPECT_EQ(
      errorOf(
          "{\"format\": \"human-posture\", \"version\": 1,\n \"joints\": {\"a\": [1, \"2\", 3]}}"),
      "p.json:2:22: the angles of 'a' must be a number, not a string");
  EXPECT_EQ(errorOf("{\"format\": \"human-posture\", \"version\": 1, \"joint\": {}}"),
            "p.json:1:43: unknown member \"joint\" in the posture file (known: format, version, "
            "model, notes, clamp_to_limits, root, joints)");
  EXPECT_EQ(
      applyError(loadBody(models::defaultFigurePath()),
                 "{\"format\": \"human-posture\", \"version\": 1, \"joints\": {\"\": [0,0,0]}}"),
      "p.json:1:54: a joint has an empty segment name");
}

TEST(SaveWithBackup, KeepsThePreviousFileAsBak) {
  const std::string path = ::testing::TempDir() + "/backup_posture.json";
  std::remove(path.c_str());
  std::remove((path + ".bak").c_str());
  Body body = loadBody(models::defaultFigurePath());
  Posture first = postureOfBody(body);
  savePosture(first, path);
  std::ifstream noBak(path + ".bak");
  EXPECT_FALSE(noBak.good()) << "a first save has nothing to back up";
  body.segment(3).pose.x() = 0.5;
  const Posture second = postureOfBody(body);
  savePosture(second, path);
  EXPECT_EQ(formatPosture(loadPosture(path)), formatPosture(second));
  EXPECT_EQ(formatPosture(loadPosture(path + ".bak")), formatPosture(first));
  std::remove(path.c_str());
  std::remove((path + ".bak").c_str());
}
