#include "human/mesh.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace human {

MeshMeasures measure(const Mesh& mesh) {
  MeshMeasures m;
  m.boundsMin = Eigen::Vector3d::Constant(0);
  m.boundsMax = Eigen::Vector3d::Constant(0);
  if (!mesh.positions.empty()) {
    m.boundsMin = m.boundsMax = mesh.positions[0];
    for (const auto& p : mesh.positions) {
      m.boundsMin = m.boundsMin.cwiseMin(p);
      m.boundsMax = m.boundsMax.cwiseMax(p);
    }
  }
  std::vector<uint64_t> edges;
  edges.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.positions[t[0]], &b = mesh.positions[t[1]],
                          &c = mesh.positions[t[2]];
    m.area += 0.5 * (b - a).cross(c - a).norm();
    m.volume += a.dot(b.cross(c)) / 6;
    for (int k = 0; k < 3; ++k) {
      const uint32_t u = t[k], v = t[(k + 1) % 3];
      edges.push_back((uint64_t{std::min(u, v)} << 32) | std::max(u, v));
    }
  }
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) ++m.boundaryEdges;
    if (j - i > 2) ++m.nonManifoldEdges;
    i = j;
  }
  return m;
}

}  // namespace human
