// The grid of thesis 3.3: the ring curves and the curves along the segments, drawn on the
// surface's own points.
#pragma once

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "human/mesh.h"

namespace human::widgets {

/// Line cells along the surface's ring rows (whole u) and meridians (whole v), on the points of
/// `surface` (made by toPolyData from `mesh`, so they move with it), and per-point colours
/// "grid colour": light blue where the surface faces the figure's front (+y), light red behind.
vtkSmartPointer<vtkPolyData> gridPolyData(const human::Mesh& mesh, vtkPolyData* surface);

/// Recolours the grid's points from the surface's current normals (after the surface moved).
void updateGridColours(vtkPolyData* grid, vtkPolyData* surface);

/// An unlit line actor for gridPolyData().
vtkSmartPointer<vtkActor> makeGridActor(vtkPolyData* grid);

}  // namespace human::widgets
