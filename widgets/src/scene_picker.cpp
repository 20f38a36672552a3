#include "scene_picker.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "scene_data.h"

namespace human::widgets {
namespace {

// World to display pixels (x, y) and depth (z in normalised device coordinates) for one view.
class Projection {
 public:
  explicit Projection(vtkRenderer* r) {
    const int* size = r->GetRenderWindow()->GetSize();
    const double* vp = r->GetViewport();
    x0_ = vp[0] * size[0];
    y0_ = vp[1] * size[1];
    w_ = (vp[2] - vp[0]) * size[0];
    h_ = (vp[3] - vp[1]) * size[1];
    vtkMatrix4x4* m =
        r->GetActiveCamera()->GetCompositeProjectionTransformMatrix(w_ / std::max(h_, 1.0), -1, 1);
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) m_(i, j) = m->GetElement(i, j);
    }
  }
  Eigen::Vector3d operator()(const Eigen::Vector3d& p) const {
    const Eigen::Vector4d q = m_ * p.homogeneous();
    const double w = std::abs(q.w()) > 1e-300 ? q.w() : 1e-300;
    return Eigen::Vector3d(x0_ + (q.x() / w + 1) * w_ / 2, y0_ + (q.y() / w + 1) * h_ / 2,
                           q.z() / w);
  }

 private:
  Eigen::Matrix4d m_;
  double x0_, y0_, w_, h_;
};

struct Hit {
  vtkIdType cell = -1;
  double distance = std::numeric_limits<double>::infinity();
  double depth = std::numeric_limits<double>::infinity();
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
};

// Nearer on the screen; within half a pixel, nearer the eye.
bool better(double distance, double depth, const Hit& than) {
  if (distance < than.distance - 0.5) return true;
  if (distance > than.distance + 0.5) return false;
  return depth < than.depth;
}

vtkPolyData* dataOf(vtkActor* actor) {
  if (!actor || !actor->GetVisibility() || !actor->GetPickable()) return nullptr;
  return vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
}

// Point `id` of an actor's data where it is drawn: moved by the actor's matrix (the scene
// draws a rigid motion of the figure that way).
Eigen::Vector3d drawnPoint(vtkPolyData* data, vtkIdType id, const Eigen::Affine3d& toWorld) {
  double p[3];
  data->GetPoint(id, p);
  return toWorld * Eigen::Vector3d(p[0], p[1], p[2]);
}

// The nearest vertex cell (each holds one point) within `tolerance` pixels.
Hit nearestVertex(vtkActor* actor, const Projection& project, const Eigen::Vector2d& q,
                  double tolerance) {
  Hit best;
  vtkPolyData* data = dataOf(actor);
  if (!data) return best;
  const Eigen::Affine3d toWorld = dataToWorld(actor);
  vtkCellArray* verts = data->GetVerts();
  vtkIdType n;
  const vtkIdType* ids;
  verts->InitTraversal();
  for (vtkIdType c = 0; verts->GetNextCell(n, ids); ++c) {
    if (n < 1) continue;
    const Eigen::Vector3d p = drawnPoint(data, ids[0], toWorld);
    const Eigen::Vector3d s = project(p);
    if (s.z() < -1 || s.z() > 1) continue;  // outside the clipping range
    const double d = (s.head<2>() - q).norm();
    if (d <= tolerance && better(d, s.z(), best)) {
      best.cell = c;
      best.distance = d;
      best.depth = s.z();
      best.at = p;
    }
  }
  return best;
}

// The nearest two-point line cell within `tolerance` pixels, and the world point under q.
Hit nearestLine(vtkActor* actor, const Projection& project, const Eigen::Vector2d& q,
                double tolerance) {
  Hit best;
  vtkPolyData* data = dataOf(actor);
  if (!data) return best;
  const Eigen::Affine3d toWorld = dataToWorld(actor);
  vtkCellArray* lines = data->GetLines();
  vtkIdType n;
  const vtkIdType* ids;
  lines->InitTraversal();
  for (vtkIdType c = 0; lines->GetNextCell(n, ids); ++c) {
    if (n < 2) continue;
    const Eigen::Vector3d a = drawnPoint(data, ids[0], toWorld);
    const Eigen::Vector3d b = drawnPoint(data, ids[1], toWorld);
    const Eigen::Vector3d sa = project(a), sb = project(b);
    if ((sa.z() < -1 && sb.z() < -1) || (sa.z() > 1 && sb.z() > 1)) continue;
    const Eigen::Vector2d ab = sb.head<2>() - sa.head<2>();
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((q - sa.head<2>()).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (q - (sa.head<2>() + t * ab)).norm();
    const double z = sa.z() + t * (sb.z() - sa.z());
    if (d <= tolerance && better(d, z, best)) {
      best.cell = c;
      best.distance = d;
      best.depth = z;
      best.at = a + t * (b - a);
    }
  }
  return best;
}

}  // namespace

ScenePicker::ScenePicker(ViewLayout& layout, ModellerScene& scene)
    : layout_(layout), scene_(scene) {}

Selection ScenePicker::pick(View view, int x, int y, Eigen::Vector3d* where) {
  const auto t0 = std::chrono::steady_clock::now();
  vtkRenderer* renderer = layout_.renderer(view);
  const int* size = renderer->GetRenderWindow()->GetSize();
  const double diagonal = std::hypot(size[0], size[1]);
  const Projection project(renderer);
  const Eigen::Vector2d q(x, y);

  const Hit point = nearestVertex(scene_.pointsActor(), project, q, pointTolerance_ * diagonal);
  const Hit segment = nearestLine(scene_.skeletonActor(), project, q, lineTolerance_ * diagonal);
  const Hit curve = nearestLine(scene_.gridActor(view), project, q, lineTolerance_ * diagonal);

  Selection s;
  const Hit* best = nullptr;
  if (point.cell >= 0 && point.distance <= kPointPriorityPixels) {
    best = &point;
    s = scene_.pointOfCell(point.cell);
  } else {
    // Points first, then segments, then curves when equally near.
    if (point.cell >= 0) best = &point;
    if (segment.cell >= 0 && (!best || segment.distance < best->distance - 0.5)) best = &segment;
    if (curve.cell >= 0 && (!best || curve.distance < best->distance - 0.5)) best = &curve;
    if (best == &point) s = scene_.pointOfCell(point.cell);
    if (best == &segment) s = scene_.segmentOfCell(segment.cell);
    if (best == &curve) s = scene_.curveOfCell(curve.cell);
  }
  if (where && best) *where = best->at;
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace human::widgets
