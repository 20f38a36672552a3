#include "human/analysis.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace human {

namespace {

using Eigen::Vector3d;

double segmentDistance(const Vector3d& p0, const Vector3d& p1, const Vector3d& q0,
                       const Vector3d& q1) {
  // Closest points of two segments (Ericson, Real-Time Collision Detection 5.1.9).
  const Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 1e-300 && e <= 1e-300) return r.norm();
  if (a <= 1e-300) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-300) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p0 + d1 * s - (q0 + d2 * t)).norm();
}

// Whether point p, in the plane of polygon `poly` (normal n), lies inside it (crossing rule).
bool insidePolygon(const std::vector<Vector3d>& poly, const Vector3d& n, const Vector3d& p) {
  // Project on the plane's two largest coordinates.
  int drop = 0;
  n.cwiseAbs().maxCoeff(&drop);
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const double yi = poly[i][v], yj = poly[j][v];
    if ((yi > p[v]) != (yj > p[v])) {
      const double x = poly[j][u] + (p[v] - yj) / (yi - yj) * (poly[i][u] - poly[j][u]);
      if (p[u] < x) inside = !inside;
    }
  }
  return inside;
}

}  // namespace

RingGap smallestRingGap(const Body& body, const Chain& chain, int first, int last) {
  const auto world = body.worldTransforms();
  auto ringPoints = [&](int i, Vector3d* normal) {
    const auto& ref = chain.rings.at(i);
    const Ring& r = body.segment(ref.segment).rings[ref.ring];
    const Eigen::Affine3d x = world[ref.segment] * r.transform();
    std::vector<Vector3d> pts;
    for (const auto& p : r.points) pts.push_back(x * Vector3d(p.x(), p.y(), 0));
    *normal = (world[ref.segment].linear() *
               Eigen::AngleAxisd(r.tilt, Vector3d::UnitX()).toRotationMatrix() * Vector3d::UnitZ())
                  .normalized();
    return pts;
  };
  RingGap best;
  best.gap = INFINITY;
  for (int i = first; i < last; ++i) {
    Vector3d na, nb;
    const std::vector<Vector3d> a = ringPoints(i, &na), b = ringPoints(i + 1, &nb);
    // A pole has no polygon to cross; its distance is still measured.
    double dist = INFINITY;
    for (size_t p = 0; p < a.size(); ++p) {
      for (size_t q = 0; q < b.size(); ++q) {
        dist = std::min(dist,
                        segmentDistance(a[p], a[(p + 1) % a.size()], b[q], b[(q + 1) % b.size()]));
      }
    }
    // Crossing: an edge of one polygon passes through the inside of the other.
    double reach = 0;
    bool crossing = false;
    auto through = [&](const std::vector<Vector3d>& plane, const Vector3d& n,
                       const std::vector<Vector3d>& other, double sign) {
      const Vector3d c = plane[0];
      for (size_t q = 0; q < other.size(); ++q) {
        const Vector3d &e0 = other[q], &e1 = other[(q + 1) % other.size()];
        const double s0 = (e0 - c).dot(n), s1 = (e1 - c).dot(n);
        if ((s0 > 0) == (s1 > 0) || s0 == s1) continue;
        const Vector3d hit = e0 + (e1 - e0) * (s0 / (s0 - s1));
        if (!insidePolygon(plane, n, hit)) continue;
        crossing = true;
        // How far the crossing ring reaches to the wrong side of the other.
        reach = std::max(reach, std::max(-sign * s0, -sign * s1));
      }
    };
    const bool poleA = dist >= 0 && (a.front() - a.back()).norm() == 0 &&
                       (a.front() - a[a.size() / 2]).norm() == 0;
    const bool poleB =
        (b.front() - b.back()).norm() == 0 && (b.front() - b[b.size() / 2]).norm() == 0;
    if (!poleA) through(a, na, b, 1);   // b should lie on the +na side of a
    if (!poleB) through(b, nb, a, -1);  // a should lie on the -nb side of b
    const double gap = crossing ? -reach : dist;
    if (gap < best.gap) best = {i, gap, crossing};
  }
  return best;
}

