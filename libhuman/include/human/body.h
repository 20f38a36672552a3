// The body as a tree of segments, each with rings of control points (thesis 3.3, 4.2).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "human/errors.h"

namespace human {

/// A closed ring of control points inside its segment (thesis 4.2).
/// Point (x, y) maps to the segment as T(0,0,tz) Rx(tilt) Rz(twist) S(sx,sy,1) (x,y,0).
struct Ring {
  double tz = 0;     ///< centre along the segment axis
  double tilt = 0;   ///< rotation about the ring's x axis, radians
  double twist = 0;  ///< rotation about the segment axis, radians
  double sx = 1, sy = 1;
  std::vector<Eigen::Vector2d> points;  ///< counter-clockwise seen from +z

  /// The ring's transform into its segment frame.
  Eigen::Affine3d transform() const;
  /// Control point j in the segment frame.
  Eigen::Vector3d point(int j) const;
};

/// Optional [min, max] for one joint angle, radians.
using Limit = std::optional<std::pair<double, double>>;

/// One segment (an edge of the tree) with its proximal joint as origin and +z toward the distal.
struct Segment {
  std::string name;
  int parent = -1;            ///< index of the parent segment, -1 for the root
  std::vector<int> children;  ///< filled by Body::addSegment, in insertion order
  double length = 0;          ///< distance from the proximal to the distal joint
  /// Fixed rest placement: translation in the parent's distal frame, then rest rotation
  /// (rx, ry, rz, radians, same order as the pose).
  Eigen::Vector3d restOffset = Eigen::Vector3d::Zero();
  Eigen::Vector3d restRotation = Eigen::Vector3d::Zero();
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();  ///< posture angles rx, ry, rz, radians
  std::array<Limit, 3> limits;                     ///< joint limits for rx, ry, rz
  int mirrorOf = -1;  ///< segment whose shape this one mirrors (x -> -x), -1 if none
  std::vector<Ring> rings;
};

/// R_y(ry) R_x(rx) R_z(rz) for angles (rx, ry, rz): twist first, then flexion, then lateral.
Eigen::Matrix3d jointRotation(const Eigen::Vector3d& angles);

/// The mirror image (x -> -x) of a list of rings, as a mirrored segment holds its source's:
/// twists negated, points reflected and reversed so that they stay counter-clockwise. It is its
/// own inverse.
std::vector<Ring> mirroredRings(std::vector<Ring> rings);

/// A maximal path of segments joined by one-child joints, and its rings in order.
struct Chain {
  std::vector<int> segments;
  struct RingRef {
    int segment;
    int ring;
  };
  std::vector<RingRef> rings;
};

/// What a posture change clamped to the joint limits.
struct ClampReport {
  struct Item {
    int segment;
    int axis;  ///< 0 = rx, 1 = ry, 2 = rz
    double requested, applied;
  };
  std::vector<Item> items;
  bool clamped() const { return !items.empty(); }
};

/// A standard-shape file the model refers to (the model file's "joint_shapes"): the file, and
/// optionally the joint it is used for instead of its own (mirrored for the other side).
struct JointShapesRef {
  std::string file;  ///< as written, relative to the model file
  std::string joint, parent;
  bool mirror = false;
  std::string place;  ///< "model.json:12:5: ", for messages
};

/// The whole figure: a tree of segments plus the root's placement in the world.
class Body {
 public:
  std::string name;
  std::vector<std::string> notes;  ///< free text of the model file, kept through a save
  double tension = 0.5;            ///< the cardinal tension a of thesis 4.1
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
  std::vector<JointShapesRef> jointShapes;  ///< standard shapes to load with the model

  /// Appends a segment; its parent must already be in the body. Returns its index.
  int addSegment(Segment s);
  const std::vector<Segment>& segments() const { return segments_; }
  Segment& segment(int i) { return segments_.at(i); }
  const Segment& segment(int i) const { return segments_.at(i); }
  int size() const { return static_cast<int>(segments_.size()); }
  /// Index of the segment named so, or -1.
  int find(const std::string& name) const;
  /// Segments sharing this one's parent, without itself.
  std::vector<int> siblings(int i) const;
  /// All segments in pre-order (parent before children, children in order).
  std::vector<int> preorder() const;
  /// True when `i` is `ancestor` or lies below it.
  bool inSubtree(int i, int ancestor) const;

  /// M = T(0,0,L_parent) T(restOffset) R(restRotation) R(pose): this frame in the parent's.
  Eigen::Isometry3d localTransform(int i) const;
  /// World transform of every segment (root times the chain of local transforms).
  std::vector<Eigen::Isometry3d> worldTransforms() const;

  /// Sets a segment's posture, clamping each angle to its limits; says what it clamped.
  ClampReport setPose(int i, const Eigen::Vector3d& angles);

  /// The chains of the tree (thesis 4.3.2), in pre-order of their first segment.
  std::vector<Chain> chains() const;

  /// Rewrites every mirrored segment's rings as the mirror image of its source.
  void syncMirrors();

  /// Throws ModelError naming the segment when the body cannot be surfaced: fewer than 4 rings
  /// in a chain, rings of different point counts, fewer than 4 points, non-finite numbers,
  /// clockwise rings, a mirror link to itself or a mirror of a mirror.
  void validate() const;
  /// The checks of validate() that concern one ring alone (finite, enough points, winding).
  void validateRing(int segment, int ring) const;

 private:
  std::vector<Segment> segments_;
};

}  // namespace human
