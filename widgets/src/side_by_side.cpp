#include "human/widgets/side_by_side.h"

#include <stdexcept>

namespace human::widgets {

void renderSideBySide(const human::Body& body, const std::vector<SideBySidePanel>& panels,
                      const SideBySideOptions& options, const std::string& path) {
  if (panels.empty()) throw std::invalid_argument("renderSideBySide: no panels");
  FrameOptions frame;
  frame.render.four = false;
  frame.render.view = options.view;
  frame.render.width = options.width;
  frame.render.height = options.height;
  frame.panels.count = static_cast<int>(panels.size());
  for (const SideBySidePanel& p : panels) frame.panels.colourBar |= !p.values.empty();
  frame.panels.valueMax = options.distanceMax;
  frame.panels.colourBarTitle = options.legend;
  frame.panels.controlPoints = options.controlPoints;
  FrameRenderer renderer(frame);
  renderer.showPanels(body, panels);
  renderer.write(path);
}

}  // namespace human::widgets
