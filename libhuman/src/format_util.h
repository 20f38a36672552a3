// Number formatting for the text files libhuman writes.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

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

/// An angle in degrees for a file whose reader multiplies by pi/180: the shortest decimal that
/// reads back to exactly `radians` when there is one, so that load, save, load is exact.
inline std::string formatDegrees(double radians) {
  constexpr double kDeg = M_PI / 180;
  if (radians == 0) return "0";
  const double d = radians / kDeg;
  char buf[32];
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, d);
    if (std::strtod(buf, nullptr) * kDeg == radians) return buf;
  }
  return formatNumber(d);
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
