// The Editor's record of what changed: surfaces and grid curves brought up to date from the
// record alone must equal those made from scratch, after every kind of edit, undo and redo.
#include "human/change.h"

#include <gtest/gtest.h>

#include <random>

#include "human/editor.h"
#include "human/grid.h"
#include "human/io.h"
#include "human/shapes.h"
#include "human/tessellate.h"
#include "test_models.h"

using namespace human;
using Eigen::Vector3d;

namespace {

double largestGap(const Mesh& a, const Mesh& b) {
  if (a.positions.size() != b.positions.size()) return 1e300;
  double gap = 0;
  for (size_t i = 0; i < a.positions.size(); ++i) {
    gap = std::max(gap, (a.positions[i] - b.positions[i]).norm());
    gap = std::max(gap, (a.normals[i] - b.normals[i]).norm());
  }
  return gap;
}

double largestGap(const GridCurves& a, const GridCurves& b) {
  if (a.points.size() != b.points.size() || a.curves.size() != b.curves.size()) return 1e300;
  double gap = 0;
  for (size_t i = 0; i < a.points.size(); ++i)
    gap = std::max(gap, (a.points[i] - b.points[i]).norm());
  return gap;
}

}  // namespace

TEST(BodyChange, NamesWhatMovedBelowAPlacedSegment) {
  const Body b = loadBody(models::defaultFigurePath());
  BodyChange c;
  EXPECT_TRUE(c.empty());
  c.placed(b.find("right_thigh"));
  c.shaped(b.find("head"), 2);
  EXPECT_FALSE(c.empty());
  const std::vector<char> moved = c.moved(b);
  EXPECT_TRUE(moved[b.find("right_thigh")]);
  EXPECT_TRUE(moved[b.find("right_foot")]);
  EXPECT_FALSE(moved[b.find("left_foot")]);
  EXPECT_FALSE(moved[b.find("pelvis")]);
  EXPECT_TRUE(c.ringShaped(b.find("head"), 2));
  EXPECT_FALSE(c.ringShaped(b.find("head"), 1));
  EXPECT_TRUE(c.segmentShaped(b.find("head")));
  EXPECT_FALSE(c.segmentShaped(b.find("neck")));
  c.shaped(b.find("neck"));
  EXPECT_TRUE(c.ringShaped(b.find("neck"), 0));
  EXPECT_EQ(c.segments().size(), 3u);
  BodyChange r;
  r.root();
  c.merge(r);
  EXPECT_TRUE(c.moved(b)[b.find("left_foot")]);
}

TEST(BodyChange, AnEditNamesOnlyWhatItChanged) {
  const std::string path = models::defaultFigurePath();
  Editor e(loadBody(path));
  e.setJointShapes(loadBodyJointShapes(e.body(), path));
  const Body& b = e.body();
  e.takeChange();
  e.movePoint(b.find("head"), 2, 1, Vector3d(0.01, 0, 0));
  BodyChange c = e.takeChange();
  EXPECT_TRUE(c.ringShaped(b.find("head"), 2));
  EXPECT_FALSE(c.ringShaped(b.find("head"), 3));
  EXPECT_EQ(c.segments(), std::vector<int>{b.find("head")});
  EXPECT_TRUE(e.takeChange().empty());

  // A knee turns: the shank is placed, SHAPE rewrites the thigh and the shank.
  e.rotateJoint(b.find("right_shank"), Vector3d(-0.3, 0, 0));
  c = e.takeChange();
  EXPECT_TRUE(c.wasPlaced(b.find("right_shank")));
  EXPECT_TRUE(c.segmentShaped(b.find("right_thigh")));
  EXPECT_TRUE(c.segmentShaped(b.find("right_shank")));
  EXPECT_FALSE(c.segmentShaped(b.find("left_thigh")));
  EXPECT_FALSE(c.rebuild());

  e.insertRing(b.find("head"), 1);
  EXPECT_TRUE(e.takeChange().rebuild());
  e.undo();
  EXPECT_TRUE(e.takeChange().rebuild());
}

