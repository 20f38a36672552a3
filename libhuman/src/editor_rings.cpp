// Rings along their chain: the ring INSERT RING makes, the room MOVE RING has, and DRAG POINT
// in 3-D (thesis 7.2), which fits the ring's plane again.
#include <algorithm>
#include <limits>

#include "editor_internal.h"
#include "human/tessellate.h"
#include "human/units.h"

namespace human {

bool findChain(const Body& body, int segment, Chain& out, int& firstRing) {
  for (Chain& c : body.chains()) {
    for (size_t k = 0; k < c.rings.size(); ++k) {
      if (c.rings[k].segment == segment) {
        firstRing = static_cast<int>(k);
        out = std::move(c);
        return true;
      }
    }
  }
  return false;
}

std::pair<double, double> ringRoom(const Body& body, int segment, int ring) {
  constexpr double kGap = 0.001;
  const double inf = std::numeric_limits<double>::infinity();
  Chain chain;
  int first = 0;
  if (!findChain(body, segment, chain, first)) return {-inf, inf};
  const std::vector<Eigen::Isometry3d> world = body.worldTransforms();
  const Eigen::Isometry3d toSegment = world[segment].inverse();
  // A neighbour's centre, along this segment's z.
  auto along = [&](int k) {
    const Chain::RingRef& n = chain.rings[k];
    const Eigen::Vector3d c =
        world[n.segment] * body.segment(n.segment).rings[n.ring].transform().translation();
    return (toSegment * c).z();
  };
  const int k = first + ring;
  const double low = k > 0 ? along(k - 1) + kGap : -inf;
  const double high = k + 1 < static_cast<int>(chain.rings.size()) ? along(k + 1) - kGap : inf;
  return {low, high};
}

std::optional<Ring> ringBetween(const Body& body, int segment, int a) {
  Chain chain;
  int first = 0;
  if (!findChain(body, segment, chain, first)) return std::nullopt;
  const Segment& s = body.segment(segment);
  const std::vector<Eigen::Isometry3d> world = body.worldTransforms();
  const ChainTable t = chainTable(body, chain, world);
  const int ia = first + a;
  const Ring &ra = s.rings[a], &rb = s.rings[a + 1];
  Ring g;
  g.tz = (ra.tz + rb.tz) / 2;
  g.tilt = (ra.tilt + rb.tilt) / 2;
  g.twist = wrapAngle(ra.twist + wrapAngle(rb.twist - ra.twist) / 2);
  const Eigen::Affine3d toRing = (world[segment] * g.transform()).inverse();
  for (int j = 0; j < t.points; ++j) {
    const Eigen::Vector3d p = cardinalCurve(t.at(ia - 1, j), t.at(ia, j), t.at(ia + 1, j),
                                            t.at(ia + 2, j), 0.5, body.tension);
    const Eigen::Vector3d q = toRing * p;
    g.points.emplace_back(q.x(), q.y());
  }
  return g;
}

bool Editor::movePointFree(int segment, int ring, int point, const Eigen::Vector3d& delta) {
  int src, j;
  Eigen::Vector3d d;
  if (!pointMotion(segment, ring, point, delta, src, j, d)) return false;
  Segment& s = body_.segment(src);
  Ring& g = s.rings[ring];
  const int n = static_cast<int>(g.points.size());
  if (std::abs(g.sx * g.sy) < 1e-12) return refuse("this ring has no size (a pole)");
  // The ring's points in the segment's frame, the dragged one moved off the plane.
  std::vector<Eigen::Vector3d> p(n);
  for (int i = 0; i < n; ++i) p[i] = g.point(i);
  p[j] += d;
  // A ring's plane turns only about the segment's x axis (its tilt): the plane that fits the
  // points best has the normal of least spread in the (y, z) plane, through their mean.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& q : p) mean += q.tail<2>() / n;
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
  for (const auto& q : p) spread += (q.tail<2>() - mean) * (q.tail<2>() - mean).transpose();
  // The 2 x 2 symmetric matrix's major axis is at half the angle atan2(2b, a - c); the normal
  // is at right angles to it: (y, z) of the plane's normal.
  const double axis = 0.5 * std::atan2(2 * spread(0, 1), spread(0, 0) - spread(1, 1));
  Eigen::Vector2d normal(-std::sin(axis), std::cos(axis));
  if (normal.y() < 0) normal = -normal;
  const double tilt = std::atan2(-normal.x(), normal.y());
  if (std::abs(tilt) > radians(85.0)) {
    return refuse("the ring would tilt past 85 degrees: drag the point less far off its plane");
  }
  Scope scope(*this, "drag point in 3-D");
  const ShapedEdit shaped = startShapedEdit(segment, ShapeEditKind::Shape);
  const Segment before = s;
  // The plane through the mean with that normal meets the segment's axis at tz.
  g.tilt = tilt;
  g.tz = mean.y() + mean.x() * normal.x() / normal.y();
  const Eigen::Affine3d toRing = g.transform().inverse();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d q = toRing * p[i];
    g.points[i] = Eigen::Vector2d(q.x(), q.y());
  }
  if (!finishShape(src, before, ring)) return false;
  finishShapedEdit(shaped, ShapeEditKind::Shape);
  return true;
}

}  // namespace human
