#include "human/change.h"

#include <algorithm>

#include "human/body.h"

namespace human {
namespace {

template <class T>
void insertSorted(std::vector<T>& v, const T& x) {
  const auto it = std::lower_bound(v.begin(), v.end(), x);
  if (it == v.end() || *it != x) v.insert(it, x);
}

}  // namespace

void BodyChange::placed(int segment) { insertSorted(placed_, segment); }

void BodyChange::shaped(int segment, int ring) {
  insertSorted(rings_, std::make_pair(segment, ring < 0 ? -1 : ring));
}

void BodyChange::merge(const BodyChange& o) {
  all_ = all_ || o.all_;
  topology_ = topology_ || o.topology_;
  root_ = root_ || o.root_;
  for (int s : o.placed_) placed(s);
  for (const auto& r : o.rings_) shaped(r.first, r.second);
}

bool BodyChange::wasPlaced(int segment) const {
  return all_ || std::binary_search(placed_.begin(), placed_.end(), segment);
}

bool BodyChange::ringShaped(int segment, int ring) const {
  return all_ || std::binary_search(rings_.begin(), rings_.end(), std::make_pair(segment, -1)) ||
         std::binary_search(rings_.begin(), rings_.end(), std::make_pair(segment, ring));
}

bool BodyChange::segmentShaped(int segment) const {
  if (all_) return true;
  const auto it = std::lower_bound(rings_.begin(), rings_.end(), std::make_pair(segment, -1));
  return it != rings_.end() && it->first == segment;
}

std::vector<int> BodyChange::segments() const {
  std::vector<int> out = placed_;
  for (const auto& r : rings_) insertSorted(out, r.first);
  return out;
}

std::vector<char> BodyChange::moved(const Body& body) const {
  std::vector<char> m(body.size(), all_ || root_ ? 1 : 0);
  if (all_ || root_) return m;
  // Parents come before their children in a body (addSegment requires it).
  for (int i = 0; i < body.size(); ++i) {
    const int p = body.segment(i).parent;
    m[i] = wasPlaced(i) || (p >= 0 && m[p]);
  }
  return m;
}

bool BodyChange::rigid(const Body& body) const {
  if (all_ || topology_ || !rings_.empty() || (!root_ && placed_.empty())) return false;
  if (placed_.empty()) return true;
  // Placing a root segment moves its subtree only: rigid when it is the body's one root.
  int roots = 0;
  for (int i = 0; i < body.size(); ++i) roots += body.segment(i).parent < 0;
  return roots == 1 && placed_.size() == 1 && placed_[0] >= 0 && placed_[0] < body.size() &&
         body.segment(placed_[0]).parent < 0;
}

}  // namespace human
