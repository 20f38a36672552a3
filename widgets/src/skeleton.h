// The articulated structure of thesis figure 3-2: segments as white lines, joints as dots.
#pragma once

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "human/body.h"

namespace human::widgets {

/// One line per segment from its proximal joint W*(0,0,0) to its distal joint W*(0,0,L) and one
/// vertex per distinct joint; cell data "segment" (int) on the lines, -1 on the joint vertices.
vtkSmartPointer<vtkPolyData> skeletonPolyData(const human::Body& body);

/// White lines and small white round points, unlit, for skeletonPolyData().
vtkSmartPointer<vtkActor> makeSkeletonActor(const human::Body& body);

}  // namespace human::widgets
