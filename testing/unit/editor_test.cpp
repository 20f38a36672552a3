// The modeller's model side without VTK: undoable commands, mirror editing, joint limits, ring
// insertion and deletion, the grid curves, and the slot files.
#include "human/editor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "human/basis.h"
#include "human/grid.h"
#include "human/io.h"
#include "human/slots.h"
#include "human/tessellate.h"
#include "test_models.h"

using namespace human;
using Eigen::Vector3d;

namespace {

constexpr double kDeg = M_PI / 180;

bool sameBody(const Body& a, const Body& b) {
  if (a.size() != b.size() || !(a.root.matrix() == b.root.matrix())) return false;
  for (int i = 0; i < a.size(); ++i) {
    if (!Editor::sameSegment(a.segment(i), b.segment(i))) return false;
  }
  return true;
}

Body figure() { return loadBody(models::defaultFigurePath()); }

}  // namespace

TEST(Editor, EveryEditIsUndoneAndRedoneBitForBit) {
  const Body start = figure();
  Editor e(start);
  const int arm = start.find("right_upper_arm"), thigh = start.find("right_thigh");
  const int shank = start.find("right_shank"), pelvis = start.find("pelvis");
  e.rotateJoint(arm, Vector3d(-0.3, 0.2, 0.1));
  ASSERT_TRUE(e.movePoint(thigh, 3, 1, Vector3d(0.01, -0.02, 0.03)));
  ASSERT_TRUE(e.moveRing(thigh, 2, 0.01, 0.1, 1.1));
  ASSERT_TRUE(e.changeRing(shank, 1, 1.2, 0.3, 0.9));
  ASSERT_TRUE(e.changeSegment(shank, 1.1, 0.95, 1.05));
  ASSERT_TRUE(e.insertRing(thigh, 2));
  ASSERT_TRUE(e.deleteRing(arm, 1));
  Eigen::Isometry3d root = start.root;
  root.rotate(Eigen::AngleAxisd(0.4, Vector3d::UnitZ()));
  e.setRoot(root);
  e.rotateJoint(pelvis, Vector3d(0.1, 0, 0));
  ASSERT_EQ(e.undoSteps(), 9);
  const Body end = e.body();
  while (e.undo()) {
  }
  EXPECT_TRUE(sameBody(e.body(), start));
  while (e.redo()) {
  }
  EXPECT_TRUE(sameBody(e.body(), end));
  EXPECT_EQ(e.topologyRevision(), 6u) << "insert, delete, and each undone and redone";
}

TEST(Editor, ADragIsOneCommandAndAnEmptyOneIsNone) {
  Editor e(figure());
  const int arm = e.body().find("right_forearm");
  e.begin("drag");
  for (int k = 0; k < 20; ++k) e.rotateJoint(arm, Vector3d(-0.01, 0, 0));
  EXPECT_TRUE(e.end());
  EXPECT_EQ(e.undoSteps(), 1);
  EXPECT_EQ(e.undoLabel(), "drag");
  e.begin("nothing");
  EXPECT_FALSE(e.end());
  EXPECT_EQ(e.undoSteps(), 1);
  e.begin("nested");
  e.begin("inner");
  e.rotateJoint(arm, Vector3d(-0.01, 0, 0));
  EXPECT_FALSE(e.end()) << "the inner end() does not close the command";
  EXPECT_TRUE(e.end());
  EXPECT_EQ(e.undoSteps(), 2);
}

TEST(Editor, CancelPutsTheBodyBackAndRecordsNothing) {
  const Body start = figure();
  Editor e(start);
  e.begin("drag");
  e.rotateJoint(start.find("right_forearm"), Vector3d(-0.5, 0, 0));
  e.changeSegment(start.find("head"), 1.2, 1.2, 1);
  e.cancel();
  EXPECT_TRUE(sameBody(e.body(), start));
  EXPECT_EQ(e.undoSteps(), 0);
}

TEST(Editor, JointLimitsHoldAndAreReported) {
  Editor e(figure());
  const int knee = e.body().find("right_shank");  // rx in [0, 160]
  ClampReport r = e.rotateJoint(knee, Vector3d(-0.5, 0, 0));
  EXPECT_TRUE(r.clamped());
  EXPECT_EQ(e.body().segment(knee).pose.x(), 0);
  r = e.rotateJoint(knee, Vector3d(4, 0, 0));
  EXPECT_TRUE(r.clamped());
  EXPECT_NEAR(e.body().segment(knee).pose.x(), 160 * kDeg, 1e-12);
  EXPECT_EQ(e.body().segment(knee).pose.y(), 0) << "ry is limited to [0, 0]";
}

