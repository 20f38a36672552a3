// What the modeller has picked (thesis 3.4.3), with no VTK type in it.
#pragma once

namespace human::widgets {

/// The object a pick found, or is selected: a segment, one of its rings, or a control point
/// (segment, ring, point). A vertical curve is a segment with `point` set and no ring.
struct Selection {
  enum class Kind { None, Segment, Ring, Point, VerticalCurve };
  Kind kind = Kind::None;
  int segment = -1, ring = -1, point = -1;
  bool empty() const { return kind == Kind::None; }
  bool operator==(const Selection& o) const {
    return kind == o.kind && segment == o.segment && ring == o.ring && point == o.point;
  }
};

}  // namespace human::widgets
