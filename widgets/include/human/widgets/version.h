// Version of the VTK the widgets were built with, without exposing VTK to the caller.
#pragma once

#include <string>

namespace human::widgets {

/// e.g. "9.1.0".
std::string vtkVersion();

}  // namespace human::widgets
