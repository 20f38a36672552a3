#include "human/widgets/render.h"

#include <chrono>

#include "human/widgets/frame_renderer.h"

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
  FrameOptions frame;
  frame.render = options;
  FrameRenderer renderer(frame);
  renderer.show(body, mesh);
  times.sceneSeconds = since(t);
  times.renderSeconds = renderer.renderFrames(1);
  if (options.timedFrames > 0) times.frameSeconds = renderer.renderFrames(options.timedFrames);
  times.writeSeconds = renderer.write(path);
  return times;
}

}  // namespace human::widgets
