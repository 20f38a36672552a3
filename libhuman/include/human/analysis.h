// Measures for judging a joint's shape (thesis 6.2): folding of the rings, self-intersection of
// the surface, and volume.
#pragma once

#include <cstdint>
#include <vector>

#include "human/body.h"
#include "human/mesh.h"

namespace human {

/// The gap between two consecutive rings' control polygons: their smallest distance, or, when
/// the later ring crosses the earlier one (the tube folds back, thesis figure 6-4 top), minus
/// how far it reaches through.
struct RingGap {
  int ring = -1;  ///< index in the chain of the earlier ring
  double gap = 0;
  bool crossing = false;
};

/// The smallest gap over consecutive rings `first`..`last` (chain ring indices) of a chain.
RingGap smallestRingGap(const Body& body, const Chain& chain, int first, int last);

/// Pairs of triangles of one chain (Mesh::chainOfVertex) that cut through each other, not
/// counting triangles that share a vertex. Counts at most `limit` pairs.
/// When `pairs` is given it receives the triangle indices of each pair.
int64_t selfIntersections(const Mesh& mesh, int chain, int64_t limit = 1000000,
                          std::vector<std::pair<int, int>>* pairs = nullptr);

/// Signed volume enclosed by the triangles of one chain (positive for an outward closed mesh).
double chainVolume(const Mesh& mesh, int chain);

}  // namespace human