TEST(Editor, UnlimitedAnglesStayInOneTurn) {
  Editor e(figure());
  const int pelvis = e.body().find("pelvis");  // no limits
  e.rotateJoint(pelvis, Vector3d(7, -7, 4 * M_PI + 0.1));
  const Vector3d p = e.body().segment(pelvis).pose;
  EXPECT_LE(p.cwiseAbs().maxCoeff(), M_PI);
  EXPECT_NEAR(p.z(), 0.1, 1e-12);
}

TEST(Editor, MirrorPostureMovesThePartnerMirrored) {
  Editor e(figure());
  const int right = e.body().find("right_upper_arm"), left = e.body().find("left_upper_arm");
  EXPECT_EQ(e.mirrorPartner(right), left);
  EXPECT_EQ(e.mirrorPartner(left), right);
  e.setMirrorPosture(true);
  e.rotateJoint(right, Vector3d(-0.4, -0.2, 0.3));
  const Vector3d r = e.body().segment(right).pose, l = e.body().segment(left).pose;
  EXPECT_EQ(l, Vector3d(r.x(), -r.y(), -r.z()));
  EXPECT_EQ(e.undoSteps(), 1) << "both sides in one step";
  // The figure stays mirror symmetric: the hands are mirror images of each other.
  const auto w = e.body().worldTransforms();
  const Vector3d hr = w[e.body().find("right_hand")].translation();
  const Vector3d hl = w[e.body().find("left_hand")].translation();
  EXPECT_NEAR(hr.x(), -hl.x(), 1e-9);
  EXPECT_NEAR(hr.y(), hl.y(), 1e-9);
  EXPECT_NEAR(hr.z(), hl.z(), 1e-9);
}

TEST(Editor, EditingEitherSideOfAMirrorChangesBoth) {
  Editor e(figure());
  const int right = e.body().find("right_thigh"), left = e.body().find("left_thigh");
  ASSERT_TRUE(e.movePoint(right, 2, 1, Vector3d(0.02, 0, 0)));
  auto mirrored = [&](int ring, int j) {
    const Eigen::Vector2d r = e.body().segment(right).rings[ring].points[j];
    const Eigen::Vector2d l = e.body().segment(left).rings[ring].points[(6 - j) % 6];
    return l == Eigen::Vector2d(-r.x(), r.y());
  };
  EXPECT_TRUE(mirrored(2, 1));
  // Dragging the left one in its own frame moves the right one the mirrored way.
  const Vector3d leftBefore =
      e.body().worldTransforms()[left] * e.body().segment(left).rings[4].point(2);
  ASSERT_TRUE(e.movePoint(left, 4, 2, Vector3d(0.015, 0.01, 0)));
  const Vector3d leftAfter =
      e.body().worldTransforms()[left] * e.body().segment(left).rings[4].point(2);
  EXPECT_LT(((leftAfter - leftBefore) -
             e.body().worldTransforms()[left].linear() * Vector3d(0.015, 0.01, 0))
                .norm(),
            1e-12);
  EXPECT_TRUE(mirrored(4, 4));
  ASSERT_TRUE(e.changeRing(left, 3, 1.1, 0.2, 1));
  EXPECT_NEAR(e.body().segment(right).rings[3].twist, -0.2, 1e-12);
  EXPECT_NEAR(e.body().segment(left).rings[3].twist, 0.2, 1e-12);
  ASSERT_TRUE(e.changeSegment(left, 1.1, 1, 1));
  EXPECT_EQ(e.body().segment(left).length, e.body().segment(right).length);
}

TEST(Editor, PointsStayInTheirRingPlane) {
  Editor e(models::straightTube(6, 6, 0.1, 1, true));
  const Vector3d before = e.body().segment(0).rings[2].point(0);
  ASSERT_TRUE(e.movePoint(0, 2, 0, Vector3d(0.01, 0.02, 0.5)));
  const Vector3d after = e.body().segment(0).rings[2].point(0);
  EXPECT_LT((after - before - Vector3d(0.01, 0.02, 0)).norm(), 1e-15)
      << "the part along the segment (the ring's normal) is dropped";
}

