// The grid of thesis 3.3 as `human render --grid` draws it: the ring curves and the curves
// along the segments, on the surface's own points, coloured for each view by onFrontHalf().
#pragma once

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "human/body.h"
#include "human/mesh.h"

namespace human::widgets {

/// Line cells along the mesh's ring rows (whole u) and meridians (whole v), indexing its
/// vertices.
vtkSmartPointer<vtkCellArray> gridLines(const human::Mesh& mesh);

/// One view's grid: the points of `surface` (made by toPolyData, so they move with it), the
/// `lines`, and a per-point colour array for colourGrid().
vtkSmartPointer<vtkPolyData> gridPolyData(vtkCellArray* lines, vtkPolyData* surface);

/// Colours the grid's points for `camera`: each point by the segment it belongs to (the mesh's
/// per-vertex segment), near half blue, far half red.
void colourGrid(vtkPolyData* grid, const human::Mesh& mesh, const human::Body& body,
                vtkCamera* camera);

/// An unlit line actor for gridPolyData().
vtkSmartPointer<vtkActor> makeGridActor(vtkPolyData* grid);

}  // namespace human::widgets
