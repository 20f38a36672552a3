#include "skeleton.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

#include <vector>

namespace human::widgets {

vtkSmartPointer<vtkPolyData> skeletonPolyData(const human::Body& body) {
  const std::vector<Eigen::Isometry3d> world = body.worldTransforms();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines, joints;
  vtkNew<vtkIntArray> segmentIds;
  segmentIds->SetName("segment");

  // Point 2i is segment i's proximal joint, 2i+1 its distal joint. A child's proximal joint
  // normally coincides with its parent's distal joint; the dot is drawn once per distinct place.
  std::vector<Eigen::Vector3d> dots;
  auto addDot = [&](const Eigen::Vector3d& p, vtkIdType id) {
    for (const Eigen::Vector3d& q : dots) {
      if ((p - q).norm() < 1e-9) return;
    }
    dots.push_back(p);
    joints->InsertNextCell(1, &id);
  };
  for (int i = 0; i < body.size(); ++i) {
    const Eigen::Vector3d a = world[i] * Eigen::Vector3d::Zero();
    const Eigen::Vector3d b = world[i] * Eigen::Vector3d(0, 0, body.segment(i).length);
    const vtkIdType ids[2] = {points->InsertNextPoint(a.data()), points->InsertNextPoint(b.data())};
    lines->InsertNextCell(2, ids);
    addDot(a, ids[0]);
    addDot(b, ids[1]);
  }
  // Cell data follows VTK's cell order: vertices first, then lines.
  for (vtkIdType k = 0; k < joints->GetNumberOfCells(); ++k) segmentIds->InsertNextValue(-1);
  for (int i = 0; i < body.size(); ++i) segmentIds->InsertNextValue(i);

  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(joints);
  poly->SetLines(lines);
  poly->GetCellData()->AddArray(segmentIds);
  return poly;
}

vtkSmartPointer<vtkActor> makeSkeletonActor(const human::Body& body) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(skeletonPolyData(body));
  mapper->ScalarVisibilityOff();

  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* p = actor->GetProperty();
  p->SetColor(1, 1, 1);
  p->LightingOff();
  p->SetLineWidth(2);
  p->SetPointSize(6);
  p->RenderPointsAsSpheresOn();
  return actor;
}

}  // namespace human::widgets
