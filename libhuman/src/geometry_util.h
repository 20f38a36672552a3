// Small geometric helpers shared inside libhuman.
#pragma once

#include <cmath>

#include "human/body.h"

namespace human {

enum class RingShape { Pole, CounterClockwise, Clockwise, Flat };

/// Classifies a ring by its scaled points: a pole (all points coincide, e.g. zero size),
/// counter-clockwise or clockwise seen from +z, or flat (collinear points).
inline RingShape ringShape(const Ring& r) {
  double extent = 0, spread = 0, area = 0;
  const size_t n = r.points.size();
  if (n == 0) return RingShape::Pole;
  const Eigen::Vector2d s(r.sx, r.sy);
  const Eigen::Vector2d first = r.points[0].cwiseProduct(s);
  for (size_t j = 0; j < n; ++j) {
    const Eigen::Vector2d a = r.points[j].cwiseProduct(s);
    const Eigen::Vector2d b = r.points[(j + 1) % n].cwiseProduct(s);
    extent = std::max(extent, r.points[j].cwiseAbs().maxCoeff());
    spread = std::max(spread, (a - first).norm());
    area += a.x() * b.y() - b.x() * a.y();
  }
  if (spread <= 1e-12 * (1 + extent)) return RingShape::Pole;
  if (std::abs(area) <= 1e-12 * spread * spread) return RingShape::Flat;
  return area > 0 ? RingShape::CounterClockwise : RingShape::Clockwise;
}

}  // namespace human
