// Conversion of a libhuman mesh into VTK data.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "human/mesh.h"

namespace human::widgets {

/// Points, triangles, the analytic point normals, point data "segment" (int) and "uv" as the
/// texture coordinates. Throws std::invalid_argument when the per-vertex arrays disagree in size.
vtkSmartPointer<vtkPolyData> toPolyData(const human::Mesh& mesh);

}  // namespace human::widgets
