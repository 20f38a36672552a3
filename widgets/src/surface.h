// The shaded body surface.
#pragma once

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace human::widgets {

/// A Phong-shaded, skin-coloured actor for a surface made by toPolyData(); it uses the
/// analytic normals and colours by material, not by the "segment" array.
vtkSmartPointer<vtkActor> makeSurfaceActor(vtkPolyData* surface);

}  // namespace human::widgets
