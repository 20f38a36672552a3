#include "human/compare.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

namespace human {
namespace {

using Eigen::Vector3d;

double segmentDistance2(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

// Squared distance from p to triangle abc, by the Voronoi regions of its corners and edges
// (Ericson, Real-Time Collision Detection, 5.1.5).
double triangleDistance2(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                         const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a;
  if (ab.cross(ac).squaredNorm() <= 1e-30 * (ab.squaredNorm() + ac.squaredNorm() + 1e-300)) {
    return std::min(
        {segmentDistance2(p, a, b), segmentDistance2(p, b, c), segmentDistance2(p, c, a)});
  }
  const Vector3d ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.squaredNorm();
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.squaredNorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (a + d1 / (d1 - d3) * ab - p).squaredNorm();
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.squaredNorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (a + d2 / (d2 - d6) * ac - p).squaredNorm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    return (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b) - p).squaredNorm();
  }
  const double denom = 1 / (va + vb + vc);
  return (a + ab * (vb * denom) + ac * (vc * denom) - p).squaredNorm();
}

struct Accumulator {
  double max = 0, sum = 0, weight = 0;
  int64_t count = 0;
  void add(double d, double w = 1) {
    max = std::max(max, d);
    sum += w * d * d;
    weight += w;
    ++count;
  }
  Distances result() const { return {max, weight > 0 ? std::sqrt(sum / weight) : 0.0, count}; }
};

// A third of the area of the triangles around each vertex.
std::vector<double> vertexAreas(const Mesh& m) {
  std::vector<double> a(m.positions.size(), 0);
  for (const auto& t : m.triangles) {
    const double area = (m.positions[t[1]] - m.positions[t[0]])
                            .cross(m.positions[t[2]] - m.positions[t[0]])
                            .norm() /
                        6;
    for (int k : t) a[k] += area;
  }
  return a;
}

}  // namespace

struct TriangleDistance::Impl {
  struct Node {
    Vector3d lo, hi;
    int left = -1, right = -1;  // children, or -1 for a leaf
    int begin = 0, end = 0;     // the leaf's triangles in `order`
  };
  std::vector<Vector3d> a, b, c;  // triangle corners, in tree order
  std::vector<Node> nodes;

  int build(std::vector<int>& order, std::vector<Vector3d>& centre, int begin, int end,
            const Mesh& m, const std::vector<int>& tris) {
    Node node;
    node.lo = Vector3d::Constant(std::numeric_limits<double>::infinity());
    node.hi = -node.lo;
    for (int i = begin; i < end; ++i) {
      for (int k : m.triangles[tris[order[i]]]) {
        node.lo = node.lo.cwiseMin(m.positions[k]);
        node.hi = node.hi.cwiseMax(m.positions[k]);
      }
    }
    node.begin = begin;
    node.end = end;
    const int index = static_cast<int>(nodes.size());
    nodes.push_back(node);
    if (end - begin > 4) {
      int axis = 0;
      (node.hi - node.lo).maxCoeff(&axis);
      const int mid = (begin + end) / 2;
      std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                       [&](int x, int y) { return centre[x][axis] < centre[y][axis]; });
      const int left = build(order, centre, begin, mid, m, tris);
      const int right = build(order, centre, mid, end, m, tris);
      nodes[index].left = left;
      nodes[index].right = right;
    }
    return index;
  }

  static double boxDistance2(const Node& n, const Vector3d& p) {
    const Vector3d d = (n.lo - p).cwiseMax(p - n.hi).cwiseMax(0.0);
    return d.squaredNorm();
  }
};

TriangleDistance::TriangleDistance(const Mesh& mesh, int chain) : impl_(std::make_unique<Impl>()) {
  std::vector<int> tris;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (chain < 0 || mesh.chainOfVertex[mesh.triangles[t][0]] == chain) {
      tris.push_back(static_cast<int>(t));
    }
  }
  if (tris.empty()) return;
  std::vector<int> order(tris.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<Vector3d> centre(tris.size());
  for (size_t i = 0; i < tris.size(); ++i) {
    const auto& t = mesh.triangles[tris[i]];
    centre[i] = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3;
  }
  impl_->build(order, centre, 0, static_cast<int>(order.size()), mesh, tris);
  for (int i : order) {
    const auto& t = mesh.triangles[tris[i]];
    impl_->a.push_back(mesh.positions[t[0]]);
    impl_->b.push_back(mesh.positions[t[1]]);
    impl_->c.push_back(mesh.positions[t[2]]);
  }
}

TriangleDistance::~TriangleDistance() = default;
TriangleDistance::TriangleDistance(TriangleDistance&&) noexcept = default;
TriangleDistance& TriangleDistance::operator=(TriangleDistance&&) noexcept = default;

