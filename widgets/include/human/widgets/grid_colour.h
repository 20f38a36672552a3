// The colouring rule of the grid of thesis 3.3, without any VTK type: a grid point is drawn
// light blue on the half of its segment nearer the viewer and light red on the far half.
#pragma once

#include <Eigen/Geometry>

namespace human::widgets {

/// The grid's two colours (RGB bytes): the near half and the far half of a segment.
constexpr unsigned char kGridFront[3] = {70, 130, 235};
constexpr unsigned char kGridBack[3] = {230, 95, 95};

/// What the rule needs of a camera: its position, its direction of projection, and whether it
/// is parallel (then only the direction counts).
struct GridCamera {
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitY();
  bool parallel = true;
};

/// Whether `point`, on the grid of a segment whose frame is `segmentWorld` (origin at the
/// proximal joint, +z along the segment) and whose length is `length`, lies on the half nearer
/// the camera: split by the plane through the segment's axis that faces the eye, or, looking
/// along the axis, by the plane across its middle.
bool onFrontHalf(const Eigen::Vector3d& point, const Eigen::Isometry3d& segmentWorld, double length,
                 const GridCamera& camera);

/// onFrontHalf for many points of one segment seen by one camera: for a parallel camera the
/// splitting plane is the same for every point and is worked out once.
class GridHalves {
 public:
  GridHalves(const Eigen::Isometry3d& segmentWorld, double length, const GridCamera& camera);
  /// The same answer as onFrontHalf(point, segmentWorld, length, camera).
  bool front(const Eigen::Vector3d& point) const {
    return camera_.parallel ? (point - origin_).dot(normal_) > 0 : perspectiveFront(point);
  }

 private:
  bool perspectiveFront(const Eigen::Vector3d& point) const;

  Eigen::Isometry3d world_;
  double length_;
  GridCamera camera_;
  Eigen::Vector3d origin_, normal_;  // parallel cameras: front when (p - origin_) . normal_ > 0
};

}  // namespace human::widgets
