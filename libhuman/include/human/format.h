// Number formatting for the text files libhuman writes: every number and angle written reads
// back to the same double.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "human/body.h"
#include "human/posture.h"
#include "human/units.h"

namespace human {

/// The shortest decimal form that reads back to exactly `d` ("0" for both zeros).
inline std::string formatNumber(double d) {
  if (d == 0) return "0";
  char buf[32];
  for (int prec = 6; prec < 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, d);
    if (std::strtod(buf, nullptr) == d) return buf;
  }
  std::snprintf(buf, sizeof buf, "%.17g", d);
  return buf;
}

/// An angle in degrees for a file whose reader applies radians(): the shortest decimal that
/// reads back to exactly `angle` (radians) when there is one, so that load, save, load is exact.
inline std::string formatDegrees(double angle) {
  if (angle == 0) return "0";
  const double d = degrees(angle);
  char buf[32];
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, d);
    const double v = std::strtod(buf, nullptr);
    if (radians(v) == angle) return formatNumber(v);  // "30", not "3e+01"
  }
  return formatNumber(d);
}

/// "[rx, ry, rz]" in degrees of a rotation that a reader rebuilds as jointRotation(radians(..)):
/// the fewest digits that rebuild `r` exactly, so that a rotation read from a file is written
/// back as it was; failing that, jointAngles(r) written by formatDegrees().
inline std::string formatRotationDegrees(const Eigen::Matrix3d& r) {
  const Eigen::Vector3d a = degrees(jointAngles(r));
  auto shown = [](double x, int prec) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*g", prec, x);
    return formatNumber(std::strtod(buf, nullptr));
  };
  for (int prec = 1; prec <= 17; ++prec) {
    const std::string x = shown(a.x(), prec), y = shown(a.y(), prec), z = shown(a.z(), prec);
    const Eigen::Vector3d back(std::strtod(x.c_str(), nullptr), std::strtod(y.c_str(), nullptr),
                               std::strtod(z.c_str(), nullptr));
    if (jointRotation(radians(back)) == r) return "[" + x + ", " + y + ", " + z + "]";
  }
  const Eigen::Vector3d b = jointAngles(r);
  return "[" + formatDegrees(b.x()) + ", " + formatDegrees(b.y()) + ", " + formatDegrees(b.z()) +
         "]";
}

/// "[a, b, c]" of angles given in radians, written in degrees by formatDegrees().
inline std::string formatDegreesVector(const Eigen::Vector3d& v) {
  return "[" + formatDegrees(v.x()) + ", " + formatDegrees(v.y()) + ", " + formatDegrees(v.z()) +
         "]";
}

/// "[x, y, z]" with every coordinate multiplied by `scale`.
inline std::string formatVector(const Eigen::Vector3d& v, double scale = 1) {
  return "[" + formatNumber(v.x() * scale) + ", " + formatNumber(v.y() * scale) + ", " +
         formatNumber(v.z() * scale) + "]";
}

}  // namespace human
