#include "human/widgets/scene_picker.h"

#include <vtkCell.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <chrono>
#include <limits>

namespace human::widgets {
namespace {

// Screen distance from (x, y) to the projection of a point, or of a line cell.
Eigen::Vector2d project(vtkRenderer* r, const double p[3]) {
  r->SetWorldPoint(p[0], p[1], p[2], 1);
  r->WorldToDisplay();
  const double* d = r->GetDisplayPoint();
  return Eigen::Vector2d(d[0], d[1]);
}

double distanceToCell(vtkRenderer* r, vtkActor* actor, vtkIdType cell, double x, double y) {
  auto* data = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
  if (!data || cell < 0 || cell >= data->GetNumberOfCells()) {
    return std::numeric_limits<double>::infinity();
  }
  vtkCell* c = data->GetCell(cell);
  const Eigen::Vector2d q(x, y);
  double p[3];
  data->GetPoint(c->GetPointId(0), p);
  const Eigen::Vector2d a = project(r, p);
  if (c->GetNumberOfPoints() < 2) return (q - a).norm();
  data->GetPoint(c->GetPointId(1), p);
  const Eigen::Vector2d b = project(r, p);
  const Eigen::Vector2d ab = b - a;
  const double t =
      ab.squaredNorm() > 0 ? std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0;
  return (q - (a + t * ab)).norm();
}

}  // namespace

ScenePicker::ScenePicker(ViewLayout& layout, ModellerScene& scene)
    : layout_(layout), scene_(scene) {
  picker_ = vtkSmartPointer<vtkCellPicker>::New();
  picker_->PickFromListOn();
  picker_->PickClippingPlanesOff();
}

void ScenePicker::setTolerances(double points, double lines) {
  pointTolerance_ = points;
  lineTolerance_ = lines;
}

Selection ScenePicker::pick(View view, int x, int y, Eigen::Vector3d* where) {
  const auto t0 = std::chrono::steady_clock::now();
  vtkRenderer* renderer = layout_.renderer(view);
  struct Hit {
    Selection s;
    double distance = std::numeric_limits<double>::infinity();
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
  };
  auto attempt = [&](vtkActor* actor, double tolerance, auto toSelection) {
    Hit h;
    if (!actor || !actor->GetVisibility() || !actor->GetPickable()) return h;
    picker_->InitializePickList();
    picker_->AddPickList(actor);
    picker_->SetTolerance(tolerance);
    if (!picker_->Pick(x, y, 0, renderer)) return h;
    const vtkIdType cell = picker_->GetCellId();
    h.s = toSelection(cell);
    if (h.s.empty()) return h;
    h.distance = distanceToCell(renderer, actor, cell, x, y);
    picker_->GetPickPosition(h.at.data());
    return h;
  };
  const Hit point = attempt(scene_.pointsActor(), pointTolerance_,
                            [&](vtkIdType c) { return scene_.pointOfCell(c); });
  const Hit segment = attempt(scene_.skeletonActor(), lineTolerance_,
                              [&](vtkIdType c) { return scene_.segmentOfCell(c); });
  const Hit curve = attempt(scene_.gridActor(view), lineTolerance_,
                            [&](vtkIdType c) { return scene_.curveOfCell(c); });
  // A control point right under the cursor wins; otherwise the nearest object on the screen,
  // points before segments before curves when equally near.
  const Hit* best = &point;
  if (point.distance > kPointPriorityPixels) {
    for (const Hit* h : {&segment, &curve}) {
      if (h->distance < best->distance) best = h;
    }
  }
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (where) *where = best->at;
  return best->s;
}

}  // namespace human::widgets
