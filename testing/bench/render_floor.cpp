// human_render_floor MODEL BVH FRAMES WxH DIR: the floor for `human render --bvh` batch
// rendering. One fixed mesh (frame 0's surface: the same number of triangles) is rendered FRAMES
// times in the same single perspective view, lights and camera as `human render --view
// perspective --no-skeleton` (the camera framing the whole range, as human's does), and written
// through the same PNG path; no posture, tessellation or data update happens between frames.
#include <vtkRenderWindow.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "human/bvh.h"
#include "human/io.h"
#include "human/retarget.h"
#include "human/tessellate.h"
#include "png_output.h"
#include "polydata.h"
#include "surface.h"
#include "view_layout.h"

int main(int argc, char** argv) {
  int w = 0, h = 0, frames = 0;
  if (argc != 6 || std::sscanf(argv[4], "%dx%d", &w, &h) != 2 ||
      std::sscanf(argv[3], "%d", &frames) != 1 || frames < 1) {
    std::fprintf(stderr, "usage: human_render_floor MODEL BVH FRAMES WxH DIR\n");
    return 2;
  }
  const human::Body model = human::loadBody(argv[1]);
  const human::Bvh bvh = human::loadBvh(argv[2]);
  const human::BvhRetarget retarget(model, bvh, human::defaultBvhMap(bvh, model));
  human::Tessellator tessellator(9);
  double bounds[6] = {1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
  human::Mesh first;
  for (int f = 0; f < std::min(frames, bvh.frames); ++f) {
    human::Body body = model;
    human::applyPosture(body, retarget.posture(f));
    const human::Mesh& mesh = tessellator.update(body);
    if (f == 0) first = mesh;
    const human::MeshMeasures m = human::measure(mesh);
    for (int a = 0; a < 3; ++a) {
      bounds[2 * a] = std::min(bounds[2 * a], m.boundsMin[a]);
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], m.boundsMax[a]);
    }
  }

  vtkSmartPointer<vtkRenderWindow> window = human::widgets::offscreenWindow(w, h);
  human::widgets::ViewLayout layout(window);
  layout.setStripsVisible(false);
  layout.setLabelsVisible(false);
  layout.layout(1, {human::widgets::View::Global});
  vtkSmartPointer<vtkPolyData> poly = human::widgets::toPolyData(first);
  layout.addProp(human::widgets::makeSurfaceActor(poly));
  layout.fitCameras(bounds);

  const auto start = std::chrono::steady_clock::now();
  for (int f = 0; f < frames; ++f) {
    window->Render();
    window->WaitForCompletion();
    human::widgets::writePng(window, std::string(argv[5]) + "/floor-" + std::to_string(f) + ".png");
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("floor: %d frames of %lld triangles at %dx%d in %.2f s: %.1f frames a second\n",
              frames, static_cast<long long>(poly->GetNumberOfPolys()), w, h, s, frames / s);
  return 0;
}
