// Moving the X pointer, which VTK 9.1's X render window does not do (SetCursorPosition is a
// no-op there). Kept apart so that Xlib's macros (None, Status ...) stay out of other files.
#pragma once

#include <vtkRenderWindow.h>

namespace human::widgets {

/// Moves the pointer to display position (x, y) (origin at the bottom left) of an X window.
/// Returns false when the window is not a mapped X window.
bool warpPointer(vtkRenderWindow* window, int x, int y);

}  // namespace human::widgets
