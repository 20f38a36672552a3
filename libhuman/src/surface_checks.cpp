#include "human/surface_checks.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "human/basis.h"
#include "human/compare.h"
#include "human/format.h"
#include "human/json.h"
#include "human/mesh_export.h"
#include "human/tessellate.h"
#include "human/triangle_intersection.h"
#include "human/triangle_tree.h"

namespace human {

namespace {

struct UnionFind {
  std::vector<int32_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int32_t find(int32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(int32_t a, int32_t b) { parent[find(a)] = find(b); }
};

// Component index per triangle, components numbered in the order of their first triangle.
std::vector<int> triangleComponents(const Mesh& mesh, int* count) {
  UnionFind uf(mesh.positions.size());
  for (const auto& t : mesh.triangles) {
    uf.join(t[0], t[1]);
    uf.join(t[1], t[2]);
  }
  std::vector<int> index(mesh.positions.size(), -1), out(mesh.triangles.size());
  *count = 0;
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    int& c = index[uf.find(mesh.triangles[i][0])];
    if (c < 0) c = (*count)++;
    out[i] = c;
  }
  return out;
}

void countEdges(const Mesh& mesh, const std::vector<int>& component,
                const std::vector<int>& triangleSegment, SurfaceReport& r) {
  // (edge key, triangle): sorting brings each edge's uses together.
  std::vector<std::pair<uint64_t, int32_t>> uses;
  uses.reserve(mesh.triangles.size() * 3);
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[k], b = t[(k + 1) % 3];
      uses.emplace_back((uint64_t{std::min(a, b)} << 32) | std::max(a, b), int32_t(i));
    }
  }
  std::sort(uses.begin(), uses.end());
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].first == uses[i].first) ++j;
    const int32_t tri = uses[i].second;
    const bool segmentKnown = !r.segments.empty() && triangleSegment[tri] >= 0 &&
                              triangleSegment[tri] < static_cast<int>(r.segments.size());
    if (j - i == 1) {
      ++r.boundaryEdges;
      ++r.componentList[component[tri]].boundaryEdges;
      if (segmentKnown) ++r.segments[triangleSegment[tri]].boundaryEdges;
    } else if (j - i > 2) {
      ++r.nonManifoldEdges;
      if (segmentKnown) ++r.segments[triangleSegment[tri]].nonManifoldEdges;
    }
    i = j;
  }
}

void componentVolumes(const Mesh& mesh, const std::vector<int>& component, SurfaceReport& r) {
  // About each component's centroid: the sum does not depend on the origin for a closed
  // surface, and a near origin keeps the products small.
  std::vector<Eigen::Vector3d> centre(r.componentList.size(), Eigen::Vector3d::Zero());
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    centre[component[i]] += mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]];
  }
  for (size_t c = 0; c < centre.size(); ++c) {
    centre[c] /= 3.0 * static_cast<double>(r.componentList[c].triangles);
  }
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const Eigen::Vector3d& o = centre[component[i]];
    const Eigen::Vector3d a = mesh.positions[t[0]] - o, b = mesh.positions[t[1]] - o,
                          c = mesh.positions[t[2]] - o;
    r.componentList[component[i]].volume += a.dot(b.cross(c)) / 6;
  }
  r.volume = 0;
  for (const SurfaceComponent& c : r.componentList) r.volume += c.volume;
}

std::vector<char> degenerateTriangles(const Mesh& mesh) {
  std::vector<char> out(mesh.triangles.size(), 0);
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    out[i] = triangleDegenerate(mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]);
  }
  return out;
}

// The crossing pairs among the triangles not in `skip`. The callers pass the degenerate
// triangles (collinear corners): they have no plane for the exact test, and checkMesh counts them
// apart, in `degenerateTriangles`, so none goes unreported.
std::vector<std::pair<int32_t, int32_t>> crossingPairs(const Mesh& mesh,
                                                       const std::vector<char>& skip) {
  std::vector<std::pair<int32_t, int32_t>> out;
  const TriangleTree tree(mesh.positions, mesh.triangles);
  tree.overlappingPairs(skip, [&](int32_t i, int32_t j) {
    if (meshTrianglesIntersect(mesh.positions.data(), mesh.triangles[i].data(),
                               mesh.triangles[j].data())) {
      out.emplace_back(i, j);
    }
  });
  std::sort(out.begin(), out.end());
  return out;
}

