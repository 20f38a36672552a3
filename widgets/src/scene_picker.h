// Picking in any of the four views (thesis 3.4.3): the control point, segment, or ring or
// vertical curve under the cursor.
#pragma once

#include "modeller_scene.h"
#include "view_layout.h"

namespace human::widgets {

/// Picks in screen space with the camera and viewport of the view the cursor is in (the poked
/// renderer): every drawn control point, segment line and grid curve of that view is projected
/// where it is drawn (its actor's matrix applied: the scene moves a rigid motion that way),
/// and the one nearest the cursor within the tolerance wins; a control point within a few
/// pixels wins over any line, and of two equally near, the one nearer the eye. Tolerances are
/// fractions of the window's diagonal, as vtkPicker's are (PLATFORM.md: about 0.005 for lines).
/// vtkCellPicker would take the object nearest the eye anywhere inside its tolerance, which in
/// a figure this dense is often not the one under the cursor.
class ScenePicker {
 public:
  ScenePicker(ViewLayout& layout, ModellerScene& scene);
  /// What is under display position (x, y) in `view`, and its world position.
  Selection pick(View view, int x, int y, Eigen::Vector3d* where = nullptr);
  /// Time the last pick() took, seconds.
  double lastSeconds() const { return seconds_; }
  /// A control point this near (pixels) wins over lines.
  static constexpr double kPointPriorityPixels = 3;

 private:
  ViewLayout& layout_;
  ModellerScene& scene_;
  const double pointTolerance_ = 0.006, lineTolerance_ = 0.005;
  double seconds_ = 0;
};

}  // namespace human::widgets
