// Checks of the body's surface as a mesh checker sees it (docs/surface-checks.md): how many
// pieces, open or non-manifold edges, triangles crossing each other, enclosed volume, and how
// well the surface keeps to the control points and its tangent planes across patch seams.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "human/basis.h"
#include "human/body.h"
#include "human/mesh.h"

namespace human {

/// One connected piece of the mesh (triangles joined through shared vertex indices).
struct SurfaceComponent {
  int64_t triangles = 0;
  int64_t boundaryEdges = 0;
  int chain = -1;     ///< chain of its first vertex, -1 when the mesh carries no chain ids
  double volume = 0;  ///< divergence theorem about its centroid; meaningful when closed
  bool closed() const { return boundaryEdges == 0; }
};

/// Where a measure is worst or what it found, per segment of the body.
struct SegmentSurfaceDetail {
  int64_t boundaryEdges = 0;        ///< edges of this segment's triangles used once
  int64_t nonManifoldEdges = 0;     ///< edges used by more than two triangles
  int64_t selfIntersections = 0;    ///< crossing pairs with a triangle of this segment
  double seamNormalJumpDeg = 0;     ///< the worst seam on the patches of this segment's bands
  double controlPointDistance = 0;  ///< the farthest of this segment's ring points
};

/// Two triangles that cross, with the segment of each (mesh_export's triangleSegments).
struct IntersectingPair {
  int32_t a = 0, b = 0;
  int segmentA = -1, segmentB = -1;
};

/// The measures of issue-level interest under the names of `human info --json`, and details.
struct SurfaceReport {
  int components = 0;
  int64_t boundaryEdges = 0;
  int64_t nonManifoldEdges = 0;
  int64_t selfIntersections = 0;    ///< crossing (or touching) pairs, adjacent contact excluded
  double seamNormalJumpDeg = 0;     ///< largest normal angle across a patch boundary, degrees
  double controlPointDistance = 0;  ///< largest distance of a ring point to the mesh, metres
  double volume = 0;                ///< sum of the components' volumes, cubic metres

  int64_t degenerateTriangles = 0;        ///< triangles without a plane, left out of the pair test
  int64_t intersectionsWithinChains = 0;  ///< pairs whose two triangles lie in one chain
  std::vector<SurfaceComponent> componentList;
  std::vector<SegmentSurfaceDetail> segments;  ///< per body segment (empty for a bare mesh)
  std::vector<IntersectingPair> pairs;         ///< the first SurfaceCheckOptions::pairsKept
  struct Place {
    int segment = -1, ring = -1, point = -1;  ///< point: around the ring; -1 when unknown
    double u = 0, v = 0;                      ///< chain parameters of a seam sample
  } worstControlPoint, worstSeam;
};

struct SurfaceCheckOptions {
  int seamSamples = 9;     ///< samples along each patch edge for the seam measure
  size_t pairsKept = 100;  ///< crossing pairs listed in the report
};

/// The measures that need only the mesh: components, boundary and non-manifold edges, crossing
/// triangle pairs (exact test, bounding-volume tree) and volume; per segment when the mesh has
/// segment ids and `segmentCount` > 0.
SurfaceReport checkMesh(const Mesh& mesh, int segmentCount = 0,
                        const SurfaceCheckOptions& options = {});

/// All measures of the surface of `body`, whose tessellation (in its present posture) `mesh`
/// is: checkMesh plus the seam and control-point measures.
SurfaceReport checkSurface(const Body& body, const Mesh& mesh,
                           const SurfaceCheckOptions& options = {});

/// The crossing pairs of a mesh, i < j, in increasing order of i then j.
std::vector<std::pair<int32_t, int32_t>> selfIntersectingPairs(const Mesh& mesh);

/// The angle in degrees between the normals du x dv of two samples of a surface (for a seam:
/// the same point evaluated on its two sides), from atan2 of their cross and dot products.
double normalAngleDeg(const PatchSample& a, const PatchSample& b);

/// The largest angle in degrees between the analytic normals of the two patches on either side
/// of any patch boundary of the body's cardinal tubes, sampled `samples` times along each
/// boundary; worst per segment into `perSegment` (sized body.size()) when given.
double seamNormalJumpDeg(const Body& body, int samples, std::vector<double>* perSegment = nullptr,
                         SurfaceReport::Place* worst = nullptr);

/// The largest distance from any ring point of the body to the nearest point of the mesh
/// (on a triangle); worst per segment into `perSegment` when given.
double controlPointDistance(const Body& body, const Mesh& mesh,
                            std::vector<double>* perSegment = nullptr,
                            SurfaceReport::Place* worst = nullptr);

/// The report as a JSON object with the seven keys first, then "components_detail" and
/// "segments" (by name, only segments with something to report).
std::string surfaceReportJson(const SurfaceReport& report, const Body& body);

}  // namespace human
