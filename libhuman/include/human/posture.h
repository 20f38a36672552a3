// The posture file (docs/formats/posture.md): angles per joint and the root's placement, kept
// apart from the model (thesis Appendix A's *.posture).
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "human/body.h"

namespace human {

/// Angles (rx, ry, rz) with R_y(ry) R_x(rx) R_z(rz) = r, the inverse of jointRotation(); rx is
/// in [-pi/2, pi/2]. At rx = +-pi/2 (where ry and rz turn about the same axis) rz is 0. The
/// angles rebuild `r` to rounding error everywhere, the lock's neighbourhood included.
Eigen::Vector3d jointAngles(const Eigen::Matrix3d& r);

/// Where the root goes: T(position) R(angles), angles (rx, ry, rz) in radians as jointRotation.
struct RootPlacement {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d angles = Eigen::Vector3d::Zero();
  Eigen::Isometry3d transform() const;
  /// The placement of `t` (its rotation taken apart by jointAngles).
  static RootPlacement of(const Eigen::Isometry3d& t);
};

/// A posture: angles for some or all segments, by name, and optionally the root's placement.
struct Posture {
  struct Joint {
    std::string segment;
    Eigen::Vector3d angles = Eigen::Vector3d::Zero();  ///< rx, ry, rz in radians
    int line = 0, column = 0;                          ///< where it stood in its file, if any
  };
  std::string source;  ///< the file it came from, for messages ("" when made in code)
  std::string model;   ///< name of the model it was made for (informative)
  /// Whether applying clamps the angles to the joint limits (false for measured motion).
  bool clampToLimits = true;
  std::optional<RootPlacement> root;  ///< the root's placement, when the posture sets it
  std::vector<Joint> joints;
};

/// Reads a posture file. Throws ParseError "file:line:column: what" on any bad input.
Posture loadPosture(const std::string& path);
/// The same from text; `name` stands for the file in messages.
Posture parsePosture(const std::string& text, const std::string& name);
/// The posture as text in the posture file format (angles in degrees, exact round trip).
std::string formatPosture(const Posture& posture);
/// Writes atomically, keeping the previous file as `path.bak` (see writeFileKeepingBackup).
void savePosture(const Posture& posture, const std::string& path);

/// Every segment's angles and the root placement of `body`.
Posture postureOfBody(const Body& body);
/// Sets the listed segments' angles (the others keep theirs) and the root, if given. With
/// clampToLimits, angles beyond a joint's limits are clamped and each clamp is reported in
/// `warnings`. A segment name that is not in the body throws ParseError naming the posture
/// file's line and column; the body is then left as it was.
void applyPosture(Body& body, const Posture& posture, std::vector<std::string>* warnings = nullptr);

}  // namespace human
