// The numbered slot files of the modeller's POSTURE I/O and SHAPE I/O (thesis 3.4.4, 5.2):
// a file name is a number chosen with the cursor. Format: docs/formats/slots.md.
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
};

/// A standard shape (thesis 4.3.3): the rings of the two segments that meet at one joint, keyed
/// by the child's orientation (rx, ry, rz) and the parent's twist rz.
struct ShapeSlot {
  std::string child, parent;  ///< parent is "" for the root segment
  Eigen::Vector3d key = Eigen::Vector3d::Zero();
  double parentTwist = 0;
  std::map<std::string, std::vector<Ring>> rings;
};

PostureSlot postureOf(const Body& body);
/// The shape at the joint where `child` meets its parent.
ShapeSlot shapeOf(const Body& body, int child);

std::string formatPostureSlot(const PostureSlot& slot);
std::string formatShapeSlot(const ShapeSlot& slot);
/// Parse slot files; throw ParseError "name:line:column: what" on bad input.
PostureSlot parsePostureSlot(const std::string& text, const std::string& name);
ShapeSlot parseShapeSlot(const std::string& text, const std::string& name);

enum class SlotKind { Posture, Shape };
/// DIR/posture-N.json or DIR/shape-N.json.
std::string slotPath(const std::string& dir, SlotKind kind, int number);
/// Reads a slot file whole (ParseError when it cannot be read).
std::string readSlotFile(const std::string& path);
/// True when the file exists and can be opened for reading.
bool slotReadable(const std::string& path);

}  // namespace human
