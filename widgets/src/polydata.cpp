#include "polydata.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTypeInt32Array.h>

#include <stdexcept>

namespace human::widgets {
namespace {

template <typename T>
void writePositions(T* out, const human::Mesh& mesh) {
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    for (int k = 0; k < 3; ++k) out[3 * i + k] = static_cast<T>(mesh.positions[i][k]);
  }
}

}  // namespace

vtkSmartPointer<vtkPolyData> toPolyData(const human::Mesh& mesh) {
  const vtkIdType n = static_cast<vtkIdType>(mesh.positions.size());
  if (mesh.normals.size() != mesh.positions.size() || mesh.uv.size() != mesh.positions.size() ||
      mesh.segment.size() != mesh.positions.size()) {
    throw std::invalid_argument("toPolyData: per-vertex arrays differ in size");
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> uv;
  uv->SetName("uv");
  uv->SetNumberOfComponents(2);
  uv->SetNumberOfTuples(n);
  vtkNew<vtkIntArray> segment;
  segment->SetName("segment");
  segment->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i) {
    points->SetPoint(i, mesh.positions[i].data());
    const Eigen::Vector3f nf = mesh.normals[i].cast<float>();
    normals->SetTypedTuple(i, nf.data());
    const Eigen::Vector2f tf = mesh.uv[i].cast<float>();
    uv->SetTypedTuple(i, tf.data());
    segment->SetValue(i, mesh.segment[i]);
  }

  // Connectivity straight from the index triples: offsets 0, 3, 6, ...
  const vtkIdType nt = static_cast<vtkIdType>(mesh.triangles.size());
  vtkNew<vtkTypeInt32Array> offsets;
  offsets->SetNumberOfValues(nt + 1);
  vtkNew<vtkTypeInt32Array> connectivity;
  connectivity->SetNumberOfValues(3 * nt);
  for (vtkIdType t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int32_t v = mesh.triangles[t][k];
      if (v < 0 || v >= n) throw std::invalid_argument("toPolyData: triangle index out of range");
      connectivity->SetValue(3 * t + k, v);
    }
    offsets->SetValue(t, static_cast<int32_t>(3 * t));
  }
  offsets->SetValue(nt, static_cast<int32_t>(3 * nt));
  vtkNew<vtkCellArray> triangles;
  triangles->SetData(offsets, connectivity);

  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(triangles);
  poly->GetPointData()->SetNormals(normals);
  poly->GetPointData()->SetTCoords(uv);
  poly->GetPointData()->AddArray(segment);
  return poly;
}

bool updatePolyData(vtkPolyData* poly, const human::Mesh& mesh) {
  vtkPoints* points = poly->GetPoints();
  auto* normals = vtkFloatArray::SafeDownCast(poly->GetPointData()->GetNormals());
  const vtkIdType n = static_cast<vtkIdType>(mesh.positions.size());
  vtkCellArray* polys = poly->GetPolys();
  const bool same = points && normals && points->GetNumberOfPoints() == n &&
                    normals->GetNumberOfTuples() == n &&
                    mesh.normals.size() == mesh.positions.size() && polys &&
                    polys->GetNumberOfCells() == static_cast<vtkIdType>(mesh.triangles.size());
  if (!same) {
    poly->ShallowCopy(toPolyData(mesh));
    return true;
  }
  if (auto* d = vtkDoubleArray::SafeDownCast(points->GetData())) {
    writePositions(d->GetPointer(0), mesh);
  } else if (auto* f = vtkFloatArray::SafeDownCast(points->GetData())) {
    writePositions(f->GetPointer(0), mesh);
  } else {
    for (vtkIdType i = 0; i < n; ++i) points->SetPoint(i, mesh.positions[i].data());
  }
  float* q = normals->GetPointer(0);
  for (vtkIdType i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) q[3 * i + k] = static_cast<float>(mesh.normals[i][k]);
  }
  points->GetData()->Modified();
  points->Modified();
  normals->Modified();
  poly->Modified();
  return false;
}

}  // namespace human::widgets
