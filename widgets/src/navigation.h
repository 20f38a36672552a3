// The cameras of the four views, as the modeller moves them: which view is under a display
// position, display and world lengths, and zoom, pan and orbit on VTK's camera operations.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "view_layout.h"

namespace human::widgets {

/// The right, up and toward-the-eye directions of a view's camera, in world coordinates.
struct ViewBasis {
  Eigen::Vector3d right, up, towardEye;
};

class Navigation {
 public:
  explicit Navigation(ViewLayout& layout) : layout_(layout) {}

  /// The view whose viewport holds display position (x, y), if any, found by the window
  /// interactor's FindPokedRenderer; none in the gaps, on the strips and without an interactor.
  std::optional<View> viewAt(int x, int y) const;
  /// "At any boundary" of table 3-1: outside every view or within a few pixels of its edge.
  bool atBoundary(int x, int y) const;
  /// Display position of a world point in a view.
  Eigen::Vector2d toDisplay(View view, const Eigen::Vector3d& p) const;
  ViewBasis basis(View view) const;
  /// World length of one pixel at `at` in a view.
  double pixelSize(View view, const Eigen::Vector3d& at) const;

  /// Zoom by `factor` (> 1: closer): vtkCamera::Zoom for the orthographic views, Dolly for
  /// the perspective one.
  void zoom(View view, double factor);
  /// CHANGE VIEW's motion: the orthographic views pan with the pointer, the perspective view
  /// orbits about its focal point (vtkCamera Azimuth and Elevation).
  void drag(View view, int dx, int dy);
  /// Fits every camera to the bounds (xmin, xmax, ymin, ymax, zmin, zmax).
  void fit(const double bounds[6]);
  /// After a camera moved: every view's clipping range.
  void resetClipping();

 private:
  ViewLayout& layout_;
};

}  // namespace human::widgets