// A sample where du x dv vanishes (a pole) has no normal of its own.
bool hasNormal(const PatchSample& s) {
  return s.du.cross(s.dv).norm() > 1e-9 * s.du.norm() * s.dv.norm() && s.du.norm() > 0 &&
         s.dv.norm() > 0;
}

}  // namespace

double normalAngleDeg(const PatchSample& a, const PatchSample& b) {
  const Eigen::Vector3d na = a.du.cross(a.dv), nb = b.du.cross(b.dv);
  return std::atan2(na.cross(nb).norm(), na.dot(nb)) * 180 / M_PI;
}

std::vector<std::pair<int32_t, int32_t>> selfIntersectingPairs(const Mesh& mesh) {
  return crossingPairs(mesh, degenerateTriangles(mesh));
}

SurfaceReport checkMesh(const Mesh& mesh, int segmentCount, const SurfaceCheckOptions& options) {
  SurfaceReport r;
  const bool withSegments = segmentCount > 0 && mesh.segment.size() == mesh.positions.size();
  if (withSegments) r.segments.resize(segmentCount);
  std::vector<int> triSegment(mesh.triangles.size(), -1);
  if (withSegments) triSegment = triangleSegments(mesh);
  const std::vector<int> component = triangleComponents(mesh, &r.components);
  r.componentList.resize(r.components);
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    SurfaceComponent& c = r.componentList[component[i]];
    if (c.triangles++ == 0 && mesh.chainOfVertex.size() == mesh.positions.size()) {
      c.chain = mesh.chainOfVertex[mesh.triangles[i][0]];
    }
  }
  countEdges(mesh, component, triSegment, r);
  componentVolumes(mesh, component, r);

  const std::vector<char> degenerate = degenerateTriangles(mesh);
  r.degenerateTriangles = std::count(degenerate.begin(), degenerate.end(), 1);
  const auto pairs = crossingPairs(mesh, degenerate);
  r.selfIntersections = static_cast<int64_t>(pairs.size());
  const bool chains = mesh.chainOfVertex.size() == mesh.positions.size();
  for (const auto& [a, b] : pairs) {
    if (chains &&
        mesh.chainOfVertex[mesh.triangles[a][0]] == mesh.chainOfVertex[mesh.triangles[b][0]]) {
      ++r.intersectionsWithinChains;
    }
    const int sa = triSegment[a], sb = triSegment[b];
    if (withSegments) {
      if (sa >= 0 && sa < segmentCount) ++r.segments[sa].selfIntersections;
      if (sb != sa && sb >= 0 && sb < segmentCount) ++r.segments[sb].selfIntersections;
    }
    if (r.pairs.size() < options.pairsKept) r.pairs.push_back({a, b, sa, sb});
  }
  return r;
}

double seamNormalJumpDeg(const Body& body, int samples, std::vector<double>* perSegment,
                         SurfaceReport::Place* worst) {
  const std::vector<Eigen::Isometry3d> world = body.worldTransforms();
  if (perSegment) perSegment->assign(body.size(), 0.0);
  double largest = 0;
  const auto note = [&](double angle, int segment, int ring, int point, double u, double v) {
    if (perSegment) (*perSegment)[segment] = std::max((*perSegment)[segment], angle);
    if (angle > largest) {
      largest = angle;
      if (worst) *worst = {segment, ring, point, u, v};
    }
  };
  samples = std::max(samples, 2);
  for (const Chain& chain : body.chains()) {
    const ChainTable t = chainTable(body, chain, world);
    const int m = t.rings, n = t.points;
    for (int i = 0; i + 1 < m; ++i) {
      for (int j = 0; j < n; ++j) {
        const PatchControl p = extractPatch(t, i, j);
        const PatchControl across = extractPatch(t, i, (j + 1) % n);
        const bool hasNext = i + 2 < m;
        const PatchControl next = hasNext ? extractPatch(t, i + 1, j) : p;
        for (int s = 0; s < samples; ++s) {
          const double w = static_cast<double>(s) / (samples - 1);
          // Across the meridian v = j + 1, between patches (i, j) and (i, j + 1).
          const PatchSample a = evaluatePatch(p, w, 1, body.tension);
          const PatchSample b = evaluatePatch(across, w, 0, body.tension);
          if (hasNormal(a) && hasNormal(b)) {
            note(normalAngleDeg(a, b), t.segmentOfRing[i + 1], i, (j + 1) % n, i + w, j + 1);
          }
          if (!hasNext) continue;
          // Across ring i + 1, between patches (i, j) and (i + 1, j).
          const PatchSample c = evaluatePatch(p, 1, w, body.tension);
          const PatchSample d = evaluatePatch(next, 0, w, body.tension);
          if (hasNormal(c) && hasNormal(d)) {
            note(normalAngleDeg(c, d), t.segmentOfRing[i + 2], i + 1, j, i + 1, j + w);
          }
        }
      }
    }
  }
  return largest;
}

