// Degrees in files and on screen, radians inside the code: the one conversion every part uses,
// so that a reader's `degrees * k` and a writer's `radians / k` are inverse to the last bit.
#pragma once

#include <Eigen/Core>

namespace human {

/// Radians in one degree.
constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180;

/// An angle given in degrees, in radians.
constexpr double radians(double degrees) { return degrees * kRadiansPerDegree; }
/// An angle given in radians, in degrees.
constexpr double degrees(double radians) { return radians / kRadiansPerDegree; }

/// Each angle of `degrees` in radians.
inline Eigen::Vector3d radians(const Eigen::Vector3d& degrees) {
  return degrees * kRadiansPerDegree;
}
/// Each angle of `radians` in degrees.
inline Eigen::Vector3d degrees(const Eigen::Vector3d& radians) {
  return radians / kRadiansPerDegree;
}

}  // namespace human
