// Surfaces of one body side by side under one camera (human compare --image).
#pragma once

#include <string>
#include <vector>

#include "human/body.h"
#include "human/widgets/frame_renderer.h"
#include "human/widgets/view.h"

namespace human::widgets {

/// One panel: a surface, its caption (one or more lines at the top of the panel), and
/// optionally a per-vertex distance (mm) to colour it (empty: plain skin colour).
using SideBySidePanel = FramePanel;

struct SideBySideOptions {
  int width = 1500, height = 800;
  View view = View::Front;
  double distanceMax = 10;  ///< mm at the dark end of the colour scale (whole mm label best)
  std::string legend = "distance from the cardinal surface, mm";
  bool controlPoints = true;  ///< draw the body's control points as white dots
};

/// Renders the panels left to right with FrameRenderer's panels: each in its own viewport with
/// the same camera fitted to all of them, the control points as depth-tested white dots, and a
/// colour bar when any panel has distances. Needs an X server; writes `path` atomically (throws
/// OutputError).
void renderSideBySide(const human::Body& body, const std::vector<SideBySidePanel>& panels,
                      const SideBySideOptions& options, const std::string& path);

}  // namespace human::widgets
