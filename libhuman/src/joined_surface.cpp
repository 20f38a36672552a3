// Junction planning and sleeve evaluation of the one closed surface (docs/junctions.md).
#include "human/joined_surface.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "human/tessellate.h"
#include "joined_internal.h"

namespace human {

ChainSurface::ChainSurface(const Body& body, const Chain& chain,
                           const std::vector<Eigen::Isometry3d>& world) {
  const ChainTable t = chainTable(body, chain, world);
  p_ = t.p;
  segmentOfRing_ = t.segmentOfRing;
  m_ = t.rings;
  n_ = t.points;
  tension_ = body.tension;
  closedStart_ = t.closedStart;
  closedEnd_ = t.closedEnd;
}

PatchSample ChainSurface::at(double u, double v) const {
  const int i = std::clamp(static_cast<int>(std::floor(u)), 0, m_ - 2);
  const double fu = u - i;
  double vv = std::fmod(v, static_cast<double>(n_));
  if (vv < 0) vv += n_;
  int j = static_cast<int>(std::floor(vv));
  if (j >= n_) j = n_ - 1;
  const double fv = vv - j;
  PatchControl g;
  for (int a = 0; a < 4; ++a) {
    const int ring = i - 1 + a;
    for (int b = 0; b < 4; ++b) {
      const int pt = ((j - 1 + b) % n_ + n_) % n_;
      g.g[a][b] = p_[static_cast<size_t>(ring + 1) * n_ + pt];
    }
  }
  return evaluatePatch(g, fu, fv, tension_);
}

Eigen::Vector3d ChainSurface::normal(const PatchSample& s) const {
  const Eigen::Vector3d c = s.dv.cross(s.du);
  const double len = c.norm();
  return len > 1e-300 ? Eigen::Vector3d(c / len) : Eigen::Vector3d::Zero();
}

int ChainSurface::segmentAt(double u) const {
  const int r = std::clamp(static_cast<int>(std::lround(u)), 0, m_ - 1);
  return segmentOfRing_[r + 1];
}

namespace joined {

PortPoint portAt(const ChainSurface& surface, const JunctionPort& port, double s) {
  double u = port.u, v = 0, dus = 0, dvs = 0;
  const int n = surface.points();
  if (port.kind == JunctionPort::End) {
    v = port.phase + n * s;
    dvs = n;
  } else if (port.kind == JunctionPort::Start) {
    v = port.phase - n * s;
    dvs = -n;
  } else {
    const double a = port.phase + 2 * M_PI * s;
    v = port.v0 + port.rv * std::cos(a);
    u = port.u0 + port.ru * std::sin(a);
    dvs = -port.rv * std::sin(a) * 2 * M_PI;
    dus = port.ru * std::cos(a) * 2 * M_PI;
  }
  const PatchSample x = surface.at(u, v);
  PortPoint p;
  p.u = u;
  p.v = v;
  p.position = x.position;
  p.tangent = x.du * dus + x.dv * dvs;
  p.normal = surface.normal(x);
  return p;
}

PortPoint ringAt(const ChainSurface& surface, int ring, double s) {
  const int n = surface.points();
  const PatchSample x = surface.at(ring, n * s);
  PortPoint p;
  p.u = ring;
  p.v = n * s;
  p.position = x.position;
  p.tangent = x.dv * n;
  p.normal = surface.normal(x);
  return p;
}

namespace {

Eigen::Vector3d across(const PortPoint& p) { return p.normal.cross(p.tangent).normalized(); }

// The sleeve's four boundary fields at s: both curves and both scaled cross tangents.
struct Fields {
  Eigen::Vector3d p, c, tp, tc;
};

// The end tangents: each tube's direction across its seam, as long as the chord runs that way
// (so a sleeve whose chord runs back against a tangent turns early instead of looping), and
// never shorter than a tenth of the chord.
Fields fields(const PortPoint& a, const PortPoint& b, double scale) {
  const Eigen::Vector3d d = b.position - a.position, ta = across(a), tb = across(b);
  const double chord = d.norm();
  const double la = scale * std::max(0.1 * chord, d.dot(ta));
  const double lb = scale * std::max(0.1 * chord, d.dot(tb));
  return {a.position, b.position, la * ta, lb * tb};
}

Fields fieldsAt(const SleeveSurfaces& k, double s, double scale) {
  return fields(portAt(*k.parent, k.junction->port, s), ringAt(*k.child, k.junction->ring, s),
                scale);
}

}  // namespace

PatchSample sleeveAt(const SleeveSurfaces& k, double s, double t, double scale) {
  const PortPoint a = portAt(*k.parent, k.junction->port, s);
  const PortPoint b = ringAt(*k.child, k.junction->ring, s);
  const Fields f = fields(a, b, scale);
  const Eigen::Vector3d &tp = f.tp, &tc = f.tc;
  // The tangent fields' s-derivatives, by central differences of the analytic fields.
  const double h = 1e-5;
  const Fields f1 = fieldsAt(k, s + h, scale), f0 = fieldsAt(k, s - h, scale);
  const Eigen::Vector3d dtp = (f1.tp - f0.tp) / (2 * h), dtc = (f1.tc - f0.tc) / (2 * h);
  const double t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h01 = -2 * t3 + 3 * t2, h10 = t3 - 2 * t2 + t,
               h11 = t3 - t2;
  const double d00 = 6 * t2 - 6 * t, d01 = -6 * t2 + 6 * t, d10 = 3 * t2 - 4 * t + 1,
               d11 = 3 * t2 - 2 * t;
  PatchSample out;
  out.position = h00 * a.position + h01 * b.position + h10 * tp + h11 * tc;
  out.dv = h00 * a.tangent + h01 * b.tangent + h10 * dtp + h11 * dtc;  // around (s)
  out.du = d00 * a.position + d01 * b.position + d10 * tp + d11 * tc;  // across (t)
  return out;
}

TubeMesh coarseTube(const ChainSurface& s, int samples) {
  TubeMesh t;
  const int T = samples - 1, m = s.rings(), n = s.points();
  const int rows = (m - 1) * T + 1, cols = n * T;
  for (int r = 0; r < rows; ++r) {
    for (int k = 0; k < cols; ++k) {
      t.points.push_back(s.at(static_cast<double>(r) / T, static_cast<double>(k) / T).position);
    }
  }
  for (int r = 0; r + 1 < rows; ++r) {
    for (int k = 0; k < cols; ++k) {
      const int k1 = (k + 1) % cols;
      const int a0 = r * cols + k, a1 = r * cols + k1, b0 = (r + 1) * cols + k,
                b1 = (r + 1) * cols + k1;
      t.triangles.push_back({a0, a1, b1});
      t.triangles.push_back({a0, b1, b0});
    }
  }
  return t;
}

bool inside(const TubeMesh& mesh, const Eigen::Vector3d& q) {
  // Parity of the crossings of a ray in a direction no triangle of a tube is likely to hold.
  const Eigen::Vector3d d = Eigen::Vector3d(0.5773, 0.5774, 0.5775).normalized();
  int crossings = 0;
  for (const auto& tri : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.points[tri[0]], &b = mesh.points[tri[1]],
                          &c = mesh.points[tri[2]];
    const Eigen::Vector3d e1 = b - a, e2 = c - a, pv = d.cross(e2);
    const double det = e1.dot(pv);
    if (std::abs(det) < 1e-18) continue;
    const Eigen::Vector3d tv = q - a;
    const double u = tv.dot(pv) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d qv = tv.cross(e1);
    const double v = d.dot(qv) / det;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(qv) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

}  // namespace joined

namespace {

using joined::inside;

// The domain point of a tube nearest to q: a coarse search, then a finer one around the best.
Eigen::Vector2d nearestOnTube(const ChainSurface& s, const Eigen::Vector3d& q, double uMin,
                              double uMax) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d at(uMin, 0);
  auto scan = [&](double u0, double u1, double du, double v0, double v1, double dv) {
    for (double u = u0; u <= u1 + 1e-12; u += du) {
      for (double v = v0; v <= v1 + 1e-12; v += dv) {
        const double uc = std::clamp(u, uMin, uMax);
        const double d = (s.at(uc, v).position - q).squaredNorm();
        if (d < best) {
          best = d;
          at = {uc, v};
        }
      }
    }
  };
  scan(uMin, uMax, 0.1, 0, s.points(), 0.1);
  const Eigen::Vector2d c = at;
  scan(c.x() - 0.1, c.x() + 0.1, 0.01, c.y() - 0.1, c.y() + 0.1, 0.01);
  at.y() = std::fmod(at.y() + s.points(), static_cast<double>(s.points()));
  return at;
}

struct Candidate {
  int child = -1, parent = -1, branch = -1, ring = -1;
  Eigen::Vector3d centre;
  double radius = 0;
  Eigen::Vector2d nearest;
};

// The centre of a chain's ring and its mean radius, in world coordinates.
void ringCentre(const Body& body, const std::vector<Eigen::Isometry3d>& world, const Chain& ch,
                int r, Eigen::Vector3d& centre, double& radius) {
  const auto& ref = ch.rings[r];
  const Ring& ring = body.segment(ref.segment).rings[ref.ring];
  const double n = static_cast<double>(ring.points.size());
  centre.setZero();
  for (size_t j = 0; j < ring.points.size(); ++j) {
    centre += world[ref.segment] * ring.point(static_cast<int>(j)) / n;
  }
  radius = 0;
  for (size_t j = 0; j < ring.points.size(); ++j) {
    radius += (world[ref.segment] * ring.point(static_cast<int>(j)) - centre).norm() / n;
  }
}

// The phase that pairs the port's loop with the child's ring with the least twist.
double bestPhase(const joined::SleeveSurfaces& k, JunctionPort port, int columns, int steps,
                 double period) {
  std::vector<Eigen::Vector3d> c(columns);
  Eigen::Vector3d cm = Eigen::Vector3d::Zero();
  for (int i = 0; i < columns; ++i) {
    c[i] = joined::ringAt(*k.child, k.junction->ring, static_cast<double>(i) / columns).position;
    cm += c[i] / columns;
  }
  double best = std::numeric_limits<double>::infinity(), phase = 0;
  for (int q = 0; q < steps; ++q) {
    port.phase = period * q / steps;
    std::vector<Eigen::Vector3d> p(columns);
    Eigen::Vector3d pm = Eigen::Vector3d::Zero();
    for (int i = 0; i < columns; ++i) {
      p[i] = joined::portAt(*k.parent, port, static_cast<double>(i) / columns).position;
      pm += p[i] / columns;
    }
    double e = 0;
    for (int i = 0; i < columns; ++i) e += ((p[i] - pm) - (c[i] - cm)).squaredNorm();
    if (e < best) {
      best = e;
      phase = port.phase;
    }
  }
  return phase;
}

}  // namespace

JoinPlan planJunctions(const Body& body, const std::vector<Eigen::Isometry3d>& world,
                       const JoinOptions& options) {
  JoinPlan plan;
  plan.chains = body.chains();
  const int nc = static_cast<int>(plan.chains.size());
  std::vector<int> chainOf(body.size(), -1);
  for (int c = 0; c < nc; ++c) {
    for (int s : plan.chains[c].segments) chainOf[s] = c;
    plan.firstRing.push_back(0);
    plan.lastRing.push_back(static_cast<int>(plan.chains[c].rings.size()) - 1);
  }
  std::vector<ChainSurface> surfaces;
  for (const Chain& c : plan.chains) surfaces.emplace_back(body, c, world);
  std::map<int, joined::TubeMesh> coarse;

  std::vector<Candidate> candidates;
  for (int c = 0; c < nc; ++c) {
    const int parentSeg = body.segment(plan.chains[c].segments.front()).parent;
    if (parentSeg < 0) continue;
    const int p = chainOf[parentSeg];
    if (!coarse.count(p)) coarse[p] = joined::coarseTube(surfaces[p], 5);
    const Chain& ch = plan.chains[c];
    const int m = static_cast<int>(ch.rings.size());
    Candidate k;
    k.child = c;
    k.parent = p;
    k.branch = parentSeg;
    for (int r = 1; r + 3 <= m && k.ring < 0; ++r) {
      const auto& ref = ch.rings[r];
      const Ring& ring = body.segment(ref.segment).rings[ref.ring];
      if (ring.sx == 0 || ring.sy == 0) continue;
      bool out = true;
      for (size_t j = 0; j < ring.points.size() && out; ++j) {
        out = !inside(coarse[p], world[ref.segment] * ring.point(static_cast<int>(j)));
      }
      if (out) k.ring = r;
    }
    if (k.ring < 0) {
      plan.problems.push_back("chain of '" + body.segment(ch.segments.front()).name +
                              "': no ring outside its parent's tube");
      continue;
    }
    ringCentre(body, world, ch, k.ring, k.centre, k.radius);
    k.nearest = nearestOnTube(surfaces[p], k.centre, 0, surfaces[p].rings() - 1);
    candidates.push_back(k);
    plan.firstRing[c] = k.ring;
  }

  // A child that leaves through a capped end of its parent, alone, takes that end; the rest
  // leave through holes.
  std::vector<size_t> candidateOf;  // per junction
  for (const Candidate& k : candidates) {
    const ChainSurface& ps = surfaces[k.parent];
    const int m = ps.rings();
    auto alone = [&](bool atEnd) {
      int count = 0;
      for (const Candidate& o : candidates) {
        if (o.parent != k.parent) continue;
        if (atEnd ? o.nearest.x() > m - 2 : o.nearest.x() < 1) ++count;
      }
      return count == 1;
    };
    Junction j;
    j.parentChain = k.parent;
    j.childChain = k.child;
    j.branchSegment = k.branch;
    j.ring = k.ring;
    j.port.chain = k.parent;
    if (ps.closedEnd() && k.nearest.x() > m - 2 && alone(true) &&
        ps.points() == surfaces[k.child].points()) {
      j.port.kind = JunctionPort::End;
      j.port.u = m - 2;
      plan.lastRing[k.parent] = m - 2;
    } else if (ps.closedStart() && k.nearest.x() < 1 && alone(false) &&
               ps.points() == surfaces[k.child].points()) {
      j.port.kind = JunctionPort::Start;
      j.port.u = 1;
      plan.firstRing[k.parent] = 1;
    } else {
      j.port.kind = JunctionPort::Hole;
    }
    plan.junctions.push_back(j);
    candidateOf.push_back(&k - candidates.data());
  }

  // A hole around where the ring's centre is nearest the parent, as wide as the ring and the
  // fillet, clear of the parent's cuts and poles, within the room the other holes leave.
  // The mesher removes the cells a hole grown by 2 % touches; the cells next to a cut or a
  // pole stay.
  const double margin = 1.0 / (options.samples - 1) + 0.03, grow = 1.02;
  std::vector<Eigen::Vector2d> cap(plan.junctions.size(), Eigen::Vector2d(1e9, 1e9));
  auto sizeHole = [&](Junction& j, size_t index, const Eigen::Vector2d& nearest, double radius) {
    const ChainSurface& ps = surfaces[j.parentChain];
    j.port.u0 = nearest.x();
    j.port.v0 = nearest.y();
    const PatchSample x = ps.at(j.port.u0, j.port.v0);
    const double r = radius * (1 + options.fillet);
    const double lo = plan.firstRing[j.parentChain] + margin;
    const double hi = plan.lastRing[j.parentChain] - margin;
    if (hi - lo < 0.2) return false;
    const Eigen::Vector2d& c = cap[index];
    j.port.ru = std::min({r / std::max(x.du.norm(), 1e-9), (hi - lo) / (2 * grow), c.x()});
    j.port.rv = std::min({r / std::max(x.dv.norm(), 1e-9), 0.4 * ps.points(), c.y()});
    j.port.u0 = std::clamp(j.port.u0, lo + grow * j.port.ru, hi - grow * j.port.ru);
    return true;
  };
  for (size_t i = 0; i < plan.junctions.size(); ++i) {
    Junction& j = plan.junctions[i];
    if (j.port.kind != JunctionPort::Hole) continue;
    const Candidate& k = candidates[candidateOf[i]];
    if (!sizeHole(j, i, k.nearest, k.radius)) {
      plan.problems.push_back("no room for a hole in the parent of chain " +
                              std::to_string(j.childChain));
    }
  }

  for (Junction& a : plan.junctions) {
    for (Junction& b : plan.junctions) {
      if (&a >= &b || a.port.kind != JunctionPort::Hole || b.port.kind != JunctionPort::Hole ||
          a.parentChain != b.parentChain) {
        continue;
      }
      const double n = surfaces[a.parentChain].points();
      double dv = std::abs(a.port.v0 - b.port.v0);
      dv = std::min(dv, n - dv);
      const double du = std::abs(a.port.u0 - b.port.u0);
      // Shrink both across the direction that separates them until they leave a gap.
      const double gap = 2.0 / (options.samples - 1);
      const size_t ia = &a - plan.junctions.data(), ib = &b - plan.junctions.data();
      if (dv >= du) {
        const double room = (dv - gap) / 2;
        a.port.rv = std::min(a.port.rv, room);
        b.port.rv = std::min(b.port.rv, room);
        cap[ia].y() = std::min(cap[ia].y(), room);
        cap[ib].y() = std::min(cap[ib].y(), room);
      } else {
        const double room = (du - gap) / 2;
        a.port.ru = std::min(a.port.ru, room);
        b.port.ru = std::min(b.port.ru, room);
        cap[ia].x() = std::min(cap[ia].x(), room);
        cap[ib].x() = std::min(cap[ib].x(), room);
      }
    }
  }

  for (Junction& j : plan.junctions) {
    joined::SleeveSurfaces k{&surfaces[j.parentChain], &surfaces[j.childChain], &j};
    const int columns = surfaces[j.childChain].points() * (options.samples - 1);
    j.port.phase = j.port.kind == JunctionPort::Hole
                       ? bestPhase(k, j.port, columns, 72, 2 * M_PI)
                       : bestPhase(k, j.port, columns, columns, surfaces[j.parentChain].points());
  }
  return plan;
}

std::string describeJunction(const Body& body, const JoinPlan& plan, const Junction& j) {
  const Chain& child = plan.chains[j.childChain];
  const auto& ref = child.rings[j.ring];
  char buf[256];
  const JunctionPort& p = j.port;
  const std::string from = body.segment(plan.chains[j.parentChain].segments.back()).name;
  if (p.kind == JunctionPort::Hole) {
    std::snprintf(buf, sizeof buf, "hole at u %.2f v %.2f (%.2f x %.2f)", p.u0, p.v0, p.ru, p.rv);
  } else {
    std::snprintf(buf, sizeof buf, "%s of the tube cut at ring %.0f",
                  p.kind == JunctionPort::End ? "end" : "start", p.u);
  }
  return body.segment(child.segments.front()).name + " from " + from + ": " + buf + ", to " +
         body.segment(ref.segment).name + " ring " + std::to_string(ref.ring);
}

PatchSample evaluateSleeve(const Body& body, const std::vector<Eigen::Isometry3d>& world,
                           const JoinPlan& plan, const Junction& j, double s, double t,
                           const JoinOptions& options) {
  const ChainSurface parent(body, plan.chains[j.parentChain], world);
  const ChainSurface child(body, plan.chains[j.childChain], world);
  const joined::SleeveSurfaces k{&parent, &child, &j};
  return joined::sleeveAt(k, s, t, options.tangentScale);
}

}  // namespace human
