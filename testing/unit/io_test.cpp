#include "human/io.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "test_models.h"

using namespace human;

namespace {

const char* kSmall = R"({
  "format": "human-model", "version": 1, "name": "small",
  "segments": [
    {"name": "a", "parent": null, "length": 1,
     "rings": [
       {"tz": 0, "sx": 0, "sy": 0, "points": [[1,0],[0,1],[-1,0],[0,-1]]},
       {"tz": 0.3, "points": [[1,0],[0,1],[-1,0],[0,-1]]},
       {"tz": 0.6, "points": [[1,0],[0,1],[-1,0],[0,-1]]},
       {"tz": 1, "sx": 0, "sy": 0, "points": [[1,0],[0,1],[-1,0],[0,-1]]}
     ]},
    {"name": "b", "parent": "a", "length": 1, "pose_deg": [200, 0, 0],
     "limits_deg": {"rx": [0, 150]}, "mirror_of": "a"}
  ]
})";

double maxDifference(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  double d = 0;
  for (int i = 0; i < 16; ++i) d = std::max(d, std::abs(a.data()[i] - b.data()[i]));
  return d;
}

std::string errorOf(const std::string& text) {
  try {
    parseBody(text, "m.json");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(ModelFile, ReadsSegmentsRingsMirrorsAndClampsPostureToLimits) {
  std::vector<std::string> warnings;
  const Body b = parseBody(kSmall, "m.json", &warnings);
  ASSERT_EQ(b.size(), 2);
  EXPECT_EQ(b.segment(1).mirrorOf, 0);
  EXPECT_EQ(b.segment(1).rings.size(), 4u);
  EXPECT_NEAR(b.segment(1).pose.x(), 150 * M_PI / 180, 1e-12);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("m.json:11:59:"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("clamped from 200 to 150"), std::string::npos) << warnings[0];
}

TEST(ModelFile, SaveThenLoadGivesTheSameModel) {
  const Body a = loadBody(models::defaultFigurePath());
  const std::string text = formatBody(a);
  const Body b = parseBody(text, "again");
  EXPECT_EQ(formatBody(b), text);
  ASSERT_EQ(a.size(), b.size());
  for (int i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.segment(i).name, b.segment(i).name);
    EXPECT_LT(maxDifference(a.localTransform(i).matrix(), b.localTransform(i).matrix()), 1e-12);
    ASSERT_EQ(a.segment(i).rings.size(), b.segment(i).rings.size());
    for (size_t r = 0; r < a.segment(i).rings.size(); ++r) {
      EXPECT_EQ(a.segment(i).rings[r].points, b.segment(i).rings[r].points);
      EXPECT_NEAR(a.segment(i).rings[r].tilt, b.segment(i).rings[r].tilt, 1e-15);
    }
  }
  EXPECT_LT(maxDifference(a.root.matrix(), b.root.matrix()), 1e-12);
}

TEST(ModelFile, SaveIsAtomicAndLeavesNoTemporaryFile) {
  const std::string path = ::testing::TempDir() + "/atomic_model.json";
  const Body a = parseBody(kSmall, "m.json");
  saveBody(a, path);
  saveBody(a, path);
  const Body b = loadBody(path);
  EXPECT_EQ(formatBody(a), formatBody(b));
  std::ifstream tmp(path + ".tmp." + std::to_string(::getpid()));
  EXPECT_FALSE(tmp.good());
  std::remove(path.c_str());
}

TEST(ModelFile, ErrorsNameFileLineAndColumn) {
  EXPECT_EQ(errorOf(""), "m.json:1:1: the file is empty; expected a JSON object");
  EXPECT_EQ(errorOf("{\n  \"format\": \"human-model\",\n  \"version\": 1,\n  oops"),
            "m.json:4:3: expected a member name in double quotes, found 'o'");
  EXPECT_EQ(errorOf("{\"format\": \"human-model\", \"version\": 2, \"segments\": []}"),
            "m.json:1:38: version 2 is not supported (this program reads 1)");
  EXPECT_EQ(errorOf("[1, 2"), "m.json:1:6: the file ends early; expected ',' or ']' in an array");
  EXPECT_EQ(errorOf("{\"a\": NaN}"),
            "m.json:1:7: NaN and Infinity are not numbers a model may hold");
  EXPECT_EQ(errorOf("{\"a\": 1e999}"), "m.json:1:7: the number 1e999 is too large");
  EXPECT_EQ(errorOf("{\"a\": 1, \"a\": 2}"), "m.json:1:10: the member \"a\" appears twice");
}

TEST(ModelFile, SemanticErrorsNameTheSegmentAndItsPlace) {
  std::string t = kSmall;
  t.replace(t.find("\"parent\": \"a\""), 13, "\"parent\": \"zz\"");
  EXPECT_NE(errorOf(t).find("m.json:11:29: segment 'b': its parent 'zz' is not defined"),
            std::string::npos)
      << errorOf(t);
  t = kSmall;
  t.replace(t.find("\"name\": \"b\""), 11, "\"name\": \"a\"");
  EXPECT_NE(errorOf(t).find("m.json:11:14: the segment name 'a' is used twice"), std::string::npos)
      << errorOf(t);
  t = kSmall;
  t.replace(t.find("[0,-1]]},\n       {\"tz\": 0.6"), 6, "[0,-1],[0.5,-0.5]");
  EXPECT_NE(errorOf(t).find(
                "m.json:4:5: segment 'a': ring 1 has 5 points but the other rings of its chain"),
            std::string::npos)
      << errorOf(t);
  t = kSmall;
  t.replace(t.find("\"lenght\"") == std::string::npos ? t.find("\"length\": 1,") : 0, 12,
            "\"lenght\": 1,");
  EXPECT_NE(errorOf(t).find("unknown member \"lenght\""), std::string::npos) << errorOf(t);
}
