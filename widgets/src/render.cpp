#include "human/widgets/render.h"

#include <vtkNew.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <chrono>

#include "human/widgets/png_output.h"
#include "human/widgets/polydata.h"
#include "human/widgets/skeleton.h"
#include "human/widgets/surface.h"
#include "view_layout.h"

namespace human::widgets {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

RenderTimes renderToPng(const human::Body& body, const human::Mesh& mesh,
                        const RenderOptions& options, const std::string& path) {
  RenderTimes times;
  auto t = Clock::now();

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);  // the same pixels on every run and every Mesa build
  window->SetSize(options.width, options.height);

  ViewLayout layout(window);
  vtkSmartPointer<vtkPolyData> surface = toPolyData(mesh);
  layout.addProp(makeSurfaceActor(surface));
  vtkSmartPointer<vtkActor> skeleton = makeSkeletonActor(body);
  if (options.skeleton) layout.addOverlayProp(skeleton);

  if (options.four) {
    layout.layout(4);
    layout.setInfoText(options.info);
    layout.setHelpText(options.help.empty() ? ViewLayout::defaultHelpText() : options.help);
  } else {
    layout.setStripsVisible(false);
    layout.setLabelsVisible(false);  // a single view is a picture for a paper: no furniture
    layout.layout(1, {options.view});
  }

  // Fit to the surface; a body with no surface yet still has its skeleton.
  double bounds[6] = {-0.5, 0.5, -0.5, 0.5, 0, 1};
  if (surface->GetNumberOfPoints() > 0) {
    surface->GetBounds(bounds);
  } else if (body.size() > 0) {
    const double* b = skeleton->GetBounds();
    std::copy(b, b + 6, bounds);
  }
  layout.fitCameras(bounds);
  times.sceneSeconds = since(t);

  t = Clock::now();
  window->Render();
  window->WaitForCompletion();
  times.renderSeconds = since(t);

  if (options.timedFrames > 0) {
    t = Clock::now();
    for (int i = 0; i < options.timedFrames; ++i) {
      window->Render();
      window->WaitForCompletion();
    }
    times.frameSeconds = since(t) / options.timedFrames;
  }

  t = Clock::now();
  writePng(window, path);
  times.writeSeconds = since(t);
  return times;
}

}  // namespace human::widgets
