#include "grid.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <map>
#include <set>

#include "human/widgets/grid_colour.h"

namespace human::widgets {
namespace {

bool whole(double x) { return std::abs(x - std::round(x)) < 1e-9; }

}  // namespace

vtkSmartPointer<vtkCellArray> gridLines(const human::Mesh& mesh) {
  // A pole is the only vertex of its chain at its u; every meridian runs into it.
  std::map<std::pair<int, long long>, int> perRow;
  auto rowKey = [&](int v) {
    return std::make_pair(mesh.chainOfVertex[v], std::llround(mesh.uv[v].x() * 1e6));
  };
  for (size_t v = 0; v < mesh.positions.size(); ++v) ++perRow[rowKey(static_cast<int>(v))];
  auto pole = [&](int v) { return perRow[rowKey(v)] == 1; };

  std::set<std::pair<int, int>> edges;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      int a = t[k], b = t[(k + 1) % 3];
      const Eigen::Vector2d &ua = mesh.uv[a], &ub = mesh.uv[b];
      const bool ring = whole(ua.x()) && std::abs(ua.x() - ub.x()) < 1e-9;
      const bool meridian = (whole(ua.y()) && std::abs(ua.y() - ub.y()) < 1e-9 && !ring) ||
                            (pole(a) && whole(ub.y())) || (pole(b) && whole(ua.y()));
      if (!ring && !meridian) continue;
      if (a > b) std::swap(a, b);
      edges.insert({a, b});
    }
  }
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& [a, b] : edges) {
    const vtkIdType ids[2] = {a, b};
    lines->InsertNextCell(2, ids);
  }
  return lines;
}

vtkSmartPointer<vtkPolyData> gridPolyData(vtkCellArray* lines, vtkPolyData* surface) {
  auto grid = vtkSmartPointer<vtkPolyData>::New();
  grid->SetPoints(surface->GetPoints());
  grid->SetLines(lines);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("grid colour");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(surface->GetNumberOfPoints());
  grid->GetPointData()->SetScalars(colours);
  return grid;
}

void colourGrid(vtkPolyData* grid, const human::Mesh& mesh, const human::Body& body,
                vtkCamera* camera) {
  auto* colours = vtkUnsignedCharArray::SafeDownCast(grid->GetPointData()->GetScalars());
  if (!colours || colours->GetNumberOfTuples() != static_cast<vtkIdType>(mesh.positions.size())) {
    return;
  }
  const std::vector<Eigen::Isometry3d> world = body.worldTransforms();
  GridCamera c;
  camera->GetPosition(c.eye.data());
  camera->GetDirectionOfProjection(c.direction.data());
  c.parallel = camera->GetParallelProjection();
  for (vtkIdType i = 0; i < colours->GetNumberOfTuples(); ++i) {
    const int s = mesh.segment[i];
    const bool front = s >= 0 && s < body.size() &&
                       onFrontHalf(mesh.positions[i], world[s], body.segment(s).length, c);
    colours->SetTypedTuple(i, front ? kGridFront : kGridBack);
  }
  colours->Modified();
}

vtkSmartPointer<vtkActor> makeGridActor(vtkPolyData* grid) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(grid);
  mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLighting(false);
  actor->GetProperty()->SetLineWidth(1.5);
  return actor;
}

}  // namespace human::widgets
