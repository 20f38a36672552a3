#include "human/body.h"

#include <cmath>
#include <sstream>

#include "geometry_util.h"

namespace human {

Eigen::Affine3d Ring::transform() const {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.translate(Eigen::Vector3d(0, 0, tz));
  t.rotate(Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()));
  t.rotate(Eigen::AngleAxisd(twist, Eigen::Vector3d::UnitZ()));
  t.scale(Eigen::Vector3d(sx, sy, 1));
  return t;
}

Eigen::Vector3d Ring::point(int j) const {
  const Eigen::Vector2d& p = points.at(j);
  return transform() * Eigen::Vector3d(p.x(), p.y(), 0);
}

Eigen::Matrix3d jointRotation(const Eigen::Vector3d& a) {
  return (Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

int Body::addSegment(Segment s) {
  if (s.parent >= size()) {
    throw ModelError("segment '" + s.name + "': its parent must come before it");
  }
  const int index = size();
  s.children.clear();
  if (s.parent >= 0) segments_[s.parent].children.push_back(index);
  segments_.push_back(std::move(s));
  return index;
}

int Body::find(const std::string& n) const {
  for (int i = 0; i < size(); ++i) {
    if (segments_[i].name == n) return i;
  }
  return -1;
}

std::vector<int> Body::siblings(int i) const {
  std::vector<int> out;
  const int p = segment(i).parent;
  if (p < 0) {
    for (int k = 0; k < size(); ++k) {
      if (k != i && segments_[k].parent < 0) out.push_back(k);
    }
    return out;
  }
  for (int c : segments_[p].children) {
    if (c != i) out.push_back(c);
  }
  return out;
}

std::vector<int> Body::preorder() const {
  std::vector<int> out, stack;
  out.reserve(size());
  for (int i = size() - 1; i >= 0; --i) {
    if (segments_[i].parent < 0) stack.push_back(i);
  }
  while (!stack.empty()) {
    const int s = stack.back();
    stack.pop_back();
    out.push_back(s);
    const auto& ch = segments_[s].children;
    for (auto it = ch.rbegin(); it != ch.rend(); ++it) stack.push_back(*it);
  }
  return out;
}

bool Body::inSubtree(int i, int ancestor) const {
  for (int k = i; k >= 0; k = segments_[k].parent) {
    if (k == ancestor) return true;
  }
  return false;
}

Eigen::Isometry3d Body::localTransform(int i) const {
  const Segment& s = segment(i);
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (s.parent >= 0) m.translate(Eigen::Vector3d(0, 0, segments_[s.parent].length));
  m.translate(s.restOffset);
  m.rotate(jointRotation(s.restRotation));
  m.rotate(jointRotation(s.pose));
  return m;
}

std::vector<Eigen::Isometry3d> Body::worldTransforms() const {
  std::vector<Eigen::Isometry3d> w(size(), Eigen::Isometry3d::Identity());
  // Parents always precede their children (addSegment enforces it).
  for (int i = 0; i < size(); ++i) {
    const int p = segments_[i].parent;
    w[i] = (p < 0 ? root : w[p]) * localTransform(i);
  }
  return w;
}

ClampReport Body::setPose(int i, const Eigen::Vector3d& angles) {
  Segment& s = segment(i);
  if (!angles.allFinite()) {
    throw ModelError("segment '" + s.name + "': posture angles must be finite numbers");
  }
  ClampReport report;
  Eigen::Vector3d applied = angles;
  for (int axis = 0; axis < 3; ++axis) {
    if (!s.limits[axis]) continue;
    const auto [lo, hi] = *s.limits[axis];
    const double clamped = std::min(std::max(angles[axis], lo), hi);
    if (clamped != angles[axis]) {
      report.items.push_back({i, axis, angles[axis], clamped});
      applied[axis] = clamped;
    }
  }
  s.pose = applied;
  return report;
}

std::vector<Chain> Body::chains() const {
  std::vector<Chain> out;
  for (int start : preorder()) {
    const int p = segments_[start].parent;
    if (p >= 0 && segments_[p].children.size() == 1) continue;  // inside a chain
    Chain c;
    for (int cur = start;;) {
      c.segments.push_back(cur);
      for (int r = 0; r < static_cast<int>(segments_[cur].rings.size()); ++r) {
        c.rings.push_back({cur, r});
      }
      if (segments_[cur].children.size() != 1) break;
      cur = segments_[cur].children[0];
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Ring> mirroredRings(std::vector<Ring> rings) {
  for (Ring& r : rings) {
    r.twist = -r.twist;
    const std::vector<Eigen::Vector2d> p = r.points;
    const int n = static_cast<int>(p.size());
    // Reflection reverses the winding; reversing the order keeps the rings counter-clockwise.
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector2d& q = p[(n - j) % n];
      r.points[j] = Eigen::Vector2d(-q.x(), q.y());
    }
  }
  return rings;
}

void Body::syncMirrors() {
  for (Segment& s : segments_) {
    if (s.mirrorOf >= 0) s.rings = mirroredRings(segments_.at(s.mirrorOf).rings);
  }
}

namespace {

[[noreturn]] void fail(const std::vector<Segment>& all, const Segment& s, const std::string& what) {
  throw ModelError("segment '" + s.name + "': " + what, static_cast<int>(&s - all.data()));
}

bool finiteLimit(const Limit& l) {
  return !l || (std::isfinite(l->first) && std::isfinite(l->second) && l->first <= l->second);
}

}  // namespace

void Body::validate() const {
  if (segments_.empty()) throw ModelError("the body has no segments");
  if (!std::isfinite(tension) || tension <= 0) {
    throw ModelError("the tension must be a positive finite number");
  }
  if (!root.matrix().allFinite()) throw ModelError("the root placement must be finite");
  int roots = 0;
  for (int i = 0; i < size(); ++i) {
    const Segment& s = segments_[i];
    if (s.name.empty()) throw ModelError("segment " + std::to_string(i) + " has no name");
    if (find(s.name) != i) fail(segments_, s, "the name is used twice");
    if (s.parent < 0) ++roots;
    if (!std::isfinite(s.length) || s.length < 0)
      fail(segments_, s, "the length must be finite, >= 0");
    if (!s.restOffset.allFinite() || !s.restRotation.allFinite() || !s.pose.allFinite()) {
      fail(segments_, s, "rest offset, rest rotation and posture must be finite numbers");
    }
    static const char* axes[] = {"rx", "ry", "rz"};
    for (int a = 0; a < 3; ++a) {
      if (!finiteLimit(s.limits[a])) {
        fail(segments_, s, std::string("the ") + axes[a] + " limit must be finite with min <= max");
      }
    }
    if (s.mirrorOf >= 0) {
      if (s.mirrorOf >= size() || s.mirrorOf == i) fail(segments_, s, "it cannot mirror itself");
      if (segments_[s.mirrorOf].mirrorOf >= 0) {
        fail(segments_, s,
             "it mirrors '" + segments_[s.mirrorOf].name + "', which is itself a mirror");
      }
    }
    for (size_t r = 0; r < s.rings.size(); ++r) validateRing(i, static_cast<int>(r));
  }
  if (roots != 1) throw ModelError("the body must have exactly one root segment");
  for (const Chain& c : chains()) {
    const Segment& first = segments_[c.segments.front()];
    if (c.rings.size() < 4) {
      fail(segments_, first,
           "its chain has " + std::to_string(c.rings.size()) + " rings; a chain needs at least 4");
    }
    const size_t n = segments_[c.rings.front().segment].rings[c.rings.front().ring].points.size();
    for (const auto& ref : c.rings) {
      const Segment& s = segments_[ref.segment];
      const size_t k = s.rings[ref.ring].points.size();
      if (k != n) {
        fail(segments_, s,
             "ring " + std::to_string(ref.ring) + " has " + std::to_string(k) +
                 " points but the other rings of its chain (from '" + first.name + "') have " +
                 std::to_string(n));
      }
    }
  }
}

void Body::validateRing(int i, int r) const {
  const Segment& s = segment(i);
  const Ring& ring = s.rings.at(r);
  const std::string where = "ring " + std::to_string(r);
  if (!std::isfinite(ring.tz) || !std::isfinite(ring.tilt) || !std::isfinite(ring.twist) ||
      !std::isfinite(ring.sx) || !std::isfinite(ring.sy)) {
    fail(segments_, s, where + " has a parameter that is not a finite number");
  }
  if (ring.sx < 0 || ring.sy < 0) fail(segments_, s, where + " has a negative scale");
  for (const auto& p : ring.points) {
    if (!p.allFinite()) fail(segments_, s, where + " has a point that is not a finite number");
  }
  if (ring.points.size() < 4) {
    fail(segments_, s,
         where + " has " + std::to_string(ring.points.size()) + " points; a ring needs at least 4");
  }
  const RingShape shape = ringShape(ring);
  if (shape == RingShape::Clockwise) {
    fail(segments_, s, where + " runs clockwise; points must run counter-clockwise seen from +z");
  }
  if (shape == RingShape::Flat) fail(segments_, s, where + " is flat (its points are collinear)");
}

}  // namespace human
