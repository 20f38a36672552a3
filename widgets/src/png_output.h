// Offscreen images of a render window.
#pragma once

#include <vtkRenderWindow.h>

#include <string>

#include "human/widgets/output_error.h"

namespace human::widgets {

/// Renders the window and writes its RGB pixels as a PNG. The file is written atomically (a
/// temporary file beside it, then renamed), so a reader never sees half an image. Throws
/// OutputError naming the path.
void writePng(vtkRenderWindow* window, const std::string& path);

}  // namespace human::widgets
