#include "human/digitized.h"

#include <gtest/gtest.h>

#include "human/io.h"
#include "test_models.h"

using namespace human;

namespace {

constexpr double kDeg = M_PI / 180;

std::string errorOf(const std::string& text) {
  try {
    Body b = models::bentChain(2, 4, 6, 0);
    applyDigitized(b, parseDigitized(text, "d.dig"), "d.dig");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(Digitized, ReadsTheFormAsThesis73PrintsIt) {
  // Laid out as in the thesis: "(segment_id rx ry rz shape-description)" with
  // "( ring1 tz ( x1 y1 x2 y2 ....) ... ringm tz ( x1 y1 x2 y2 ....))".
  const std::string text =
      "(seg1 20 -5 10\n"
      "    ( ring1 0.1 ( 0.2 0 0 0.15 -0.2 0 0 -0.15)\n"
      "      ring2 0.4 ( 0.25 0 0 0.2 -0.25 0 0 -0.2)\n"
      "      ring3 0.6 ( 0.2 0 0 0.15 -0.2 0 0 -0.15)\n"
      "      ring4 1 ( 0 0 0 0 0 0 0 0)))\n";
  const auto entries = parseDigitized(text, "d.dig");
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].segment, "seg1");
  EXPECT_NEAR(entries[0].angles.x(), 20 * kDeg, 1e-15);
  ASSERT_EQ(entries[0].rings.size(), 4u);
  EXPECT_EQ(entries[0].rings[1].tz, 0.4);
  EXPECT_EQ(entries[0].rings[1].points[1], Eigen::Vector2d(0, 0.2));
  Body b = models::bentChain(2, 4, 4, 0);
  applyDigitized(b, entries, "d.dig");
  EXPECT_NEAR(b.segment(1).pose.y(), -5 * kDeg, 1e-15);
  EXPECT_EQ(b.segment(1).rings.size(), 4u);
  EXPECT_EQ(b.segment(1).rings[2].points[0], Eigen::Vector2d(0.2, 0));
}

TEST(Digitized, WriteThenReadGivesTheSameSurface) {
  Body a = models::bentChain(3, 4, 6, 25);
  a.segment(1).rings[1].twist = 0.3;  // in-plane: folded into the points
  a.segment(1).rings[2].sx = 1.4;
  a.segment(2).pose = Eigen::Vector3d(0.1, -0.2, 0.3);
  std::vector<std::string> dropped;
  const std::string text = formatDigitized(a, &dropped);
  EXPECT_TRUE(dropped.empty());
  Body b = models::bentChain(3, 4, 6, 0);  // other angles, the same tree
  applyDigitized(b, parseDigitized(text, "d.dig"), "d.dig");
  const auto wa = a.worldTransforms(), wb = b.worldTransforms();
  for (int s = 0; s < a.size(); ++s) {
    EXPECT_LT((a.segment(s).pose - b.segment(s).pose).norm(), 1e-14);
    for (size_t r = 0; r < a.segment(s).rings.size(); ++r) {
      for (size_t p = 0; p < a.segment(s).rings[r].points.size(); ++p) {
        EXPECT_LT((wa[s] * a.segment(s).rings[r].point(p) - wb[s] * b.segment(s).rings[r].point(p))
                      .norm(),
                  1e-14);
      }
    }
  }
  EXPECT_EQ(formatDigitized(b), text);
  a.segment(0).rings[1].tilt = 0.2;
  formatDigitized(a, &dropped);
  EXPECT_EQ(dropped, std::vector<std::string>{"seg0 ring 1"});
}

TEST(Digitized, ErrorsNameTheirPlace) {
  EXPECT_EQ(errorOf("(seg0 1 2"), "d.dig:1:10: expected rz (degrees), found the end of the file");
  EXPECT_EQ(errorOf("seg0 1 2 3 ()"), "d.dig:1:1: expected '(' to start a segment, found 'seg0'");
  EXPECT_EQ(errorOf("(seg0 1 x 3 ())"), "d.dig:1:9: expected ry (degrees), found 'x'");
  EXPECT_EQ(errorOf("(seg0 1 2 3 (ring2 0 (1 0 0 1 -1 0 0 -1)))"),
            "d.dig:1:14: expected ring1 or ')', found 'ring2'");
  EXPECT_EQ(errorOf("(seg0 0 0 0\n (ring1 0 (1 0 0 1 -1))))"),
            "d.dig:2:22: ring1 has an odd number of coordinates (x y pairs)");
  EXPECT_EQ(errorOf("(knee 0 0 0 ())"), "d.dig:1:1: segment 'knee' is not in the model");
  EXPECT_EQ(errorOf("(seg0 0 0 0 ())\n(0 0 0 0 ())"),
            "d.dig:2:1: segment 'seg0' is described twice (first at line 1)");
  EXPECT_EQ(errorOf("(seg1 0 0 0 (ring1 0 (1 0 0 1 -1 0 0 -1) ring2 1 (1 0 0 1 -1 0 0 -1)))"),
            "d.dig:1:1: segment 'seg1': ring 0 has 4 points but the other rings of its chain (from "
            "'seg0') have 6");
  EXPECT_EQ(errorOf("(seg1 0 0 0 (ring1 0 (1 0 0 -1 -1 0 0 1 0.5 0.5 0.2 0.7)))"),
            "d.dig:1:1: segment 'seg1': ring 0 runs clockwise; points must run counter-clockwise "
            "seen from +z");
  EXPECT_EQ(errorOf("(seg0 0 0 1e999 ())"), "d.dig:1:11: the number '1e999' is too large");
}
