// Conversion of a libhuman mesh into VTK data: the one place where a Mesh becomes polydata.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "human/mesh.h"

namespace human::widgets {

/// Points, triangles, the analytic point normals, point data "segment" (int) and "uv" as the
/// texture coordinates. Throws std::invalid_argument when the per-vertex arrays disagree in size.
vtkSmartPointer<vtkPolyData> toPolyData(const human::Mesh& mesh);

/// Brings `poly` (made by toPolyData, or empty) up to `mesh`: when the vertex and triangle
/// counts are unchanged only the points and normals are written, in place (float or double
/// points alike); otherwise everything is rebuilt. Returns true when it was rebuilt.
bool updatePolyData(vtkPolyData* poly, const human::Mesh& mesh);

}  // namespace human::widgets
