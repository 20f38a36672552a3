#include "joint_study.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "human/analysis.h"
#include "human/tessellate.h"

namespace human::study {

namespace {

constexpr double kDeg = M_PI / 180;

// The rules' constants, chosen by measuring the knee's sweep (joint_study try DATA knee).
constexpr double kReach = 0.8;      // rings within this fraction of the parent's length move
constexpr double kMargin = 0.01;    // metres kept from the bisecting plane, at full flexion
constexpr double kTilt = 1.0;       // of the half angle, at the joint
constexpr double kMove = 0.35;      // how far the rings move toward a closed joint
constexpr double kMaxSy = 1.3;      // sy's growth with the tilt
constexpr double kMaxSx = 1.3;      // sideways growth to give back a cut ring's area
constexpr double kMaxFront = 1.2;   // and the front's
constexpr double kMinInner = 0.15;  // what is left of a point drawn into a deep crease

double polygonArea(const std::vector<Eigen::Vector2d>& p, double sx, double sy) {
  double a = 0;
  for (size_t j = 0; j < p.size(); ++j) {
    const Eigen::Vector2d& u = p[j];
    const Eigen::Vector2d& v = p[(j + 1) % p.size()];
    a += sx * u.x() * sy * v.y() - sx * v.x() * sy * u.y();
  }
  return 0.5 * a;
}

// The rules applied to one segment's rings. `side` is -1 for the parent (its rings lie before the
// joint, at tz <= length) and +1 for the child (rings after the joint, tz >= 0). All in the
// segment's own frame, where the joint is at `joint` and the bisecting plane has normal `nb`
// pointing from the parent into the child.
void shapeSide(Segment& s, int side, const Eigen::Vector3d& joint, const Eigen::Vector3d& nb,
               double halfAngle, double reach, double margin, double outer) {
  const double closing = std::min(1.0, std::abs(halfAngle) / (80 * kDeg));
  for (Ring& r : s.rings) {
    if (r.sx == 0 && r.sy == 0) continue;  // poles stay where they are
    const double d = side < 0 ? joint.z() - r.tz : r.tz - joint.z();
    if (d < 0 || d > reach) continue;
    const double w = std::pow(1 - d / reach, 2);  // 1 at the joint, 0 at `reach`
    // Tilt toward the bisecting plane; sy keeps the points' distance from the axis.
    r.tilt += kTilt * halfAngle * w;
    r.sy /= std::max(std::cos(kTilt * halfAngle * w), 1 / kMaxSy);
    // Toward the joint: the closer the joint is to closing, the closer the rings (thesis 6.1).
    const double moved = d * (1 - kMove * closing * w);
    r.tz = side < 0 ? joint.z() - moved : joint.z() + moved;
  }
  // Nothing may pass through the bisecting plane. The plane holds the joint's x axis, and so
  // does every ring plane, so they meet in a line y = const of the ring: a point beyond is moved
  // along the ring's y onto the line (keeping the points' spacing, so the ring's curve does not
  // loop), a margin inside it; a ring whose centre is itself close to the plane (next to a
  // deeply bent joint) keeps half its centre's distance instead, folding its inner side into
  // the crease. Then the area is given back (below) so that the volume stays.
  for (Ring& r : s.rings) {
    if (r.sx == 0 && r.sy == 0) continue;
    const Eigen::Affine3d x = r.transform();
    const Eigen::Vector3d c = x * Eigen::Vector3d::Zero();
    const double sc = side * (c - joint).dot(nb);  // > 0 on the segment's own side
    const double keep = std::min(margin, 0.5 * std::max(sc, 0.0));
    const double g = side * (x.linear() * Eigen::Vector3d::UnitY()).dot(nb);
    const double before = polygonArea(r.points, r.sx, r.sy);
    bool moved = false;
    for (auto& p : r.points) {
      const double sq = side * (x * Eigen::Vector3d(p.x(), p.y(), 0) - joint).dot(nb);
      if (sq >= keep) continue;
      const double s0 = sq - p.y() * g;  // the same point moved to y = 0
      const double y = g != 0 ? (keep - s0) / g : 0.0;
      if (g != 0 && s0 >= keep && y * p.y() >= 0 && std::abs(y) < std::abs(p.y())) {
        p.y() = y;
      } else {
        // Even y = 0 is beyond: draw the point toward the centre as far as it must go.
        const double k = sc > keep ? (sc - keep) / (sc - sq) : 0.0;
        p *= std::clamp(k, kMinInner, 1.0);
      }
      moved = true;
    }
    if (!moved) continue;
    // Give the area back: first sideways (sx; flesh pressed between thigh and calf spreads to
    // the sides), then on the outer side of the bend (`outer`: the sign of its y), each within
    // a bound so
    // that a deeply cut ring does not balloon.
    const double after = polygonArea(r.points, r.sx, r.sy);
    if (after <= 0) continue;
    const double wider = std::clamp(before / after, 1.0, kMaxSx);
    r.sx *= wider;
    const double now = after * wider;
    // The area is linear in the stretch f of the front's y: solve for what is still missing.
    std::vector<Eigen::Vector2d> stretched = r.points;
    for (auto& p : stretched) {
      if (p.y() * outer > 0) p.y() *= 2;
    }
    const double slope = polygonArea(stretched, r.sx, r.sy) - now;
    if (slope <= 0) continue;
    const double f = std::clamp(1 + (before - now) / slope, 1.0, kMaxFront);
    for (auto& p : r.points) {
      if (p.y() * outer > 0) p.y() *= f;
    }
  }
}

}  // namespace

void shapeJoint(Body& body, const JointSpec& spec, double flexion) {
  const int p = body.find(spec.parent), c = body.find(spec.child);
  Segment& parent = body.segment(p);
  Segment& child = body.segment(c);
  const double L = parent.length;
  const double half = 0.5 * flexion;
  // In the parent's frame the child turns by R_x(sign * flexion) at (0, 0, L); the bisecting
  // plane's normal is half way between the two axes.
  const double a = spec.flexionSign * half;
  const Eigen::Vector3d nbParent(0, -std::sin(a), std::cos(a));
  const Eigen::Vector3d nbChild(0, std::sin(a), std::cos(a));
  // The margin grows as the joint closes: a straight limb is left as it is.
  const double closing = std::min(1.0, half / (80 * kDeg));
  const double reach = kReach * L, margin = closing * kMargin;
  // The outer side of the bend, where a cut ring gives back its area: +y for a knee, -y for an
  // elbow.
  const double outer = spec.flexionSign;
  shapeSide(parent, -1, Eigen::Vector3d(0, 0, L), nbParent, a, reach, margin, outer);
  shapeSide(child, +1, Eigen::Vector3d::Zero(), nbChild, -a, reach * child.length / L, margin,
            outer);
}

JointShapes makeStandards(const Body& raw, const JointSpec& spec) {
  JointShapes js;
  js.parent = spec.parent;
  js.child = spec.child;
  js.parameters = {ShapeParameter::ChildRx};
  // Linear between neighbouring standards: the knee's sweep (README) keeps its volume within
  // 3 % without folding or self-intersection with it, where the inverse-square weights and the
  // cubic, which overshoot between 60 and 20 degrees, do not.
  js.method = Interpolator::Multilinear;
  js.takeLayoutFrom(raw);
  const std::vector<int> seg = js.segmentsIn(raw);
  for (double deg : spec.standardsDeg) {
    Body b = raw;
    const double f = deg * kDeg;
    b.segment(seg[1]).pose.x() = spec.flexionSign * f;
    shapeJoint(b, spec, f);
    StandardShape s;
    s.key = Eigen::VectorXd::Constant(1, spec.flexionSign * f);
    s.state = shapeStateOf(b, seg);
    s.label = std::to_string(static_cast<int>(std::lround(180 - deg))) + " degrees";
    js.standards.push_back(s);
  }
  js.prepare();
  return js;
}

JointShapes subset(const JointShapes& all, const JointSpec& spec, const std::vector<double>& deg) {
  JointShapes js = all;
  js.standards.clear();
  for (const StandardShape& s : all.standards) {
    for (double d : deg) {
      if (std::abs(s.key[0] - spec.flexionSign * d * kDeg) < 1e-9) js.standards.push_back(s);
    }
  }
  js.prepare();
  return js;
}

// The two segments alone as one closed tube: the parent as root where it stands, a pole added
// before its first ring and after the child's last.
Body jointRegion(const Body& body, int p, int c) {
  const auto world = body.worldTransforms();
  Body out;
  out.tension = body.tension;
  out.root = world[p];
  Segment a = body.segment(p), b = body.segment(c);
  a.parent = -1;
  a.restOffset.setZero();
  a.restRotation.setZero();
  a.pose.setZero();
  a.limits = {};
  a.mirrorOf = -1;
  b.parent = 0;
  b.mirrorOf = -1;
  b.limits = {};
  Ring start = a.rings.front(), end = b.rings.back();
  start.sx = start.sy = 0;
  start.tz -= 0.02;
  start.tilt = 0;
  end.sx = end.sy = 0;
  end.tz += 0.02;
  end.tilt = 0;
  if (a.rings.front().sx != 0 || a.rings.front().sy != 0) a.rings.insert(a.rings.begin(), start);
  if (b.rings.back().sx != 0 || b.rings.back().sy != 0) b.rings.push_back(end);
  out.addSegment(a);
  out.addSegment(b);
  return out;
}

std::vector<std::pair<std::pair<int, int>, int>> intersectionRings(const Body& body,
                                                                   const JointSpec& spec) {
  const Body region = jointRegion(body, body.find(spec.parent), body.find(spec.child));
  Tessellator tess(9);
  const Mesh& m = tess.build(region);
  std::vector<std::pair<int, int>> pairs;
  selfIntersections(m, 0, 1000000, &pairs);
  std::vector<std::pair<std::pair<int, int>, int>> out;
  for (const auto& [a, b] : pairs) {
    const int ua = static_cast<int>(m.uv[m.triangles[a][0]].x());
    const int ub = static_cast<int>(m.uv[m.triangles[b][0]].x());
    out.push_back({{std::min(ua, ub), std::max(ua, ub)}, 1});
  }
  return out;
}

std::vector<SweepRow> sweep(const Body& raw, const JointSpec& spec, const JointShapes* shapes,
                            double maxDeg, double stepDeg, int samples) {
  const int p = raw.find(spec.parent), c = raw.find(spec.child);
  std::vector<SweepRow> rows;
  double straight = 0;
  Tessellator tess(samples);
  for (double deg = 0; deg <= maxDeg + 1e-9; deg += stepDeg) {
    Body b = raw;
    b.segment(c).pose.x() = spec.flexionSign * deg * kDeg;
    if (shapes) shapes->apply(b);
    const Body region = jointRegion(b, p, c);
    const Mesh& m = tess.build(region);
    SweepRow row;
    row.flexionDeg = deg;
    const double v = chainVolume(m, 0);
    if (rows.empty()) straight = v;
    row.volumeRatio = v / straight;
    const Chain chain = region.chains()[0];
    const RingGap g = smallestRingGap(region, chain, 1, static_cast<int>(chain.rings.size()) - 2);
    row.ringGap = g.gap;
    row.folding = g.crossing;
    row.intersections = selfIntersections(m, 0);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace human::study
