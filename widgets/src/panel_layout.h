// The panels of FrameRenderer (human compare): viewports in a row, each under a caption strip,
// all looking through one camera, with a strip under them for a colour bar.
#pragma once

#include <vtkCamera.h>
#include <vtkLookupTable.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <array>
#include <string>
#include <vector>

#include "human/widgets/view.h"

namespace human::widgets {

/// `count` panels left to right on the light green of the modeller's views, 2 pixels apart, and
/// with `colourBar` a strip under them all. The scene renderers share one camera and the
/// modeller's lights; captions are one or more lines in the strip over each panel.
class PanelLayout {
 public:
  PanelLayout(vtkRenderWindow* window, int count, bool colourBar);
  PanelLayout(const PanelLayout&) = delete;
  PanelLayout& operator=(const PanelLayout&) = delete;

  int count() const { return static_cast<int>(scenes_.size()); }
  vtkRenderer* scene(int k) const { return scenes_[k]; }
  vtkCamera* camera() const { return camera_; }
  void setCaption(int k, const std::string& text);
  /// A plain background colour (0..1) for every panel instead of the gradient.
  void setBackground(const std::array<double, 3>& colour);

  /// Looks as `view` does in the modeller (GLOBAL in perspective) and fits the box (xmin, xmax,
  /// ...) into a panel with a small margin.
  void fitCamera(const double bounds[6], View view);
  /// Shows the colour bar of `colours` (0 to `max`) in the strip under the panels, its labels on
  /// round numbers where `max` allows, and `title` left of it. Needs `colourBar`.
  void showColourBar(vtkLookupTable* colours, double max, const std::string& title);

 private:
  vtkRenderWindow* window_;
  vtkSmartPointer<vtkCamera> camera_;
  std::vector<vtkSmartPointer<vtkRenderer>> scenes_;
  std::vector<vtkSmartPointer<vtkTextActor>> captions_;
  vtkSmartPointer<vtkRenderer> colourBar_;
  double aspect_ = 1;  ///< width / height of a panel's scene
  int barHeight_ = 0;  ///< pixels
};

/// The panels' colour scale: the skin colour at 0 to a deep blue at `max` and beyond.
vtkSmartPointer<vtkLookupTable> distanceColours(double max);

}  // namespace human::widgets
