// Measures that compare surfaces of one body made in the same layout with different smoothing
// (human compare): distances of the control points and between the surfaces, per segment areas
// and volumes.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "human/body.h"
#include "human/mesh.h"

namespace human {

/// Nearest-point queries on the triangles of one chain of a mesh (a bounding-box tree).
class TriangleDistance {
 public:
  /// The triangles whose first vertex belongs to `chain`; -1 takes every triangle.
  TriangleDistance(const Mesh& mesh, int chain = -1);
  ~TriangleDistance();
  TriangleDistance(TriangleDistance&&) noexcept;
  TriangleDistance& operator=(TriangleDistance&&) noexcept;
  /// Distance from p to the nearest point of the triangles (infinity when there are none).
  double distance(const Eigen::Vector3d& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The largest and the root-mean-square of a set of distances, and how many there were.
struct Distances {
  double max = 0, rms = 0;
  int64_t count = 0;
};

/// Area and enclosed volume of each segment's part of a closed mesh (triangles go to the segment
/// of their first vertex). A part's cuts are closed by flat fans to each cut loop's centroid, so
/// that the parts' volumes add up to their chain's. Indexed by segment; zeros for no triangles.
struct SegmentMeasure {
  double area = 0, volume = 0;
};
std::vector<SegmentMeasure> segmentMeasures(const Mesh& mesh, int segments);

/// One surface of a body against a reference surface of the same body in the same layout
/// (the same chains and segment ids per vertex; the positions differ).
struct SurfaceComparison {
  /// Control points to this surface: each point to the nearest point of its own chain.
  std::vector<Distances> controlPoints;  ///< per segment
  Distances controlPointsAll;
  /// Between the two surfaces, both ways: every vertex of each to the nearest point of the
  /// other's same chain; the RMS is weighted by the area around each vertex.
  std::vector<Distances> toReference;  ///< per segment, by the vertices' segment ids
  Distances toReferenceAll;
  std::vector<SegmentMeasure> measures;  ///< per segment
  double area = 0, volume = 0;           ///< whole figure (volume summed over the chains)
};

/// Compares `surface` with `reference`, both made from `body`.
SurfaceComparison compareSurfaces(const Body& body, const Mesh& surface, const Mesh& reference);

}  // namespace human
