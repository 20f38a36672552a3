// Offscreen rendering of one frame after another into PNG files, with one render window kept
// for the whole sequence (the batch rendering of `human render --bvh`).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "human/body.h"
#include "human/mesh.h"
#include "human/widgets/render.h"

namespace human::widgets {

/// What the views draw: the shaded surface, the grid of ring and meridian curves, or both.
enum class Draw { Surface, Grid, Both };

struct FrameOptions {
  RenderOptions render;  ///< layout, view, size, skeleton, strip texts
  Draw draw = Draw::Surface;
  /// A plain background colour (0..1) instead of the thesis's light green gradient.
  std::optional<std::array<double, 3>> background;
};

class FrameRenderer {
 public:
  /// Opens the offscreen window; needs an X server (DISPLAY).
  explicit FrameRenderer(const FrameOptions& options);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  /// Places the cameras around `bounds` (xmin, xmax, ...); without a call the cameras are
  /// fitted to the first frame shown.
  void fitCameras(const double bounds[6]);
  void setInfoText(const std::string& text);

  /// Shows the body and its mesh. The first call builds the scene; later calls update the
  /// VTK data in place (rebuilding it only when the mesh's layout changed).
  void show(const human::Body& body, const human::Mesh& mesh);
  /// Renders the current frame `frames` times without writing; returns the mean seconds.
  double renderFrames(int frames);
  /// Renders and writes the PNG atomically; throws OutputError when it cannot be written.
  /// Returns the seconds spent rendering and writing.
  double write(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Parses "#rrggbb", "r,g,b" (0..1 or 0..255) or a name (white, black, grey, green: the
/// thesis's light green); nullopt when it is none of these.
std::optional<std::array<double, 3>> parseColour(const std::string& text);

}  // namespace human::widgets