double controlPointDistance(const Body& body, const Mesh& mesh, std::vector<double>* perSegment,
                            SurfaceReport::Place* worst) {
  const TriangleDistance surface(mesh);
  const std::vector<Eigen::Isometry3d> world = body.worldTransforms();
  if (perSegment) perSegment->assign(body.size(), 0.0);
  double largest = 0;
  for (int s = 0; s < body.size(); ++s) {
    const Segment& seg = body.segment(s);
    for (size_t r = 0; r < seg.rings.size(); ++r) {
      const Eigen::Affine3d x = world[s] * seg.rings[r].transform();
      for (size_t j = 0; j < seg.rings[r].points.size(); ++j) {
        const Eigen::Vector2d& q = seg.rings[r].points[j];
        const double d = surface.distance(x * Eigen::Vector3d(q.x(), q.y(), 0));
        if (perSegment) (*perSegment)[s] = std::max((*perSegment)[s], d);
        if (d > largest) {
          largest = d;
          if (worst) *worst = {s, static_cast<int>(r), static_cast<int>(j), 0, 0};
        }
      }
    }
  }
  return largest;
}

SurfaceReport checkSurface(const Body& body, const Mesh& mesh, const SurfaceCheckOptions& options) {
  SurfaceReport r = checkMesh(mesh, body.size(), options);
  if (r.segments.empty()) r.segments.resize(body.size());
  std::vector<double> seam, distance;
  r.seamNormalJumpDeg = seamNormalJumpDeg(body, options.seamSamples, &seam, &r.worstSeam);
  r.controlPointDistance = controlPointDistance(body, mesh, &distance, &r.worstControlPoint);
  for (int s = 0; s < body.size(); ++s) {
    r.segments[s].seamNormalJumpDeg = seam[s];
    r.segments[s].controlPointDistance = distance[s];
  }
  return r;
}

std::string surfaceReportJson(const SurfaceReport& r, const Body& body) {
  std::string out =
      "{\"components\": " + std::to_string(r.components) +
      ", \"boundaryEdges\": " + std::to_string(r.boundaryEdges) +
      ", \"nonManifoldEdges\": " + std::to_string(r.nonManifoldEdges) +
      ", \"selfIntersections\": " + std::to_string(r.selfIntersections) +
      ", \"seamNormalJumpDeg\": " + formatNumber(r.seamNormalJumpDeg) +
      ", \"controlPointDistance\": " + formatNumber(r.controlPointDistance) +
      ", \"volume\": " + formatNumber(r.volume) +
      ", \"intersectionsWithinChains\": " + std::to_string(r.intersectionsWithinChains) +
      ", \"components_detail\": [";
  for (size_t c = 0; c < r.componentList.size(); ++c) {
    const SurfaceComponent& k = r.componentList[c];
    out += std::string(c ? ", " : "") + "{\"triangles\": " + std::to_string(k.triangles) +
           ", \"boundaryEdges\": " + std::to_string(k.boundaryEdges) +
           ", \"chain\": " + std::to_string(k.chain) + ", \"volume\": " + formatNumber(k.volume) +
           "}";
  }
  out += "], \"segments\": {";
  bool first = true;
  for (size_t s = 0; s < r.segments.size() && s < static_cast<size_t>(body.size()); ++s) {
    const SegmentSurfaceDetail& d = r.segments[s];
    if (d.boundaryEdges == 0 && d.nonManifoldEdges == 0 && d.selfIntersections == 0 &&
        d.seamNormalJumpDeg == 0 && d.controlPointDistance == 0) {
      continue;
    }
    out += std::string(first ? "" : ", ") + json::quote(body.segment(int(s)).name) +
           ": {\"boundaryEdges\": " + std::to_string(d.boundaryEdges) +
           ", \"nonManifoldEdges\": " + std::to_string(d.nonManifoldEdges) +
           ", \"selfIntersections\": " + std::to_string(d.selfIntersections) +
           ", \"seamNormalJumpDeg\": " + formatNumber(d.seamNormalJumpDeg) +
           ", \"controlPointDistance\": " + formatNumber(d.controlPointDistance) + "}";
    first = false;
  }
  return out + "}}";
}

}  // namespace human
