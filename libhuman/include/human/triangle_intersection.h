// Exact orientation predicates and the triangle-triangle intersection test built on them.
#pragma once

#include <Eigen/Core>

namespace human {

/// Sign (-1, 0, +1) of (b - a) x (c - a) . (d - a), exact for any doubles: a floating-point
/// filter, then expansion arithmetic (Shewchuk) when the filter cannot decide.
int orient3dSign(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                 const Eigen::Vector3d& d);
/// Sign of (b - a) x (c - a) in the plane of the two axes other than `drop` (0, 1 or 2), exact.
int orient2dSign(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                 int drop);

/// True when the triangle's three points are collinear (exactly): it has no plane.
bool triangleDegenerate(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c);

/// Whether the closed segment pq meets the closed, non-degenerate triangle abc (exact).
bool segmentMeetsTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                          const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& c);

/// Whether two closed, non-degenerate triangles share a point (touching counts), exact.
bool trianglesIntersect(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                        const Eigen::Vector3d& a2, const Eigen::Vector3d& b0,
                        const Eigen::Vector3d& b1, const Eigen::Vector3d& b2);

/// The test for two triangles of one mesh, given by vertex indices into `positions`. Sharing a
/// vertex index is allowed contact: such a pair counts only when the triangles share another
/// point too. Sharing an edge counts only when the two fold onto each other (coplanar, third
/// vertices on the same side of the edge). Three shared indices (a duplicated face) count.
bool meshTrianglesIntersect(const Eigen::Vector3d* positions, const int* ta, const int* tb);

}  // namespace human
