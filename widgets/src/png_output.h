// Offscreen render windows and their images.
#pragma once

#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>

#include <string>

#include "human/widgets/output_error.h"

namespace human::widgets {

/// An offscreen window of the given size without multisampling, so that every run and every
/// Mesa build gives the same pixels. Needs an X server (DISPLAY).
vtkSmartPointer<vtkRenderWindow> offscreenWindow(int width, int height);

/// Renders the window and writes its RGB pixels as a PNG. The file is written atomically (a
/// temporary file beside it, then renamed), so a reader never sees half an image. Throws
/// OutputError naming the path.
void writePng(vtkRenderWindow* window, const std::string& path);

}  // namespace human::widgets