TEST(Editor, EditsThatWouldBreakTheBodyAreRefused) {
  const Body start = figure();
  Editor e(start);
  const int thigh = start.find("right_thigh"), head = start.find("head");
  EXPECT_FALSE(e.changeRing(thigh, 2, 1, 0, 0)) << "sx 0 makes the ring flat";
  EXPECT_FALSE(e.message().empty());
  EXPECT_FALSE(e.movePoint(head, 5, 0, Vector3d(0.01, 0, 0))) << "a pole ring has no size";
  EXPECT_FALSE(e.movePoint(thigh, 9, 0, Vector3d::Zero()));
  EXPECT_FALSE(e.rotateJoint(thigh, Vector3d(NAN, 0, 0)).clamped());
  EXPECT_FALSE(e.changeSegment(thigh, INFINITY, 1, 1));
  EXPECT_TRUE(sameBody(e.body(), start));
  EXPECT_EQ(e.undoSteps(), 0);

  Editor tube(models::straightTube(4, 6, 0.1, 1, true));
  EXPECT_FALSE(tube.deleteRing(0, 1)) << "a chain keeps at least 4 rings";
  EXPECT_NE(tube.message().find("4 rings"), std::string::npos) << tube.message();
}

TEST(Editor, SizesStayWithinBounds) {
  Editor e(figure());
  const int arm = e.body().find("right_forearm");
  for (int k = 0; k < 200; ++k) e.changeSegment(arm, 2, 2, 2);
  EXPECT_LE(e.body().segment(arm).length, 5);
  for (const Ring& r : e.body().segment(arm).rings) EXPECT_LE(std::max(r.sx, r.sy), 20);
  for (int k = 0; k < 200; ++k) e.moveRing(arm, 2, 1, 1, 1);
  EXPECT_LE(std::abs(e.body().segment(arm).rings[2].tilt), 85 * kDeg + 1e-12);
  EXPECT_TRUE(Editor::allFinite(e.body()));
}

TEST(Editor, AnInsertedRingLiesOnTheSurfaceItWasInsertedInto) {
  // A bent tube: the new ring's points are the vertical curves' midpoints, here within the
  // out-of-plane part that a ring's plane cannot hold.
  Body b = models::bentChain(3, 4, 6, 30);
  Editor e(b);
  const std::vector<Eigen::Isometry3d> w = b.worldTransforms();
  const Chain chain = b.chains().front();
  const ChainTable t = chainTable(b, chain, w);
  ASSERT_TRUE(e.insertRing(1, 1));  // between rings 1 and 2 of the middle segment
  ASSERT_EQ(e.body().segment(1).rings.size(), 5u);
  const Ring& g = e.body().segment(1).rings[2];
  const int i = 4 + 1;  // ring 1 of segment 1 in the chain
  for (int j = 0; j < 6; ++j) {
    const Vector3d mid =
        cardinalCurve(t.at(i - 1, j), t.at(i, j), t.at(i + 1, j), t.at(i + 2, j), 0.5, b.tension);
    const Vector3d got = e.body().worldTransforms()[1] * g.point(j);
    EXPECT_LT((got - mid).norm(), 1e-12) << "point " << j;
  }
  // The closed surface keeps its volume within a fraction of a percent.
  Tessellator before, after;
  const double v0 = measure(before.build(b)).volume, v1 = measure(after.build(e.body())).volume;
  EXPECT_NEAR(v1 / v0, 1, 0.003);
}

TEST(Editor, TheShapeHookRunsAfterEveryPostureChange) {
  Editor e(figure());
  std::vector<int> calls;
  e.setShapeHook([&](Body& body, int s, BodyChange& changed) {
    calls.push_back(s);
    body.segment(s).rings[1].tilt = body.segment(s).pose.x() / 2;  // a stand-in for SHAPE
    changed.shaped(s, 1);
  });
  const int knee = e.body().find("right_shank");
  e.rotateJoint(knee, Vector3d(0.4, 0, 0));
  ASSERT_EQ(calls, std::vector<int>{knee});
  EXPECT_NEAR(e.body().segment(knee).rings[1].tilt, 0.2, 1e-15);
  e.undo();
  EXPECT_EQ(e.body().segment(knee).rings[1].tilt, 0) << "the hook's change is part of the step";
}

TEST(Editor, ALoadedShapeReplacesTheRingsOrIsRefusedWhole) {
  const Body start = figure();
  Editor e(start);
  const int thigh = start.find("right_thigh");
  std::vector<Ring> rings = start.segment(thigh).rings;
  rings[2].sy = 1.3;
  ASSERT_TRUE(e.applyRings({{"right_thigh", rings}}));
  EXPECT_EQ(e.body().segment(thigh).rings[2].sy, 1.3);
  EXPECT_EQ(e.body().segment(start.find("left_thigh")).rings[2].sy, 1.3) << "mirror follows";
  rings[0].points.pop_back();  // 5 points in a chain of 6
  EXPECT_FALSE(
      e.applyRings({{"right_thigh", rings}, {"head", start.segment(start.find("head")).rings}}));
  EXPECT_EQ(e.body().segment(thigh).rings[2].sy, 1.3);
  EXPECT_FALSE(e.applyRings({{"no_such", rings}}));
  EXPECT_EQ(e.undoSteps(), 1);
}

