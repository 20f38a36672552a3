// The numbered slot files of the modeller's POSTURE I/O and SHAPE I/O (thesis 3.4.4, 5.2):
// a file name is a number chosen with the cursor. A posture slot is a human-posture file
// (docs/formats/posture.md); slots of either kind: docs/formats/slots.md.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "human/body.h"

namespace human {

/// Every segment's posture angles (radians) and the root placement.
struct PostureSlot {
  std::map<std::string, Eigen::Vector3d> poses;
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
  /// False when the file gives no root placement: the caller keeps its own (root is identity).
  bool setsRoot = true;
  std::string model;  ///< the model the posture was saved from, "" when not known
  /// Set when the file was in the retired "human-posture-slot" format: a line for the user
  /// (it is also printed to stderr, once a run).
  std::string notice;
};

/// A standard shape (thesis 4.3.3): the rings of the two segments that meet at one joint, keyed
/// by the child's orientation (rx, ry, rz) and the parent's twist rz.
struct ShapeSlot {
  std::string child, parent;  ///< parent is "" for the root segment
  Eigen::Vector3d key = Eigen::Vector3d::Zero();
  double parentTwist = 0;
  std::map<std::string, std::vector<Ring>> rings;
};

/// Every segment's angles, the root and the model's name.
PostureSlot postureOf(const Body& body);
/// The shape at the joint where `child` meets its parent.
ShapeSlot shapeOf(const Body& body, int child);

/// A posture slot as a human-posture v1 file (segments in name order).
std::string formatPostureSlot(const PostureSlot& slot);
/// A shape slot in the "human-shape-slot" format of docs/formats/slots.md.
std::string formatShapeSlot(const ShapeSlot& slot);
/// Reads a human-posture file, or a retired "human-posture-slot" file (then `notice` says so).
/// Throws ParseError "name:line:column: what" on bad input.
PostureSlot parsePostureSlot(const std::string& text, const std::string& name);
/// Reads a shape slot; throws ParseError "name:line:column: what" on bad input.
ShapeSlot parseShapeSlot(const std::string& text, const std::string& name);

enum class SlotKind { Posture, Shape };
/// DIR/posture-N.json or DIR/shape-N.json.
std::string slotPath(const std::string& dir, SlotKind kind, int number);
/// Reads a slot file whole (ParseError when it cannot be read or exceeds 16 MiB).
std::string readSlotFile(const std::string& path);
/// True when the file exists and can be opened for reading.
bool slotReadable(const std::string& path);

}  // namespace human
