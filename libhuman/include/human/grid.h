// The grid of thesis 3.3: ring curves and vertical curves, evaluated on the cardinal surface.
#pragma once

#include <vector>

#include "human/body.h"

namespace human {

/// Polylines sampled on the surface's isoparametric curves, in world coordinates.
struct GridCurves {
  struct Curve {
    int segment = -1;  ///< the segment the curve belongs to
    int ring = -1;     ///< ring index in the segment for a ring curve, -1 for a vertical curve
    int point = -1;    ///< point index for a vertical curve, -1 for a ring curve
    int first = 0, count = 0;  ///< the curve's samples in `points`
    bool closed = false;       ///< ring curves are closed
  };
  std::vector<Eigen::Vector3d> points;
  std::vector<Curve> curves;
};

/// Each ring as the closed cardinal curve through its points (`samples` samples a span; a pole
/// ring gives none), and through each control point column the vertical curve over the spans
/// that begin at the segment's rings (so it runs on to the next segment's first ring). Both lie
/// exactly on the patches. `show`, when not empty, has one flag a segment and selects them.
GridCurves gridCurves(const Body& body, int samples, const std::vector<char>& show = {});

}  // namespace human
