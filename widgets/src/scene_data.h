// Small pieces shared by the modeller's scene and its picker: the scene's float points, and
// the rigid motion its world-coordinate actors may be drawn with (as their user matrix).
#pragma once

#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProp3D.h>
#include <vtkSmartPointer.h>

#include <Eigen/Geometry>
#include <chrono>

namespace human::widgets {

/// Empty points stored as float, as the scene's actors hold them.
vtkSmartPointer<vtkPoints> floatPoints();

/// Seconds since `t`, for the scene's timings.
inline double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// Writes `motion` into `m` (an isometry as a 4x4 matrix).
void setMatrix(vtkMatrix4x4* m, const Eigen::Isometry3d& motion);

/// The transform from an actor's data to the world: its user matrix, position, orientation
/// and scale together (vtkProp3D::GetMatrix).
Eigen::Affine3d dataToWorld(vtkProp3D* actor);

/// Bounds (xmin, xmax, ymin, ymax, zmin, zmax) of the points of `poly` moved by `motion`;
/// for the identity exactly vtkPolyData::GetBounds. False (and `out` untouched) without points.
bool movedBounds(vtkPolyData* poly, const Eigen::Isometry3d& motion, double out[6]);

}  // namespace human::widgets