int64_t selfIntersections(const Mesh& mesh, int chain, int64_t limit,
                          std::vector<std::pair<int, int>>* pairs) {
  std::vector<int> tris;
  double edge = 0;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tr = mesh.triangles[t];
    if (mesh.chainOfVertex[tr[0]] != chain) continue;
    const Vector3d &a = mesh.positions[tr[0]], &b = mesh.positions[tr[1]],
                   &c = mesh.positions[tr[2]];
    if ((b - a).cross(c - a).norm() <= 0) continue;  // a degenerate triangle cuts nothing
    tris.push_back(static_cast<int>(t));
    edge += (b - a).norm() + (c - b).norm() + (a - c).norm();
  }
  if (tris.empty()) return 0;
  const double cell = 2 * edge / (3 * tris.size());
  auto key = [](int64_t x, int64_t y, int64_t z) {
    return (x * 73856093) ^ (y * 19349663) ^ (z * 83492791);
  };
  std::unordered_map<int64_t, std::vector<int>> grid;
  for (int t : tris) {
    const auto& tr = mesh.triangles[t];
    Vector3d lo = mesh.positions[tr[0]], hi = lo;
    for (int k = 1; k < 3; ++k) {
      lo = lo.cwiseMin(mesh.positions[tr[k]]);
      hi = hi.cwiseMax(mesh.positions[tr[k]]);
    }
    for (int64_t x = std::floor(lo.x() / cell); x <= std::floor(hi.x() / cell); ++x) {
      for (int64_t y = std::floor(lo.y() / cell); y <= std::floor(hi.y() / cell); ++y) {
        for (int64_t z = std::floor(lo.z() / cell); z <= std::floor(hi.z() / cell); ++z) {
          grid[key(x, y, z)].push_back(t);
        }
      }
    }
  }
  // Segment p0-p1 against triangle abc, strictly inside both (touching does not count).
  auto cuts = [&](const Vector3d& p0, const Vector3d& p1, const Vector3d& a, const Vector3d& b,
                  const Vector3d& c) {
    const Vector3d d = p1 - p0, e1 = b - a, e2 = c - a, h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-30) return false;
    const Vector3d s = p0 - a;
    const double u = s.dot(h) / det;
    if (u <= 1e-9 || u >= 1 - 1e-9) return false;
    const Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v <= 1e-9 || u + v >= 1 - 1e-9) return false;
    const double t = e2.dot(q) / det;
    return t > 1e-9 && t < 1 - 1e-9;
  };
  std::vector<std::pair<int, int>> found;
  for (const auto& [k, list] : grid) {
    for (size_t i = 0; i < list.size(); ++i) {
      for (size_t j = i + 1; j < list.size(); ++j) {
        const auto& A = mesh.triangles[list[i]];
        const auto& B = mesh.triangles[list[j]];
        bool shared = false;
        for (int x : A) {
          for (int y : B) shared = shared || x == y;
        }
        if (shared) continue;
        const Vector3d* pa[3] = {&mesh.positions[A[0]], &mesh.positions[A[1]],
                                 &mesh.positions[A[2]]};
        const Vector3d* pb[3] = {&mesh.positions[B[0]], &mesh.positions[B[1]],
                                 &mesh.positions[B[2]]};
        bool hit = false;
        for (int e = 0; e < 3 && !hit; ++e) {
          hit = cuts(*pa[e], *pa[(e + 1) % 3], *pb[0], *pb[1], *pb[2]) ||
                cuts(*pb[e], *pb[(e + 1) % 3], *pa[0], *pa[1], *pa[2]);
        }
        if (hit) found.emplace_back(std::min(list[i], list[j]), std::max(list[i], list[j]));
      }
    }
    if (static_cast<int64_t>(found.size()) > 4 * limit) break;
  }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  if (pairs) *pairs = found;
  return std::min<int64_t>(static_cast<int64_t>(found.size()), limit);
}

double chainVolume(const Mesh& mesh, int chain) {
  double v = 0;
  for (const auto& t : mesh.triangles) {
    if (mesh.chainOfVertex[t[0]] != chain) continue;
    v += mesh.positions[t[0]].dot(mesh.positions[t[1]].cross(mesh.positions[t[2]])) / 6;
  }
  return v;
}

}  // namespace human