// --- the grid -------------------------------------------------------------------------------

TEST(Grid, RingCurvesPassThroughTheControlPointsAndLieOnTheSurface) {
  std::mt19937 rng(3);
  const Body b = models::randomTube(rng, 3, 4, 6);
  const GridCurves g = gridCurves(b, 8);
  const auto w = b.worldTransforms();
  Tessellator tess(9);  // 8 spans a patch edge: the grid's samples are the mesh's vertices
  const Mesh& mesh = tess.build(b);
  int ringCurves = 0, vertical = 0;
  for (const GridCurves::Curve& c : g.curves) {
    if (c.ring >= 0) {
      ++ringCurves;
      ASSERT_EQ(c.count, 6 * 8);
      for (int j = 0; j < 6; ++j) {
        EXPECT_LT(
            (g.points[c.first + 8 * j] - w[c.segment] * b.segment(c.segment).rings[c.ring].point(j))
                .norm(),
            1e-12);
      }
    } else {
      ++vertical;
    }
    for (int k = 0; k < c.count; ++k) {
      double nearest = 1e9;
      for (const Vector3d& p : mesh.positions)
        nearest = std::min(nearest, (p - g.points[c.first + k]).norm());
      ASSERT_LT(nearest, 1e-9) << "curve sample " << k << " of segment " << c.segment;
    }
  }
  // Poles give no ring curve; every segment has a vertical curve through each point.
  EXPECT_EQ(ringCurves, 3 * 4 - 2);
  EXPECT_EQ(vertical, 3 * 6);
}

TEST(Grid, OnlyTheShownSegments) {
  const Body b = figure();
  std::vector<char> show(b.size(), 0);
  show[b.find("head")] = 1;
  const GridCurves g = gridCurves(b, 4, show);
  ASSERT_FALSE(g.curves.empty());
  for (const GridCurves::Curve& c : g.curves) EXPECT_EQ(c.segment, b.find("head"));
}

// --- slot files -------------------------------------------------------------------------------

TEST(Slots, APostureReadsBackAsWritten) {
  Body b = figure();
  b.segment(b.find("right_forearm")).pose = Vector3d(-0.7, 0, 0.2);
  b.root.rotate(Eigen::AngleAxisd(0.3, Vector3d(1, 2, 3).normalized()));
  const PostureSlot p = parsePostureSlot(formatPostureSlot(postureOf(b)), "p.json");
  // (A plain Matrix4d difference's norm trips a false -Wmaybe-uninitialized in GCC 12's AVX-512
  // intrinsics: compare element by element.)
  double gap = 0;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) gap = std::max(gap, std::abs(p.root(i, j) - b.root(i, j)));
  }
  EXPECT_LT(gap, 1e-14) << "the root is written as angles";
  ASSERT_EQ(p.poses.size(), static_cast<size_t>(b.size()));
  EXPECT_LT((p.poses.at("right_forearm") - Vector3d(-0.7, 0, 0.2)).norm(), 1e-15);
}

TEST(Slots, AStandardShapeReadsBackAsWritten) {
  const Body b = figure();
  const ShapeSlot s = shapeOf(b, b.find("right_shank"));
  EXPECT_EQ(s.parent, "right_thigh");
  const ShapeSlot r = parseShapeSlot(formatShapeSlot(s), "s.json");
  EXPECT_EQ(r.child, "right_shank");
  ASSERT_EQ(r.rings.at("right_thigh").size(), b.segment(b.find("right_thigh")).rings.size());
  const Ring& a = r.rings.at("right_shank")[2];
  const Ring& e = b.segment(b.find("right_shank")).rings[2];
  EXPECT_EQ(a.points, e.points);
  EXPECT_EQ(a.tz, e.tz);
  EXPECT_NEAR(a.tilt, e.tilt, 1e-15);
}

