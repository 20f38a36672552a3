// The digitized description of thesis 7.3: "(segment_id rx ry rz shape-description)" with a
// shape-description of "ringN tz ( x1 y1 x2 y2 ....)" lines (docs/formats/digitized.md).
#pragma once

#include <string>
#include <vector>

#include "human/body.h"

namespace human {

/// One "(segment_id rx ry rz (ring1 tz (x1 y1 ...) ...))" entry.
struct DigitizedSegment {
  std::string segment;     ///< a segment name, or its index written as a whole number
  Eigen::Vector3d angles;  ///< rx, ry, rz in radians
  struct Ring {
    double tz = 0;
    std::vector<Eigen::Vector2d> points;
    int line = 0, column = 0;
  };
  std::vector<Ring> rings;
  int line = 0, column = 0;  ///< where its "(" stood
};

/// Reads the thesis's form; ParseError "file:line:column: what" on bad input. ';' starts a
/// comment to the end of the line; an empty shape-description "()" gives a posture alone.
std::vector<DigitizedSegment> parseDigitized(const std::string& text, const std::string& name);
std::vector<DigitizedSegment> loadDigitized(const std::string& path);

/// Sets each listed segment's posture and replaces its rings by the digitized ones (no tilt or
/// twist, scale 1; a mirrored segment gets a shape of its own; "()" keeps the rings). All or
/// nothing: a segment not in the body, or a shape the body cannot take (fewer than 4 rings in a
/// chain, rings of different point counts, clockwise rings), throws ParseError naming the entry's
/// place.
void applyDigitized(Body& body, const std::vector<DigitizedSegment>& entries,
                    const std::string& name);

/// Every segment of the body in the thesis's form. Twist and scale are folded into the points
/// (they act in the ring's plane); a tilt cannot be written and is dropped, each such ring
/// noted in `dropped` as "segment ring N".
std::string formatDigitized(const Body& body, std::vector<std::string>* dropped = nullptr);

}  // namespace human
