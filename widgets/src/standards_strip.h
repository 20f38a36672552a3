// Thesis figure 6-5: "instead of displaying one leg, additional legs (these are the standard
// shapes) are displayed on top for references". The picked joint's standards as small views.
#pragma once

#include <vtkActor2D.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <cstdint>
#include <string>
#include <vector>

#include "human/body.h"
#include "human/shapes.h"

namespace human::widgets {

/// A column of small side views at the right edge of the window, one for each standard of a
/// joint in the order of their keys: the joint's two segments posed at the standard's key with
/// its rings, captioned with the key ("rx 80"). The standard at the joint's posture is framed.
/// The drawings are made again only when the standards, the joint or the window size change.
class StandardsStrip {
 public:
  explicit StandardsStrip(vtkRenderer* overlay);

  /// Shows joint `joint`'s standards `js` (drawn from `body`, posed at each key); `revision`
  /// is the Editor's standardsRevision(). `current` is the standard at the joint's posture
  /// (-1: none), framed.
  void show(const human::Body& body, const human::JointShapes& js, int joint, uint64_t revision,
            int current, int windowWidth, int windowHeight);
  void hide();
  bool visible() const { return visible_; }

  /// The standard (an index into the joint's standards) whose small view holds display point
  /// (x, y); -1 when none does or the strip is hidden.
  int standardAt(int x, int y) const;
  /// The small views in screen order, top first: which standard each shows, its caption, its
  /// box in display pixels (left, bottom, right, top).
  int size() const { return static_cast<int>(cells_.size()); }
  int standardOf(int cell) const { return cells_.at(cell).standard; }
  const std::string& caption(int cell) const { return cells_.at(cell).caption; }
  void cellBox(int cell, int box[4]) const;
  /// The framed standard (-1: none) and the title ("right knee", "... SHAPE off").
  int current() const { return current_; }
  std::string title() const;
  /// How many times the drawings were made.
  int builds() const { return builds_; }

 private:
  struct Cell {
    int standard;
    std::string caption;
    int box[4];
  };
  void build(const human::Body& body, const human::JointShapes& js, int windowWidth,
             int windowHeight);
  void frame();

  vtkSmartPointer<vtkPolyData> boxes_, lines_;
  vtkSmartPointer<vtkActor2D> boxActor_, lineActor_;
  vtkSmartPointer<vtkTextActor> title_;
  std::vector<vtkSmartPointer<vtkTextActor>> captions_;
  vtkRenderer* overlay_;
  std::vector<Cell> cells_;
  bool visible_ = false;
  int current_ = -1, builds_ = 0;
  // What the drawings were made for.
  struct Key {
    int joint = -1;
    uint64_t revision = 0;
    double lengths[2] = {0, 0};
    int width = 0, height = 0;
    bool operator==(const Key& o) const {
      return joint == o.joint && revision == o.revision && lengths[0] == o.lengths[0] &&
             lengths[1] == o.lengths[1] && width == o.width && height == o.height;
    }
  } built_;
};

}  // namespace human::widgets