double TriangleDistance::distance(const Vector3d& p) const {
  const Impl& d = *impl_;
  if (d.nodes.empty()) return std::numeric_limits<double>::infinity();
  double best = std::numeric_limits<double>::infinity();
  int stack[256];  // twice the depth of a median-split tree of any mesh that fits in memory
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Impl::Node& n = d.nodes[stack[--top]];
    if (Impl::boxDistance2(n, p) >= best) continue;
    if (n.left < 0) {
      for (int i = n.begin; i < n.end; ++i) {
        best = std::min(best, triangleDistance2(p, d.a[i], d.b[i], d.c[i]));
      }
      continue;
    }
    // Visit the nearer child first (pushed last), so that `best` shrinks early.
    const double dl = Impl::boxDistance2(d.nodes[n.left], p);
    const double dr = Impl::boxDistance2(d.nodes[n.right], p);
    stack[top++] = dl < dr ? n.right : n.left;
    stack[top++] = dl < dr ? n.left : n.right;
  }
  return std::sqrt(best);
}

std::vector<SegmentMeasure> segmentMeasures(const Mesh& mesh, int segments) {
  std::vector<SegmentMeasure> out(segments);
  // Directed edges of each segment's part; an edge without its reverse in the part is a cut.
  std::vector<std::tuple<int, int, int, int, int>> edges;  // segment, lo, hi, from, to
  for (const auto& t : mesh.triangles) {
    const int s = mesh.segment[t[0]];
    const Vector3d &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
    out[s].area += 0.5 * (b - a).cross(c - a).norm();
    out[s].volume += a.dot(b.cross(c)) / 6;
    for (int k = 0; k < 3; ++k) {
      const int u = t[k], v = t[(k + 1) % 3];
      edges.emplace_back(s, std::min(u, v), std::max(u, v), u, v);
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::tuple<int, int, int>> cuts;  // segment, from, to
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && std::get<0>(edges[j]) == std::get<0>(edges[i]) &&
           std::get<1>(edges[j]) == std::get<1>(edges[i]) &&
           std::get<2>(edges[j]) == std::get<2>(edges[i])) {
      ++j;
    }
    if (j - i == 1) {
      cuts.emplace_back(std::get<0>(edges[i]), std::get<3>(edges[i]), std::get<4>(edges[i]));
    }
    i = j;
  }
  // Loops of cut edges (union-find over their vertices), each closed by a fan to its centroid.
  std::vector<int> parent(mesh.positions.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& [s, u, v] : cuts) parent[root(u)] = root(v);
  std::vector<Vector3d> sum(mesh.positions.size(), Vector3d::Zero());
  std::vector<int> count(mesh.positions.size(), 0);
  for (const auto& [s, u, v] : cuts) {
    (void)s;
    (void)v;
    sum[root(u)] += mesh.positions[u];  // each loop vertex starts exactly one cut edge
    ++count[root(u)];
  }
  for (const auto& [s, u, v] : cuts) {
    const int r = root(u);
    const Vector3d centroid = sum[r] / count[r];
    out[s].volume += mesh.positions[v].dot(mesh.positions[u].cross(centroid)) / 6;
  }
  return out;
}

SurfaceComparison compareSurfaces(const Body& body, const Mesh& surface, const Mesh& reference) {
  const std::vector<Chain> chains = body.chains();
  const int segments = body.size();
  std::vector<int> chainOfSegment(segments, -1);
  for (size_t c = 0; c < chains.size(); ++c) {
    for (int s : chains[c].segments) chainOfSegment[s] = static_cast<int>(c);
  }
  std::vector<TriangleDistance> onSurface, onReference;
  for (size_t c = 0; c < chains.size(); ++c) {
    onSurface.emplace_back(surface, static_cast<int>(c));
    onReference.emplace_back(reference, static_cast<int>(c));
  }

  SurfaceComparison out;
  std::vector<Accumulator> points(segments), between(segments);
  Accumulator pointsAll, betweenAll;
  const auto world = body.worldTransforms();
  for (int s = 0; s < segments; ++s) {
    if (chainOfSegment[s] < 0) continue;
    for (const Ring& r : body.segment(s).rings) {
      for (int j = 0; j < static_cast<int>(r.points.size()); ++j) {
        const double d = onSurface[chainOfSegment[s]].distance(world[s] * r.point(j));
        points[s].add(d);
        pointsAll.add(d);
      }
    }
  }
  auto oneWay = [&](const Mesh& from, const std::vector<TriangleDistance>& to) {
    const std::vector<double> area = vertexAreas(from);
    for (size_t v = 0; v < from.positions.size(); ++v) {
      const double d = to[from.chainOfVertex[v]].distance(from.positions[v]);
      between[from.segment[v]].add(d, area[v]);
      betweenAll.add(d, area[v]);
    }
  };
  oneWay(surface, onReference);
  oneWay(reference, onSurface);
  for (int s = 0; s < segments; ++s) {
    out.controlPoints.push_back(points[s].result());
    out.toReference.push_back(between[s].result());
  }
  out.controlPointsAll = pointsAll.result();
  out.toReferenceAll = betweenAll.result();
  out.measures = segmentMeasures(surface, segments);
  const MeshMeasures m = measure(surface);
  out.area = m.area;
  out.volume = m.volume;
  return out;
}

}  // namespace human
