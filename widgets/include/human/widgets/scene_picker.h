// Picking in any of the four views (thesis 3.4.3): a control point, else a segment, else a ring
// or vertical curve, under the cursor.
#pragma once

#include <vtkCellPicker.h>
#include <vtkSmartPointer.h>

#include "human/widgets/modeller_scene.h"
#include "human/widgets/view_layout.h"

namespace human::widgets {

/// vtkCellPicker over the scene's pickable actors, given the view the cursor is in (the poked
/// renderer). Tolerances are fractions of the window's diagonal (PLATFORM.md: about 0.005 picks
/// lines; VTK's default misses them). Of the point, segment and curve within tolerance, a point
/// within a few pixels wins, else the one nearest the cursor on the screen.
class ScenePicker {
 public:
  ScenePicker(ViewLayout& layout, ModellerScene& scene);
  /// What is under display position (x, y) in `view`, and where on it (world coordinates).
  Selection pick(View view, int x, int y, Eigen::Vector3d* where = nullptr);
  static constexpr double kPointPriorityPixels = 3;
  void setTolerances(double points, double lines);
  /// Time the last pick() took, seconds.
  double lastSeconds() const { return seconds_; }

 private:
  ViewLayout& layout_;
  ModellerScene& scene_;
  vtkSmartPointer<vtkCellPicker> picker_;
  double pointTolerance_ = 0.006, lineTolerance_ = 0.004;
  double seconds_ = 0;
};

}  // namespace human::widgets
