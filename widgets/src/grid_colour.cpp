#include "human/widgets/grid_colour.h"

namespace human::widgets {

bool onFrontHalf(const Eigen::Vector3d& point, const Eigen::Isometry3d& segmentWorld, double length,
                 const GridCamera& camera) {
  const Eigen::Vector3d o = segmentWorld.translation();
  const Eigen::Vector3d d = segmentWorld.linear().col(2);
  const Eigen::Vector3d e =
      camera.parallel ? Eigen::Vector3d(-camera.direction) : (camera.eye - point).normalized();
  const Eigen::Vector3d across = e - e.dot(d) * d;
  // Nearly along the axis the plane through it is ill-defined: split across the middle.
  return across.norm() > 0.1 ? (point - o).dot(across) > 0
                             : (point - (o + 0.5 * length * d)).dot(e) > 0;
}

GridHalves::GridHalves(const Eigen::Isometry3d& segmentWorld, double length,
                       const GridCamera& camera)
    : world_(segmentWorld), length_(length), camera_(camera) {
  if (!camera.parallel) return;
  const Eigen::Vector3d o = segmentWorld.translation();
  const Eigen::Vector3d d = segmentWorld.linear().col(2);
  const Eigen::Vector3d e = -camera.direction;
  const Eigen::Vector3d across = e - e.dot(d) * d;
  const bool along = !(across.norm() > 0.1);
  origin_ = along ? Eigen::Vector3d(o + 0.5 * length * d) : o;
  normal_ = along ? e : across;
}

bool GridHalves::perspectiveFront(const Eigen::Vector3d& point) const {
  return onFrontHalf(point, world_, length_, camera_);
}

}  // namespace human::widgets
