#include "human/triangle_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace human {

namespace {

constexpr int32_t kLeafSize = 4;

bool boxesTouch(const Eigen::Vector3d& alo, const Eigen::Vector3d& ahi, const Eigen::Vector3d& blo,
                const Eigen::Vector3d& bhi) {
  return (alo.array() <= bhi.array()).all() && (blo.array() <= ahi.array()).all();
}

double boxDistanceSquared(const Eigen::Vector3d& p, const Eigen::Vector3d& lo,
                          const Eigen::Vector3d& hi) {
  const Eigen::Vector3d d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return d.squaredNorm();
}

}  // namespace

TriangleTree::TriangleTree(const std::vector<Eigen::Vector3d>& positions,
                           const std::vector<std::array<int32_t, 3>>& triangles)
    : positions_(positions), triangles_(triangles) {
  const int32_t n = static_cast<int32_t>(triangles.size());
  lo_.resize(n);
  hi_.resize(n);
  order_.resize(n);
  std::vector<Eigen::Vector3d> centre(n);
  for (int32_t i = 0; i < n; ++i) {
    const auto& t = triangles[i];
    lo_[i] = positions[t[0]].cwiseMin(positions[t[1]]).cwiseMin(positions[t[2]]);
    hi_[i] = positions[t[0]].cwiseMax(positions[t[1]]).cwiseMax(positions[t[2]]);
    centre[i] = 0.5 * (lo_[i] + hi_[i]);
    order_[i] = i;
  }
  nodes_.reserve(2 * (n / kLeafSize + 1));
  if (n > 0) build(0, n, centre);
}

int32_t TriangleTree::build(int32_t begin, int32_t end, std::vector<Eigen::Vector3d>& centre) {
  const int32_t index = static_cast<int32_t>(nodes_.size());
  nodes_.emplace_back();
  Eigen::Vector3d lo = lo_[order_[begin]], hi = hi_[order_[begin]];
  for (int32_t k = begin + 1; k < end; ++k) {
    lo = lo.cwiseMin(lo_[order_[k]]);
    hi = hi.cwiseMax(hi_[order_[k]]);
  }
  nodes_[index].lo = lo;
  nodes_[index].hi = hi;
  if (end - begin <= kLeafSize) {
    nodes_[index].begin = begin;
    nodes_[index].end = end;
    return index;
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](int32_t a, int32_t b) { return centre[a][axis] < centre[b][axis]; });
  const int32_t left = build(begin, mid, centre);
  const int32_t right = build(mid, end, centre);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

void TriangleTree::overlappingPairs(const std::vector<char>& skip,
                                    const std::function<void(int32_t, int32_t)>& visit) const {
  if (nodes_.empty()) return;
  std::vector<int32_t> stack;
  for (int32_t i = 0; i < static_cast<int32_t>(triangles_.size()); ++i) {
    if (!skip.empty() && skip[i]) continue;
    stack.assign(1, 0);
    while (!stack.empty()) {
      const Node& node = nodes_[stack.back()];
      stack.pop_back();
      if (!boxesTouch(node.lo, node.hi, lo_[i], hi_[i])) continue;
      if (node.left >= 0) {
        stack.push_back(node.left);
        stack.push_back(node.right);
        continue;
      }
      for (int32_t k = node.begin; k < node.end; ++k) {
        const int32_t j = order_[k];
        if (j <= i || (!skip.empty() && skip[j])) continue;
        if (boxesTouch(lo_[i], hi_[i], lo_[j], hi_[j])) visit(i, j);
      }
    }
  }
}

TriangleTree::Nearest TriangleTree::nearest(const Eigen::Vector3d& p) const {
  Nearest best;
  double bestSquared = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return best;
  std::vector<std::pair<double, int32_t>> stack{
      {boxDistanceSquared(p, nodes_[0].lo, nodes_[0].hi), 0}};
  while (!stack.empty()) {
    const auto [d, index] = stack.back();
    stack.pop_back();
    if (d >= bestSquared) continue;
    const Node& node = nodes_[index];
    if (node.left < 0) {
      for (int32_t k = node.begin; k < node.end; ++k) {
        const auto& t = triangles_[order_[k]];
        const Eigen::Vector3d q =
            closestPointOnTriangle(p, positions_[t[0]], positions_[t[1]], positions_[t[2]]);
        const double s = (q - p).squaredNorm();
        if (s < bestSquared) {
          bestSquared = s;
          best.triangle = order_[k];
          best.point = q;
        }
      }
      continue;
    }
    // The nearer child last, so that it is searched first.
    const double dl = boxDistanceSquared(p, nodes_[node.left].lo, nodes_[node.left].hi);
    const double dr = boxDistanceSquared(p, nodes_[node.right].lo, nodes_[node.right].hi);
    if (dl < dr) {
      stack.emplace_back(dr, node.right);
      stack.emplace_back(dl, node.left);
    } else {
      stack.emplace_back(dl, node.left);
      stack.emplace_back(dr, node.right);
    }
  }
  best.distance = std::sqrt(bestSquared);
  return best;
}

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  const double denom = va + vb + vc;
  if (denom == 0) return a;  // a degenerate triangle whose corners all lie on one point
  return a + ab * (vb / denom) + ac * (vc / denom);
}

}  // namespace human
