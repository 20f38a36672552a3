// One call that renders a body offscreen to a PNG; the app uses this and no VTK type.
#pragma once

#include <string>

#include "human/body.h"
#include "human/mesh.h"
#include "human/widgets/view.h"

namespace human::widgets {

struct RenderOptions {
  bool four = true;         ///< the thesis's four-view layout with its two text strips
  View view = View::Front;  ///< the single view when `four` is false
  int width = 1280, height = 800;
  bool skeleton = true;  ///< draw the segments and joints over the surface
  std::string info;      ///< top strip text (four-view only)
  std::string help;      ///< bottom strip text; empty gives ViewLayout::defaultHelpText()
  int timedFrames = 0;   ///< frames rendered again after the first, to time a frame
};

struct RenderTimes {
  double sceneSeconds = 0;   ///< building the VTK data, actors and layout
  double renderSeconds = 0;  ///< the first frame, including OpenGL start-up
  double frameSeconds = 0;   ///< mean of the timed frames (0 when none were asked for)
  double writeSeconds = 0;   ///< reading back and writing the PNG
};

/// Renders `mesh` (and the skeleton of `body`) offscreen and writes `path` atomically. Needs an
/// X server (DISPLAY). Throws OutputError when the file cannot be written.
RenderTimes renderToPng(const human::Body& body, const human::Mesh& mesh,
                        const RenderOptions& options, const std::string& path);

}  // namespace human::widgets
