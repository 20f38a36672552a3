// The grid of thesis 3.3: ring curves and vertical curves, evaluated on the cardinal surface.
#pragma once

#include <vector>

#include "human/body.h"
#include "human/change.h"

namespace human {

/// Polylines sampled on the surface's isoparametric curves, in world coordinates.
struct GridCurves {
  struct Curve {
    int segment = -1;  ///< the segment the curve belongs to
    int ring = -1;     ///< ring index in the segment for a ring curve, -1 for a vertical curve
    int point = -1;    ///< point index for a vertical curve, -1 for a ring curve
    int first = 0, count = 0;  ///< the curve's samples in `points`
    bool closed = false;       ///< ring curves are closed
    /// Set by updateGridCurves on the curves of the chains it evaluated again: whether the
    /// samples or the segment's placement changed (the caller need not look at the others).
    bool changed = true;
  };
  std::vector<Eigen::Vector3d> points;
  std::vector<Curve> curves;

  /// The curves of one chain of the body: consecutive in `curves` and in `points`.
  struct ChainSpan {
    Chain chain;
    int firstPoint = 0, pointCount = 0, firstCurve = 0, curveCount = 0;
    bool dirty = false;  ///< set by updateGridCurves when it evaluated the chain again
  };
  std::vector<ChainSpan> chains;
  int samples = 1;         ///< samples a span
  std::vector<char> show;  ///< the segments shown (empty: all)
};

/// Each ring as the closed cardinal curve through its points (`samples` samples a span; a pole
/// ring gives none), and through each control point column the vertical curve over the spans
/// that begin at the segment's rings (so it runs on to the next segment's first ring). Both lie
/// exactly on the patches. `show`, when not empty, has one flag a segment and selects them.
GridCurves gridCurves(const Body& body, int samples, const std::vector<char>& show = {});
/// The same with the body's world transforms already at hand.
GridCurves gridCurves(const Body& body, const std::vector<Eigen::Isometry3d>& world, int samples,
                      const std::vector<char>& show = {});

/// Brings curves made by gridCurves up to date with `body` after `change` (the Editor's
/// record): only the chains with a segment that moved or changed shape are evaluated again, in
/// place, and marked dirty (the caller clears the marks). Returns true when the layout had to
/// be made again (topology, or a ring that became a pole), false when only points moved.
bool updateGridCurves(const Body& body, const std::vector<Eigen::Isometry3d>& world,
                      const BodyChange& change, GridCurves& g);

}  // namespace human