TEST(Slots, BadFilesNameThePlace) {
  auto message = [](const std::string& text) {
    try {
      parsePostureSlot(text, "slot.json");
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("{\"format\": \"human-shape-slot\", \"version\": 1}").rfind("slot.json:1:", 0),
            0u);
  EXPECT_NE(message("{\"format\": \"human-posture-slot\", \"version\": 2}").find("version 1"),
            std::string::npos);
  EXPECT_NE(
      message("{\"format\": \"human-posture-slot\", \"version\": 1,\n \"root\": {\"position\": "
              "[0,0,0], \"rotation_matrix\": [1,0,0,0,1,0,0,0,2]}, \"pose_deg\": {}}")
          .find("slot.json:2:"),
      std::string::npos);
  EXPECT_NE(message("[1, 2").find("slot.json:1:"), std::string::npos);
  EXPECT_EQ(slotPath("/d", SlotKind::Shape, 4), "/d/shape-4.json");
}

TEST(Editor, ASavedCopyElsewhereStillFindsItsStandardShapes) {
  Body b;
  b.jointShapes.push_back({"right_knee.shapes.json", "", "", false, ""});
  b.jointShapes.push_back({"/abs/elbow.shapes.json", "", "", false, ""});
  const Body moved = relocatedModel(b, "/data/models/figure.json", "/home/me/out/figure.json");
  EXPECT_EQ(moved.jointShapes[0].file, "../../../data/models/right_knee.shapes.json");
  EXPECT_EQ(moved.jointShapes[1].file, "/abs/elbow.shapes.json");
  EXPECT_EQ(relocatedModel(b, "/d/a.json", "/d/b.json").jointShapes[0].file,
            "right_knee.shapes.json");
}

TEST(Editor, MoveRingStopsShortOfItsNeighboursAlongTheChain) {
  Editor e(figure());
  const int thigh = e.body().find("right_thigh");
  const double next = e.body().segment(thigh).rings[3].tz;
  ASSERT_TRUE(e.moveRing(thigh, 2, 1.0, 0, 1));
  EXPECT_NEAR(e.body().segment(thigh).rings[2].tz, next - 0.001, 1e-12);
  EXPECT_EQ(e.notice(), "the ring stops at its neighbour (rings keep their order)");
  ASSERT_TRUE(e.moveRing(thigh, 2, -0.01, 0, 1));
  EXPECT_EQ(e.notice(), "") << "a step with room says nothing";
  // The thigh's first ring stops above the hip's last ring (another segment's frame).
  ASSERT_TRUE(e.moveRing(thigh, 0, -1.0, 0, 1));
  const Body& b = e.body();
  const int hip = b.find("right_hip");
  const auto w = b.worldTransforms();
  const Vector3d hipLast =
      w[thigh].inverse() * (w[hip] * b.segment(hip).rings.back().transform().translation());
  EXPECT_NEAR(b.segment(thigh).rings[0].tz, hipLast.z() + 0.001, 1e-9);
}

TEST(Editor, DragPointIn3DFitsTheRingsTiltAndIsMovePointWithinThePlane) {
  Editor free(figure()), plain(figure());
  const int head = free.body().find("head");
  // Within the ring's plane the 3-D drag is the plain one.
  const Vector3d inPlane(0.01, -0.004, 0);  // ring 2 of the head has no tilt
  ASSERT_EQ(free.body().segment(head).rings[2].tilt, 0);
  ASSERT_TRUE(free.movePointFree(head, 2, 1, inPlane));
  ASSERT_TRUE(plain.movePoint(head, 2, 1, inPlane));
  for (int j = 0; j < static_cast<int>(free.body().segment(head).rings[2].points.size()); ++j) {
    EXPECT_LT(
        (free.body().segment(head).rings[2].point(j) - plain.body().segment(head).rings[2].point(j))
            .norm(),
        1e-12);
  }
  // Off the plane: the ring tilts towards the point, which comes up nearer where it was put.
  const Ring before = free.body().segment(head).rings[2];
  const Vector3d target = before.point(0) + Vector3d(0, 0, 0.02);
  ASSERT_TRUE(free.movePointFree(head, 2, 0, Vector3d(0, 0, 0.02)));
  const Ring& after = free.body().segment(head).rings[2];
  EXPECT_GT(std::abs(after.tilt) + std::abs(after.tz - before.tz), 1e-4);
  EXPECT_LT((after.point(0) - target).norm(), 0.02 * 0.95);
  EXPECT_GT(after.point(0).z(), before.point(0).z() + 0.002);
  // Too far off the plane to stay a ring.
  EXPECT_FALSE(free.movePointFree(head, 2, 0, Vector3d(0, 0, 5)));
  EXPECT_NE(free.message().find("85 degrees"), std::string::npos) << free.message();
  EXPECT_TRUE(free.undo());
}
