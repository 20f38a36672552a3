// A bounding-volume tree (axis-aligned boxes) over a mesh's triangles, for finding the pairs of
// triangles that may touch (nearest-point queries are compare.h's TriangleDistance).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace human {

/// Boxes split at the median of the longest axis, a few triangles a leaf. Holds the boxes
/// only: built again when the mesh moves.
class TriangleTree {
 public:
  TriangleTree(const std::vector<Eigen::Vector3d>& positions,
               const std::vector<std::array<int32_t, 3>>& triangles);

  /// Calls `visit(i, j)`, i < j, once for every pair of triangles whose boxes touch (closed
  /// boxes: a shared corner counts). Triangles listed in `skip` (non-zero) take no part.
  void overlappingPairs(const std::vector<char>& skip,
                        const std::function<void(int32_t, int32_t)>& visit) const;

 private:
  struct Node {
    Eigen::Vector3d lo, hi;
    int32_t left = -1, right = -1;  // children, or -1 for a leaf
    int32_t begin = 0, end = 0;     // leaf: range in order_
  };
  std::vector<Node> nodes_;
  std::vector<int32_t> order_;
  std::vector<Eigen::Vector3d> lo_, hi_;  // per triangle

  int32_t build(int32_t begin, int32_t end, std::vector<Eigen::Vector3d>& centre);
};

}  // namespace human
