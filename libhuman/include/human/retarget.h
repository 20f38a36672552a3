// Postures from BVH frames: which BVH joint drives which segment (the mapping file,
// docs/formats/bvh-map.md), and the solve for the pose angles that reproduce the BVH's bones.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "human/body.h"
#include "human/bvh.h"
#include "human/posture.h"

namespace human {

/// One line of a mapping: BVH joint `joint` drives figure segment `segment`, whose axis points
/// from `joint` to the BVH joint `to` (a descendant of `joint`; empty: inferred).
struct BvhMapEntry {
  std::string joint, segment, to;
  int line = 0, column = 0;  ///< where the entry stood in its file
};

/// How a BVH skeleton sits on the figure: axes, scale, translation and the joint table.
struct BvhMap {
  std::string source;  ///< the file, or "built-in CMU map" and the like
  std::string name;
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();        ///< the BVH axis that is up
  Eigen::Vector3d forward = Eigen::Vector3d::UnitZ();   ///< the BVH axis the skeleton faces
  std::optional<double> scale;                          ///< BVH units to metres; none: auto
  Eigen::Vector3d translate = Eigen::Vector3d::Zero();  ///< added after scaling, metres
  /// Built-in maps skip entries whose joints or segments are missing; files may not.
  bool skipMissing = false;
  std::vector<BvhMapEntry> entries;
};

/// Reads a mapping file; ParseError "file:line:column: what" on bad input.
BvhMap loadBvhMap(const std::string& path);
BvhMap parseBvhMap(const std::string& text, const std::string& name);
std::string formatBvhMap(const BvhMap& map);

/// The built-in maps onto the default figure: CMU (cgspeed BVH) names, Mixamo names (any
/// "prefix:" before a name is ignored), and the map for a BVH whose joints are the segments.
BvhMap cmuBvhMap();
BvhMap mixamoBvhMap();
BvhMap identityBvhMap(const Body& body);
/// The built-in map that covers most of this BVH's joints; throws ParseError when none maps
/// the figure's root segment.
BvhMap defaultBvhMap(const Bvh& bvh, const Body& body);

/// The solve. For each mapped segment the BVH's rest bone and the figure's rest axis are first
/// aligned by the smallest rotation C (the two rest poses may differ, e.g. T-pose and arms down);
/// in a frame the segment's world orientation is the BVH joint's rotation times C times its
/// rest orientation, turned by the smallest rotation that lays its axis exactly on the BVH bone.
/// The root segment's proximal joint goes where the BVH puts its joint; its orientation goes
/// into the root placement. Pose angles come from each orientation relative to the parent's.
class BvhRetarget {
 public:
  /// Resolves the map against both skeletons; ParseError naming the map entry when a joint or
  /// segment is missing, a "to" joint is not below its joint, or a bone has no length.
  BvhRetarget(const Body& body, const Bvh& bvh, const BvhMap& map);

  struct Target {
    int segment, joint, to;
    Eigen::Matrix3d align;  ///< C: the figure's rest axis onto the BVH's rest bone
  };
  /// Mapped segments in the figure's pre-order.
  const std::vector<Target>& targets() const { return targets_; }
  /// BVH units to metres (the map's, or the figure's mapped lengths over the BVH's).
  double scale() const { return scale_; }
  /// A BVH point in the figure's world: scale * A * p + translate, A the change of axes.
  Eigen::Vector3d toFigure(const Eigen::Vector3d& p) const;

  /// The posture of frame f (-1: the BVH's rest pose): root placement and the angles of every
  /// mapped segment, not clamped to the joint limits (clampToLimits is false).
  Posture posture(int frame) const;
  /// The figure with each mapped segment's length (rings stretched along) and rest offset set
  /// so that, posed by posture(), every mapped joint lies where the BVH puts it. Mirror links
  /// are broken (the two sides of a BVH skeleton are rarely equal).
  Body fittedBody() const;

 private:
  std::vector<Eigen::Matrix3d> solve(const std::vector<Eigen::Isometry3d>& pose) const;

  const Body& body_;
  const Bvh& bvh_;
  std::vector<Target> targets_;
  std::vector<int> targetOf_;  // per segment, index into targets_ or -1
  Eigen::Matrix3d axes_;       // A
  Eigen::Vector3d translate_;
  double scale_ = 1;
  std::vector<Eigen::Matrix3d> restWorld_;  // figure's rest orientations (pose 0)
};

/// A BVH of the figure itself: one joint per segment at its proximal joint (End Sites where no
/// child starts at the distal joint), Y up, facing +Z, in centimetres, the rest pose the
/// figure's, one frame per posture. identityBvhMap() maps it back onto the figure.
Bvh bvhFromPostures(const Body& body, const std::vector<Posture>& frames, double frameTime);

}  // namespace human
