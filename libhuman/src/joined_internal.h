// Pieces of the joined surface shared by its planner and its mesher.
#pragma once

#include <array>
#include <vector>

#include "human/joined_surface.h"

namespace human::joined {

/// A point of a seam curve with its s-derivative and the surface's outward normal there.
struct PortPoint {
  double u = 0, v = 0;  ///< where on the tube, in its domain
  Eigen::Vector3d position, tangent, normal;
};

/// The loop where a sleeve leaves its parent, at s in [0, 1).
PortPoint portAt(const ChainSurface& surface, const JunctionPort& port, double s);
/// The child's ring `ring` as the loop where the sleeve meets it, at s in [0, 1).
PortPoint ringAt(const ChainSurface& surface, int ring, double s);

/// What a sleeve is evaluated from.
struct SleeveSurfaces {
  const ChainSurface* parent;
  const ChainSurface* child;
  const Junction* junction;
};

/// The sleeve at (s, t): a cubic Hermite blend across (t) between the port loop and the child's
/// ring, with end tangents in each tube's tangent plane, across its seam. dv is d/ds, du d/dt.
PatchSample sleeveAt(const SleeveSurfaces& k, double s, double t, double scale);

/// A whole tube (no cuts) as a coarse closed triangle mesh, for inside tests.
struct TubeMesh {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
};
TubeMesh coarseTube(const ChainSurface& s, int samples);
/// Whether q lies inside a closed mesh (ray parity).
bool inside(const TubeMesh& mesh, const Eigen::Vector3d& q);

}  // namespace human::joined
