#include "human/widgets/grid.h"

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

namespace human::widgets {
namespace {

bool whole(double x) { return std::abs(x - std::round(x)) < 1e-9; }

}  // namespace

vtkSmartPointer<vtkPolyData> gridPolyData(const human::Mesh& mesh, vtkPolyData* surface) {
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
  vtkNew<vtkCellArray> lines;
  for (const auto& [a, b] : edges) {
    const vtkIdType ids[2] = {a, b};
    lines->InsertNextCell(2, ids);
  }
  auto grid = vtkSmartPointer<vtkPolyData>::New();
  grid->SetPoints(surface->GetPoints());
  grid->SetLines(lines);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("grid colour");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(surface->GetNumberOfPoints());
  grid->GetPointData()->SetScalars(colours);
  updateGridColours(grid, surface);
  return grid;
}

void updateGridColours(vtkPolyData* grid, vtkPolyData* surface) {
  auto* colours = vtkUnsignedCharArray::SafeDownCast(grid->GetPointData()->GetScalars());
  vtkDataArray* normals = surface->GetPointData()->GetNormals();
  if (!colours || !normals) return;
  // Thesis 3.3: light blue in front, light red at the back.
  const unsigned char front[3] = {120, 190, 255}, back[3] = {255, 150, 150};
  for (vtkIdType i = 0; i < colours->GetNumberOfTuples(); ++i) {
    colours->SetTypedTuple(i, normals->GetComponent(i, 1) >= 0 ? front : back);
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