// What the modeller draws through its actors' matrices instead of new points: a change is
// rigid only when every segment's world transform moved by one and the same motion.
TEST(BodyChange, IsRigidOnlyWhenTheWholeBodyMovesAsOne) {
  const std::string path = models::defaultFigurePath();
  Editor e(loadBody(path));
  e.setJointShapes(loadBodyJointShapes(e.body(), path));
  const Body& b = e.body();
  e.takeChange();
  EXPECT_FALSE(BodyChange().rigid(b)) << "nothing changed";

  auto movedAsOne = [&](const std::vector<Eigen::Isometry3d>& before) {
    const std::vector<Eigen::Isometry3d> after = b.worldTransforms();
    const Eigen::Isometry3d motion = after[0] * before[0].inverse();
    double gap = 0;
    for (int i = 0; i < b.size(); ++i) {
      const Eigen::Isometry3d moved = motion * before[i];
      gap = std::max(gap, (moved.translation() - after[i].translation()).norm());
      gap = std::max(gap, (moved.linear() - after[i].linear()).norm());
    }
    return gap;
  };
  std::vector<Eigen::Isometry3d> before = b.worldTransforms();
  e.rotateJoint(b.find("pelvis"), Vector3d(0.2, -0.1, 0.3));
  BodyChange c = e.takeChange();
  EXPECT_TRUE(c.rigid(b)) << "the root segment turned";
  EXPECT_LT(movedAsOne(before), 1e-12);

  before = b.worldTransforms();
  Eigen::Isometry3d root = b.root;
  root.pretranslate(Vector3d(0.1, 0.2, -0.05)).rotate(Eigen::AngleAxisd(0.4, Vector3d::UnitZ()));
  e.setRoot(root);
  c = e.takeChange();
  EXPECT_TRUE(c.rigid(b)) << "MOVE OBJECT";
  EXPECT_LT(movedAsOne(before), 1e-12);

  e.rotateJoint(b.find("right_thigh"), Vector3d(0.2, 0, 0));
  EXPECT_FALSE(e.takeChange().rigid(b)) << "a hip turns the leg alone";
  e.rotateJoint(b.find("right_shank"), Vector3d(-0.3, 0, 0));
  EXPECT_FALSE(e.takeChange().rigid(b)) << "SHAPE reshapes the knee";
  e.rotateJoint(b.find("pelvis"), Vector3d(0.1, 0, 0));
  e.movePoint(b.find("head"), 2, 1, Vector3d(0.01, 0, 0));
  EXPECT_FALSE(e.takeChange().rigid(b)) << "a point moved besides";
  BodyChange all;
  all.everything();
  EXPECT_FALSE(all.rigid(b));

  // A second root segment stays where it is when the first one turns.
  Body two = b;
  Segment extra = b.segment(b.find("head"));
  extra.name = "second_root";
  extra.parent = -1;
  extra.children.clear();
  extra.mirrorOf = -1;
  two.addSegment(extra);
  BodyChange pelvis;
  pelvis.placed(two.find("pelvis"));
  EXPECT_FALSE(pelvis.rigid(two));
  BodyChange moved;
  moved.root();
  EXPECT_TRUE(moved.rigid(two)) << "the root placement moves every root segment";
}

// Random edits of every kind, with undo, redo and cancel: after each, the surface and the
// grid updated from the record equal those made from scratch.
TEST(BodyChange, UpdatesFromTheRecordEqualRebuildsAfterRandomEdits) {
  const std::string path = models::defaultFigurePath();
  Editor e(loadBody(path));
  e.setJointShapes(loadBodyJointShapes(e.body(), path));
  e.setMirrorPosture(true);
  Tessellator live(5), fresh(5);
  live.build(e.body());
  GridCurves grid = gridCurves(e.body(), 3);
  e.takeChange();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = e.body().size();
  for (int step = 0; step < 150; ++step) {
    const int s = std::uniform_int_distribution<int>(0, n - 1)(rng);
    const int rings = static_cast<int>(e.body().segment(s).rings.size());
    const int r = std::uniform_int_distribution<int>(0, rings - 1)(rng);
    const bool drag = step % 7 == 0;
    if (drag) e.begin("drag");
    switch (step % 9) {
      case 0:
      case 1:
        e.rotateJoint(s, Vector3d(0.2 * u(rng), 0.2 * u(rng), 0.1 * u(rng)));
        break;
      case 2:
        e.movePoint(s, r, 0, Vector3d(0.01 * u(rng), 0.01 * u(rng), 0));
        break;
      case 3:
        e.moveRing(s, r, 0.005 * u(rng), 0.05 * u(rng), 1 + 0.05 * u(rng));
        break;
      case 4:
        e.changeRing(s, r, 1 + 0.05 * u(rng), 0.05 * u(rng), 1);
        break;
      case 5:
        e.changeSegment(s, 1 + 0.05 * u(rng), 1 + 0.05 * u(rng), 1);
        break;
      case 6: {
        Eigen::Isometry3d root = e.body().root;
        root.rotate(Eigen::AngleAxisd(0.1 * u(rng), Vector3d::UnitZ()));
        e.setRoot(root);
        break;
      }
      case 7:
        e.undo();
        break;
      case 8:
        e.redo();
        break;
    }
    if (drag) {
      if (step % 2) {
        e.cancel();
      } else {
        e.end();
      }
    }
    const BodyChange c = e.takeChange();
    const Mesh& a = live.update(e.body(), c);
    const Mesh& b = fresh.build(e.body());
    ASSERT_LT(largestGap(a, b), 1e-9) << "step " << step;
    updateGridCurves(e.body(), e.body().worldTransforms(), c, grid);
    ASSERT_LT(largestGap(grid, gridCurves(e.body(), 3)), 1e-12) << "step " << step;
  }
}
