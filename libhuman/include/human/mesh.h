// A triangle mesh made from the body's surface, and measures on it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace human {

/// Triangles with analytic normals, a segment id and chain parameters (u, v) per vertex.
/// u runs along the chain's rings (ring index plus fraction), v around them (point index plus
/// fraction). Triangles are counter-clockwise seen from outside.
struct Mesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;
  std::vector<Eigen::Vector2d> uv;
  std::vector<int> segment;  ///< per vertex
  std::vector<std::array<int32_t, 3>> triangles;
  std::vector<int> chainOfVertex;  ///< per vertex: which chain it belongs to
};

/// Measures of a closed mesh.
struct MeshMeasures {
  Eigen::Vector3d boundsMin, boundsMax;
  double area = 0;
  double volume = 0;          ///< signed, by the divergence theorem; positive when outward
  int64_t boundaryEdges = 0;  ///< edges used by one triangle only
  int64_t nonManifoldEdges = 0;
};

MeshMeasures measure(const Mesh& mesh);

}  // namespace human
