#include "x_pointer.h"

#include <X11/Xlib.h>
#include <vtkXOpenGLRenderWindow.h>

namespace human::widgets {

bool warpPointer(vtkRenderWindow* window, int x, int y) {
  auto* xw = vtkXOpenGLRenderWindow::SafeDownCast(window);
  if (!xw || xw->GetOffScreenRendering() || !xw->GetDisplayId() || !xw->GetWindowId()) {
    return false;
  }
  XWarpPointer(xw->GetDisplayId(), None, xw->GetWindowId(), 0, 0, 0, 0, x,
               window->GetSize()[1] - 1 - y);
  XFlush(xw->GetDisplayId());
  return true;
}

}  // namespace human::widgets
