#include "human/widgets/version.h"

#include <vtkVersion.h>

namespace human::widgets {

std::string vtkVersion() { return vtkVersion::GetVTKVersion(); }

}  // namespace human::widgets
