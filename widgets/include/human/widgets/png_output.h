// Offscreen images of a render window.
#pragma once

#include <vtkRenderWindow.h>

#include <stdexcept>
#include <string>

namespace human::widgets {

/// The output file could not be written (bad directory, no permission, disk full).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Renders the window and writes its RGB pixels as a PNG. The file is written atomically (a
/// temporary file beside it, then renamed), so a reader never sees half an image. Throws
/// OutputError naming the path.
void writePng(vtkRenderWindow* window, const std::string& path);

}  // namespace human::widgets
