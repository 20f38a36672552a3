// The default figure's surface does not fold through itself within a chain: at rest, in the
// range-of-motion postures of data/postures/rom and in every tenth frame of the walk, with the
// figure's standard shapes applied, no two triangles of one chain cross (the exact test of human
// info), except at the two joints the default rings cannot hold far beyond rest (below).
// Crossings between chains (tubes pushed into each other at the waist, hips, shoulders and
// neck) are not counted here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "human/bvh.h"
#include "human/io.h"
#include "human/posture.h"
#include "human/retarget.h"
#include "human/shapes.h"
#include "human/surface_checks.h"
#include "human/tessellate.h"
#include "test_models.h"

using namespace human;

namespace {

constexpr double kDeg = M_PI / 180;

// How far the default rings hold the shoulder and the hip without standard shapes of their
// own (the figure has standards at the knees and elbows only): beyond these angles the
// clavicle's rings and the upper arm's first ring, or the hip's rings and the thigh's first
// ring, cut each other, and only there may a posture fold.
constexpr double kShoulderFlexionHeld = 40 * kDeg;    // upper arm |rx|
constexpr double kShoulderAbductionHeld = 90 * kDeg;  // upper arm |ry|
constexpr double kHipFlexionHeld = 60 * kDeg;         // thigh |rx|

struct Pose {
  std::string name;
  Body body;
};

std::vector<Pose> rangeOfMotion(const Body& model) {
  const std::string data = HUMAN_DATA_DIR;
  std::vector<Pose> out{{"rest", model}};
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(data + "/postures/rom")) {
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  for (const std::string& f : files) {
    Body b = model;
    applyPosture(b, loadPosture(f));
    out.push_back({std::filesystem::path(f).stem().string(), b});
  }
  const Bvh walk = loadBvh(data + "/motion/walk_cmu.bvh");
  const BvhRetarget retarget(model, walk, defaultBvhMap(walk, model));
  for (int f = 0; f < walk.frames; f += 10) {
    Body b = model;
    applyPosture(b, retarget.posture(f));
    out.push_back({"walk_cmu frame " + std::to_string(f), b});
  }
  return out;
}

// The joints of `body` turned beyond what the default rings hold, as pairs (parent, child)
// between whose triangles a crossing is then allowed.
std::vector<std::pair<int, int>> jointsBeyondReach(const Body& body) {
  std::vector<std::pair<int, int>> out;
  for (const char* side : {"right_", "left_"}) {
    const std::string s = side;
    const Eigen::Vector3d& arm = body.segment(body.find(s + "upper_arm")).pose;
    if (std::abs(arm.x()) > kShoulderFlexionHeld + 1e-9 ||
        std::abs(arm.y()) > kShoulderAbductionHeld + 1e-9) {
      out.push_back({body.find(s + "clavicle"), body.find(s + "upper_arm")});
    }
    if (std::abs(body.segment(body.find(s + "thigh")).pose.x()) > kHipFlexionHeld + 1e-9) {
      out.push_back({body.find(s + "hip"), body.find(s + "thigh")});
    }
  }
  return out;
}

}  // namespace

TEST(ChainFolds, DefaultFigureFoldsWithinNoChainOverTheRangeOfMotion) {
  const std::string path = models::defaultFigurePath();
  const Body model = loadBody(path);
  const std::vector<JointShapes> shapes = loadBodyJointShapes(model, path);
  Tessellator tess(9);
  int posturesHeld = 0;
  for (Pose& p : rangeOfMotion(model)) {
    applyJointShapes(p.body, shapes);
    const Mesh& mesh = tess.build(p.body);
    const std::vector<std::pair<int, int>> allowed = jointsBeyondReach(p.body);
    posturesHeld += allowed.empty();
    // Crossing pairs within one chain, by the segments of their two triangles (that of a
    // triangle's first vertex, as human info counts them).
    std::map<std::pair<int, int>, int> within;
    for (const auto& [a, b] : selfIntersectingPairs(mesh)) {
      const int va = mesh.triangles[a][0], vb = mesh.triangles[b][0];
      if (mesh.chainOfVertex[va] != mesh.chainOfVertex[vb]) continue;
      const int sa = std::min(mesh.segment[va], mesh.segment[vb]);
      const int sb = std::max(mesh.segment[va], mesh.segment[vb]);
      ++within[{sa, sb}];
    }
    for (const auto& entry : within) {
      const std::pair<int, int>& segs = entry.first;  // not a structured binding: a lambda uses it
      const int count = entry.second;
      const bool atJoint = std::any_of(allowed.begin(), allowed.end(), [&](const auto& j) {
        const int lo = std::min(j.first, j.second), hi = std::max(j.first, j.second);
        return (segs.first == lo || segs.first == hi) && (segs.second == lo || segs.second == hi);
      });
      EXPECT_TRUE(atJoint) << p.name << ": " << count << " crossing pairs between "
                           << p.body.segment(segs.first).name << " and "
                           << p.body.segment(segs.second).name;
    }
  }
  // The rest pose, the walk and most of the set are held; the test is not vacuous.
  EXPECT_GE(posturesHeld, 40);
}
