#include "human/triangle_tree.h"

#include <algorithm>

namespace human {

namespace {

constexpr int32_t kLeafSize = 4;

bool boxesTouch(const Eigen::Vector3d& alo, const Eigen::Vector3d& ahi, const Eigen::Vector3d& blo,
                const Eigen::Vector3d& bhi) {
  return (alo.array() <= bhi.array()).all() && (blo.array() <= ahi.array()).all();
}

}  // namespace

TriangleTree::TriangleTree(const std::vector<Eigen::Vector3d>& positions,
                           const std::vector<std::array<int32_t, 3>>& triangles) {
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
  for (int32_t i = 0; i < static_cast<int32_t>(lo_.size()); ++i) {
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

}  // namespace human
