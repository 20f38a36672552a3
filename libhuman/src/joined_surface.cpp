// Junction planning and sleeve evaluation of the one closed surface (docs/junctions.md).
#include "human/joined_surface.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "geometry_util.h"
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

namespace {

// The cardinal basis of thesis 4.1 at t, and its derivative: [t^3 t^2 t 1] M(a), written out.
void cardinalAt(double t, double a, double w[4], double d[4]) {
  const double t2 = t * t, t3 = t2 * t;
  w[0] = -a * t3 + 2 * a * t2 - a * t;
  w[1] = (2 - a) * t3 + (a - 3) * t2 + 1;
  w[2] = (a - 2) * t3 + (3 - 2 * a) * t2 + a * t;
  w[3] = a * t3 - a * t2;
  d[0] = -3 * a * t2 + 4 * a * t - a;
  d[1] = 3 * (2 - a) * t2 + 2 * (a - 3) * t;
  d[2] = 3 * (a - 2) * t2 + 2 * (3 - 2 * a) * t + a;
  d[3] = 3 * a * t2 - 2 * a * t;
}

}  // namespace

PatchSample ChainSurface::at(double u, double v) const {
  const int i = std::clamp(static_cast<int>(std::floor(u)), 0, m_ - 2);
  const double fu = u - i;
  double vv = std::fmod(v, static_cast<double>(n_));
  if (vv < 0) vv += n_;
  int j = static_cast<int>(std::floor(vv));
  if (j >= n_) j = n_ - 1;
  const double fv = vv - j;
  double wu[4], du[4], wv[4], dv[4];
  cardinalAt(fu, tension_, wu, du);
  cardinalAt(fv, tension_, wv, dv);
  int col[4];
  for (int b = 0; b < 4; ++b) col[b] = ((j - 1 + b) % n_ + n_) % n_;
  PatchSample s{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (int a = 0; a < 4; ++a) {
    const Eigen::Vector3d* row = &p_[static_cast<size_t>(i + a) * n_];  // ring i - 1 + a
    Eigen::Vector3d q = Eigen::Vector3d::Zero(), dq = Eigen::Vector3d::Zero();
    for (int b = 0; b < 4; ++b) {
      q += wv[b] * row[col[b]];
      dq += dv[b] * row[col[b]];
    }
    s.position += wu[a] * q;
    s.du += du[a] * q;
    s.dv += wu[a] * dq;
  }
  return s;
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

SleeveColumn sleeveColumn(const SleeveSurfaces& k, double s, double scale) {
  const PortPoint a = portAt(*k.parent, k.junction->port, s);
  const PortPoint b = ringAt(*k.child, k.junction->ring, s);
  const Fields f = fields(a, b, scale);
  // The tangent fields' s-derivatives, by central differences of the analytic fields.
  const double h = 1e-5;
  const Fields f1 = fieldsAt(k, s + h, scale), f0 = fieldsAt(k, s - h, scale);
  return {a.position,
          b.position,
          f.tp,
          f.tc,
          a.tangent,
          b.tangent,
          (f1.tp - f0.tp) / (2 * h),
          (f1.tc - f0.tc) / (2 * h)};
}

PatchSample sleevePoint(const SleeveColumn& c, double t) {
  const double t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h01 = -2 * t3 + 3 * t2, h10 = t3 - 2 * t2 + t,
               h11 = t3 - t2;
  const double d00 = 6 * t2 - 6 * t, d01 = -6 * t2 + 6 * t, d10 = 3 * t2 - 4 * t + 1,
               d11 = 3 * t2 - 2 * t;
  PatchSample out;
  out.position = h00 * c.p + h01 * c.c + h10 * c.tp + h11 * c.tc;
  out.dv = h00 * c.dp + h01 * c.dc + h10 * c.dtp + h11 * c.dtc;  // around (s)
  out.du = d00 * c.p + d01 * c.c + d10 * c.tp + d11 * c.tc;      // across (t)
  return out;
}

PatchSample sleeveAt(const SleeveSurfaces& k, double s, double t, double scale) {
  return sleevePoint(sleeveColumn(k, s, scale), t);
}

TubeLayout::TubeLayout(const Body& body, const std::vector<Chain>& chains, int samples)
    : T(samples - 1) {
  int vertex = 0;
  for (const Chain& ch : chains) {
    C c;
    const auto& r0 = ch.rings.front();
    const int m = static_cast<int>(ch.rings.size());
    c.cols = static_cast<int>(body.segment(r0.segment).rings[r0.ring].points.size()) * T;
    c.rows = (m - 1) * T + 1;
    auto pole = [&](const Chain::RingRef& r) {
      return ringShape(body.segment(r.segment).rings[r.ring]) == RingShape::Pole;
    };
    c.closedStart = pole(ch.rings.front());
    c.closedEnd = pole(ch.rings.back());
    c.base = vertex;
    for (int r = 0; r < c.rows; ++r) {
      c.rowStart.push_back(vertex);
      vertex += poleRow(c, r) ? 1 : c.cols;
    }
    c.end = vertex;
    c_.push_back(std::move(c));
  }
}

bool TubeLayout::poleRow(const C& c, int row) const {
  return (row == 0 && c.closedStart) || (row == c.rows - 1 && c.closedEnd);
}

int TubeLayout::vertex(int chain, int row, int col) const {
  const C& c = c_[chain];
  return c.rowStart[row] + (poleRow(c, row) ? 0 : ((col % c.cols) + c.cols) % c.cols);
}

}  // namespace joined

namespace {

// The domain point of a tube nearest to q: its nearest tessellation vertex, then a finer
// search around it.
Eigen::Vector2d nearestOnTube(const ChainSurface& s, const joined::TubeLayout& layout, int chain,
                              const Mesh& tubes, const Eigen::Vector3d& q) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d at(0, 0);
  // Every second row and column: the finer search below spans a sample either way.
  for (int r = 0; r < layout.rows(chain); r += 2) {
    for (int k = 0; k < layout.cols(chain); k += 2) {
      const int v = layout.vertex(chain, r, k);
      const double d = (tubes.positions[v] - q).squaredNorm();
      if (d < best) {
        best = d;
        at = tubes.uv[v];
      }
      if (layout.poleRow(chain, r)) break;
    }
  }
  const Eigen::Vector2d c = at;
  const double h = 1.0 / layout.T, uMax = s.rings() - 1;
  for (int i = -4; i <= 4; ++i) {
    for (int k = -4; k <= 4; ++k) {
      const double u = std::clamp(c.x() + i * h / 4, 0.0, uMax), v = c.y() + k * h / 4;
      const double d = (s.at(u, v).position - q).squaredNorm();
      if (d < best) {
        best = d;
        at = {u, v};
      }
    }
  }
  // Gauss-Newton steps to the nearest point itself, so that it moves smoothly with q (a grid
  // search alone would jump from sample to sample as the body moves).
  for (int iteration = 0; iteration < 8; ++iteration) {
    const PatchSample x = s.at(at.x(), at.y());
    Eigen::Matrix2d jtj;
    jtj << x.du.dot(x.du), x.du.dot(x.dv), x.dv.dot(x.du), x.dv.dot(x.dv);
    const Eigen::Vector3d r = x.position - q;
    const Eigen::Vector2d g(x.du.dot(r), x.dv.dot(r));
    if (std::abs(jtj.determinant()) < 1e-30) break;
    Eigen::Vector2d step = -jtj.inverse() * g;
    // Stay near the seed: a step of more than a sample is not to be trusted.
    if (step.norm() > h) step *= h / step.norm();
    at += step;
    at.x() = std::clamp(at.x(), 0.0, uMax);
    if (step.norm() < 1e-12) break;
  }
  at.y() = std::fmod(at.y() + s.points(), static_cast<double>(s.points()));
  return at;
}

// Whether q lies inside a tube: behind the tube's outward normal at its nearest vertex.
bool insideTube(const joined::TubeLayout& layout, int chain, const Mesh& tubes,
                const Eigen::Vector3d& q) {
  double best = std::numeric_limits<double>::infinity();
  int at = 0;
  for (int r = 0; r < layout.rows(chain); r += 2) {
    for (int k = 0; k < layout.cols(chain); k += 2) {
      const int v = layout.vertex(chain, r, k);
      const double d = (tubes.positions[v] - q).squaredNorm();
      if (d < best) {
        best = d;
        at = v;
      }
      if (layout.poleRow(chain, r)) break;
    }
  }
  return (q - tubes.positions[at]).dot(tubes.normals[at]) < 0;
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

// The phase that pairs the port's loop with the child's ring with the least twist: `steps`
// phases a period apart / steps, each pairing the child's ring points with the port's loop
// sampled at the same spacing; with `smooth`, refined between the steps.
double bestPhase(const joined::SleeveSurfaces& k, JunctionPort port, int columns, int steps,
                 double period, bool smooth) {
  std::vector<Eigen::Vector3d> c(columns), p(steps);
  Eigen::Vector3d cm = Eigen::Vector3d::Zero(), pm = Eigen::Vector3d::Zero();
  for (int i = 0; i < columns; ++i) {
    c[i] = joined::ringAt(*k.child, k.junction->ring, static_cast<double>(i) / columns).position;
    cm += c[i] / columns;
  }
  // The loop at `steps` points from phase 0: phase q starts at point q, and the loop's point
  // for column i is then point q + i * steps / columns.
  port.phase = 0;
  for (int q = 0; q < steps; ++q) {
    p[q] = joined::portAt(*k.parent, port, static_cast<double>(q) / steps).position;
    pm += p[q] / steps;
  }
  const int stride = steps / columns;
  double best = std::numeric_limits<double>::infinity();
  int bestQ = 0;
  for (int q = 0; q < steps; ++q) {
    double e = 0;
    for (int i = 0; i < columns; ++i) {
      e += ((p[(q + i * stride) % steps] - pm) - (c[i] - cm)).squaredNorm();
    }
    if (e < best) {
      best = e;
      bestQ = q;
    }
  }
  // Between the best start and its neighbours, the minimum of the parabola through their three
  // errors: the phase then turns smoothly as the body moves, not a step at a time.
  auto error = [&](int q) {
    q = ((q % steps) + steps) % steps;
    double e = 0;
    for (int i = 0; i < columns; ++i) {
      e += ((p[(q + i * stride) % steps] - pm) - (c[i] - cm)).squaredNorm();
    }
    return e;
  };
  const double e0 = error(bestQ - 1), e1 = error(bestQ), e2 = error(bestQ + 1);
  const double curvature = e0 - 2 * e1 + e2;
  double offset = curvature > 1e-300 ? 0.5 * (e0 - e2) / curvature : 0;
  offset = std::clamp(offset, -0.5, 0.5);
  return period * (bestQ + (smooth ? offset : 0.0)) / steps;
}

}  // namespace

JoinPlan planJunctions(const Body& body, const std::vector<Eigen::Isometry3d>& world,
                       const JoinOptions& options) {
  Tessellator tess(options.samples);
  return joined::plan(body, world, options, tess.build(body), nullptr);
}

JoinPlan planJunctions(const Body& body, const std::vector<Eigen::Isometry3d>& world,
                       const JoinOptions& options, const Mesh& tubes) {
  return joined::plan(body, world, options, tubes, nullptr);
}

namespace joined {

JoinPlan plan(const Body& body, const std::vector<Eigen::Isometry3d>& world,
              const JoinOptions& options, const Mesh& tubes, const JoinPlan* previous) {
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
  const TubeLayout layout(body, plan.chains, options.samples);

  std::vector<Candidate> candidates;
  for (int c = 0; c < nc; ++c) {
    const int parentSeg = body.segment(plan.chains[c].segments.front()).parent;
    if (parentSeg < 0) continue;
    const int p = chainOf[parentSeg];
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
        out = !insideTube(layout, p, tubes, world[ref.segment] * ring.point(static_cast<int>(j)));
      }
      if (out) k.ring = r;
    }
    if (k.ring < 0) {
      plan.problems.push_back("chain of '" + body.segment(ch.segments.front()).name +
                              "': no ring outside its parent's tube");
      continue;
    }
    ringCentre(body, world, ch, k.ring, k.centre, k.radius);
    k.nearest = nearestOnTube(surfaces[p], layout, p, tubes, k.centre);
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
               ps.points() == surfaces[k.child].points() &&
               body.segment(plan.chains[k.parent].segments.front()).parent < 0) {
      // (A parent's start is free only on the root chain: any other chain is cut there where
      // it leaves its own parent.)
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
  std::vector<int> unsized;
  for (size_t i = 0; i < plan.junctions.size(); ++i) {
    Junction& j = plan.junctions[i];
    if (j.port.kind != JunctionPort::Hole) continue;
    const Candidate& k = candidates[candidateOf[i]];
    if (!sizeHole(j, i, k.nearest, k.radius)) unsized.push_back(static_cast<int>(i));
  }
  for (auto it = unsized.rbegin(); it != unsized.rend(); ++it) {
    dropJunction(body, plan, *it, "its parent's tube has no room for a hole");
    candidateOf.erase(candidateOf.begin() + *it);
    cap.erase(cap.begin() + *it);
  }

  // Two holes in one tube shrink across the direction that separates their centres until
  // they leave a gap of two samples; the room left is kept as a cap on each.
  const double gap = 2.0 / (options.samples - 1);
  auto separate = [&]() {
    std::vector<size_t> shrunk;
    for (size_t ia = 0; ia < plan.junctions.size(); ++ia) {
      for (size_t ib = ia + 1; ib < plan.junctions.size(); ++ib) {
        Junction &a = plan.junctions[ia], &b = plan.junctions[ib];
        if (a.port.kind != JunctionPort::Hole || b.port.kind != JunctionPort::Hole ||
            a.parentChain != b.parentChain) {
          continue;
        }
        const double n = surfaces[a.parentChain].points();
        double dv = std::abs(a.port.v0 - b.port.v0);
        dv = std::min(dv, n - dv);
        const double du = std::abs(a.port.u0 - b.port.u0);
        const bool alongV = dv >= du;
        const double room = std::max(((alongV ? dv : du) - gap) / (2 * grow), 0.02);
        for (const size_t i : {ia, ib}) {
          Junction& x = plan.junctions[i];
          double& r = alongV ? x.port.rv : x.port.ru;
          double& c = alongV ? cap[i].y() : cap[i].x();
          c = std::min(c, room);
          if (r > room) {
            r = room;
            shrunk.push_back(i);
          }
        }
      }
    }
    return shrunk;
  };
  separate();

  // Of the child's first rings outside its parent, the sleeve runs to the first one whose
  // sleeve neither folds nor crosses the child's tube (a child that runs along its parent
  // before it leaves it, as a clavicle over the torso, is cut where it has left), else to the
  // one with the fewest crossings.
  auto phaseOf = [&](Junction& j, int limit) {
    const joined::SleeveSurfaces k{&surfaces[j.parentChain], &surfaces[j.childChain], &j};
    const int columns = surfaces[j.childChain].points() * (options.samples - 1);
    j.port.phase = j.port.kind == JunctionPort::Hole
                       ? bestPhase(k, j.port, columns, 2 * columns, 2 * M_PI, true)
                       : bestPhase(k, j.port, columns, columns, surfaces[j.parentChain].points(),
                                   false);  // an end cut's loop starts at a sample of its row
    return joined::sleeveCrossings(k, layout, tubes, j.childChain, options.tangentScale, limit);
  };
  for (size_t i = 0; i < plan.junctions.size(); ++i) {
    Junction& j = plan.junctions[i];
    const int m = static_cast<int>(plan.chains[j.childChain].rings.size());
    Junction best = j;
    int fewest = std::numeric_limits<int>::max();
    // The ring the previous plan cut this child at is tried first: a surface made posture
    // after posture keeps its cut while that sleeve stays clear.
    std::vector<int> rings;
    if (previous) {
      for (const Junction& o : previous->junctions) {
        if (o.childChain == j.childChain && o.ring > j.ring && o.ring <= j.ring + 3 &&
            o.ring <= m - 3) {
          rings.push_back(o.ring);
        }
      }
    }
    for (int r = j.ring; r <= std::min(j.ring + 3, m - 3); ++r) {
      if (std::find(rings.begin(), rings.end(), r) == rings.end()) rings.push_back(r);
    }
    for (size_t c = 0; c < rings.size() && fewest > 0; ++c) {
      const int r = rings[c];
      Junction t = j;
      t.ring = r;
      if (t.port.kind == JunctionPort::Hole && r != j.ring) {
        Eigen::Vector3d centre;
        double radius;
        ringCentre(body, world, plan.chains[j.childChain], r, centre, radius);
        const Eigen::Vector2d nearest =
            nearestOnTube(surfaces[j.parentChain], layout, j.parentChain, tubes, centre);
        if (!sizeHole(t, i, nearest, radius)) continue;
      }
      const int crossings = phaseOf(t, fewest);
      if (crossings < fewest) {
        fewest = crossings;
        best = t;
      }
    }
    j = best;
    plan.firstRing[j.childChain] = j.ring;
  }
  // The chosen rings may have moved the holes: separate them again, and pair the loops of
  // those that shrank with their rings anew.
  for (const size_t i : separate()) phaseOf(plan.junctions[i], 0);
  return plan;
}

void dropJunction(const Body& body, JoinPlan& plan, int j, const std::string& why) {
  const Junction& x = plan.junctions[j];
  plan.problems.push_back(
      "chain of '" + body.segment(plan.chains[x.childChain].segments.front()).name + "': " + why);
  plan.firstRing[x.childChain] = 0;
  if (x.port.kind == JunctionPort::End) {
    plan.lastRing[x.parentChain] = static_cast<int>(plan.chains[x.parentChain].rings.size()) - 1;
  } else if (x.port.kind == JunctionPort::Start) {
    plan.firstRing[x.parentChain] = 0;
  }
  plan.junctions.erase(plan.junctions.begin() + j);
}

}  // namespace joined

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
