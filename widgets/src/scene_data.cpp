#include "scene_data.h"

#include <limits>

namespace human::widgets {

vtkSmartPointer<vtkPoints> floatPoints() {
  auto p = vtkSmartPointer<vtkPoints>::New();
  p->SetDataTypeToFloat();
  return p;
}

void setMatrix(vtkMatrix4x4* m, const Eigen::Isometry3d& motion) {
  const Eigen::Matrix4d& a = motion.matrix();
  double e[16];
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) e[4 * i + j] = a(i, j);
  }
  m->DeepCopy(e);
}

Eigen::Affine3d dataToWorld(vtkProp3D* actor) {
  vtkMatrix4x4* m = actor->GetMatrix();
  Eigen::Affine3d out;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) out.matrix()(i, j) = m->GetElement(i, j);
  }
  return out;
}

bool movedBounds(vtkPolyData* poly, const Eigen::Isometry3d& motion, double out[6]) {
  const vtkIdType n = poly->GetNumberOfPoints();
  if (n == 0) return false;
  if (motion.matrix() == Eigen::Matrix4d::Identity()) {
    poly->GetBounds(out);
    return true;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    poly->GetPoint(i, p);
    const Eigen::Vector3d w = motion * Eigen::Vector3d(p[0], p[1], p[2]);
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
  }
  for (int k = 0; k < 3; ++k) {
    out[2 * k] = lo[k];
    out[2 * k + 1] = hi[k];
  }
  return true;
}

}  // namespace human::widgets
