// Photographs behind the FRONT and SIDE views (thesis 7.3: shaping the figure over pictures of
// a real body), scaled so that the photograph's height is the subject's height, standing on the
// figure's floor, centred on the figure, behind it.
#pragma once

#include <vtkImageActor.h>
#include <vtkSmartPointer.h>

#include <string>

#include "view_layout.h"

namespace human::widgets {

class ReferenceImages {
 public:
  /// Reads the photographs ("" for none); throws human::ParseError ("file:1:1: what") for a
  /// file that is missing or not a PNG or JPEG image. `height`: metres the photograph's height
  /// stands for (0: the figure's).
  ReferenceImages(ViewLayout& layout, const std::string& front, const std::string& side,
                  double height, double opacity);
  /// Places them for the figure within `bounds` (xmin, xmax, ymin, ymax, zmin, zmax).
  void place(const double bounds[6]);
  /// 0 hides them; 1 is opaque.
  void setOpacity(double opacity);
  double opacity() const { return opacity_; }
  /// The next of the opacities 0.25, 0.5, 0.75, 0 (hidden).
  double nextOpacity();
  vtkImageActor* actor(View v) const { return v == View::Front ? front_ : side_; }
  bool any() const { return front_ || side_; }

 private:
  vtkSmartPointer<vtkImageActor> front_, side_;
  double height_, opacity_;
};

}  // namespace human::widgets
