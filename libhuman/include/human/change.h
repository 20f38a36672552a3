// What edits changed in a body: the record the Editor publishes so that the tessellator, the
// grid curves and the scene update only what changed, instead of each comparing the whole body
// with a copy of its own.
#pragma once

#include <utility>
#include <vector>

namespace human {

class Body;

/// The parts of a body that one or more edits changed. A default-constructed record says
/// nothing changed; everything() says anything may have (a fresh body, a load).
class BodyChange {
 public:
  /// Anything may have changed: consumers rebuild from scratch.
  void everything() { all_ = true; }
  /// Ring or point counts changed (insert or delete a ring, a shape loaded): rebuild.
  void topology() { topology_ = true; }
  /// The root placement moved.
  void root() { root_ = true; }
  /// The segment's own placement in its parent changed (its pose or rest placement, or its
  /// parent's length); every segment below it moves with it.
  void placed(int segment);
  /// The parameters or points of one ring changed (`ring` -1: possibly every ring).
  void shaped(int segment, int ring = -1);
  /// Adds what another record says.
  void merge(const BodyChange& other);
  void clear() { *this = BodyChange(); }

  bool all() const { return all_; }
  /// True when consumers must rebuild their layout (all() or topology()).
  bool rebuild() const { return all_ || topology_; }
  bool rootMoved() const { return root_; }
  bool empty() const { return !all_ && !topology_ && !root_ && placed_.empty() && rings_.empty(); }
  bool wasPlaced(int segment) const;
  /// True when ring `ring` of the segment may have changed.
  bool ringShaped(int segment, int ring) const;
  /// True when any ring of the segment may have changed.
  bool segmentShaped(int segment) const;
  /// The segments placed or shaped, each once, in increasing order.
  std::vector<int> segments() const;
  /// Per segment of `body`: its world transform may have changed (it or an ancestor was
  /// placed, or the root moved; every segment when all()).
  std::vector<char> moved(const Body& body) const;
  /// True when the change moves the whole of `body` by one rigid motion and reshapes nothing:
  /// only the root and the placement of the body's one root segment changed (MOVE OBJECT, a
  /// pelvis drag). An empty change is not rigid.
  bool rigid(const Body& body) const;

 private:
  bool all_ = false, topology_ = false, root_ = false;
  std::vector<int> placed_;                 // sorted, unique
  std::vector<std::pair<int, int>> rings_;  // sorted, unique; ring -1 for the whole segment
};

}  // namespace human
