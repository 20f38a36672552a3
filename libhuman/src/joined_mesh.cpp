// The one closed mesh of the joined surface: trimmed tubes, holes zipped to their loops, and
// the sleeves between (docs/junctions.md).
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "human/compare.h"
#include "human/joined_surface.h"
#include "human/surface_checks.h"
#include "joined_internal.h"

namespace human {

namespace {

struct TubeGrid {
  int chain = 0, T = 0, n = 0, cols = 0;
  int rowBegin = 0, rowEnd = 0;  // kept rows [rowBegin, rowEnd]
  bool poleBegin = false, poleEnd = false;
  std::vector<int> rowStart;  // first vertex of each kept row
  std::vector<char> removed;  // per cell (row - rowBegin) * cols + col
  int vertex(int row, int col) const {
    const bool pole = (row == rowBegin && poleBegin) || (row == rowEnd && poleEnd);
    return rowStart[row - rowBegin] + (pole ? 0 : ((col % cols) + cols) % cols);
  }
  char& cell(int row, int col) {
    return removed[static_cast<size_t>(row - rowBegin) * cols + ((col % cols) + cols) % cols];
  }
};

class Builder {
 public:
  Builder(const Body& body, const JoinOptions& o) : body_(body), o_(o) {}

  JoinedSurface build() {
    world_ = body_.worldTransforms();
    out_.plan = planJunctions(body_, world_, o_);
    const JoinPlan& plan = out_.plan;
    for (const Chain& c : plan.chains) surfaces_.emplace_back(body_, c, world_);
    for (size_t c = 0; c < plan.chains.size(); ++c) grid(static_cast<int>(c));
    for (const Junction& j : plan.junctions) {
      if (j.port.kind == JunctionPort::Hole) markHole(j);
    }
    for (TubeGrid& g : grids_) tubeTriangles(g);
    tag(out_.triangleJunction.size(), -1, 0);
    for (const Junction& j : plan.junctions) sleeve(j);
    keptPoints();
    return std::move(out_);
  }

 private:
  int addVertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const Eigen::Vector2d& uv,
                int segment, int chain) {
    Mesh& m = out_.mesh;
    m.positions.push_back(p);
    m.normals.push_back(n);
    m.uv.push_back(uv);
    m.segment.push_back(segment);
    m.chainOfVertex.push_back(chain);
    return static_cast<int>(m.positions.size()) - 1;
  }

  void tag(size_t from, int junction, char kind) {
    const size_t n = out_.mesh.triangles.size();
    out_.triangleJunction.resize(n, -1);
    out_.triangleKind.resize(n, 0);
    for (size_t t = from; t < n; ++t) {
      out_.triangleJunction[t] = junction;
      out_.triangleKind[t] = kind;
    }
  }

  void grid(int c) {
    const ChainSurface& s = surfaces_[c];
    TubeGrid g;
    g.chain = c;
    g.T = o_.samples - 1;
    g.n = s.points();
    g.cols = g.n * g.T;
    g.rowBegin = out_.plan.firstRing[c] * g.T;
    g.rowEnd = out_.plan.lastRing[c] * g.T;
    g.poleBegin = g.rowBegin == 0 && s.closedStart();
    g.poleEnd = g.rowEnd == (s.rings() - 1) * g.T && s.closedEnd();
    for (int r = g.rowBegin; r <= g.rowEnd; ++r) {
      const double u = static_cast<double>(r) / g.T;
      const bool pole = (r == g.rowBegin && g.poleBegin) || (r == g.rowEnd && g.poleEnd);
      g.rowStart.push_back(static_cast<int>(out_.mesh.positions.size()));
      const int segment = s.segmentAt(u);
      if (pole) {
        // The pole's normal: the mean of the normals just off it.
        const double uu = u + (r == g.rowBegin ? 1e-4 : -1e-4);
        Eigen::Vector3d nsum = Eigen::Vector3d::Zero();
        for (int k = 0; k < g.cols; ++k) {
          nsum += s.normal(s.at(uu, static_cast<double>(k) / g.T));
        }
        addVertex(s.at(u, 0).position, nsum.normalized(), {u, 0}, segment, c);
        continue;
      }
      for (int k = 0; k < g.cols; ++k) {
        const double v = static_cast<double>(k) / g.T;
        const PatchSample x = s.at(u, v);
        addVertex(x.position, s.normal(x), {u, v}, segment, c);
      }
    }
    g.removed.assign(static_cast<size_t>(g.rowEnd - g.rowBegin) * g.cols, 0);
    grids_.push_back(std::move(g));
  }

  // Removes the cells a hole touches, keeps the removed set convex along rows and columns, and
  // zips the staircase around it to the hole's loop.
  void markHole(const Junction& j) {
    TubeGrid& g = grids_[j.parentChain];
    const JunctionPort& p = j.port;
    const double grow = 1.02;
    auto in = [&](int r, int k) {
      const double du = (static_cast<double>(r) / g.T - p.u0) / (p.ru * grow);
      const double dv = (static_cast<double>(k) / g.T - p.v0) / (p.rv * grow);
      return du * du + dv * dv < 1;
    };
    const int kc = static_cast<int>(std::lround(p.v0 * g.T));
    const int k0 = kc - g.cols / 2, k1 = kc + g.cols / 2;  // unwrapped columns
    std::map<int, std::pair<int, int>> rows;               // row -> [first, last] removed col
    for (int r = g.rowBegin; r < g.rowEnd; ++r) {
      for (int k = k0; k < k1; ++k) {
        if (in(r, k) || in(r + 1, k) || in(r, k + 1) || in(r + 1, k + 1)) {
          auto it = rows.find(r);
          if (it == rows.end()) {
            rows[r] = {k, k};
          } else {
            it->second.first = std::min(it->second.first, k);
            it->second.second = std::max(it->second.second, k);
          }
        }
      }
    }
    if (rows.empty()) throw std::logic_error("a hole removed no cell");
    // Columns convex too: a column's removed rows run without a gap (rows are already).
    for (int r = rows.begin()->first; r <= rows.rbegin()->first; ++r) {
      if (!rows.count(r)) rows[r] = rows[r - 1];
    }
    if (rows.begin()->first <= g.rowBegin || rows.rbegin()->first >= g.rowEnd - 1) {
      throw std::logic_error("a hole reaches the end of its tube");
    }
    // Directed boundary edges, counter-clockwise about the hole in (v, u).
    std::map<std::pair<int, int>, std::pair<int, int>> next;  // (row, col) -> (row, col)
    auto edge = [&](int r0, int c0, int r1, int c1) { next[{r0, c0}] = {r1, c1}; };
    const int top = rows.rbegin()->first + 1, bottom = rows.begin()->first;
    for (int r = bottom; r < top; ++r) {
      const auto [a, b] = rows[r];
      const int prevA = r > bottom ? rows[r - 1].first : b + 1;
      const int prevB = r > bottom ? rows[r - 1].second : a - 1;
      const int nextA = r + 1 < top ? rows[r + 1].first : b + 1;
      const int nextB = r + 1 < top ? rows[r + 1].second : a - 1;
      for (int k = a; k <= b; ++k) {
        g.cell(r, k) = 1;
        if (k < prevA || k > prevB) edge(r, k, r, k + 1);          // bottom side open
        if (k < nextA || k > nextB) edge(r + 1, k + 1, r + 1, k);  // top side open
      }
      edge(r, b + 1, r + 1, b + 1);  // right side
      edge(r + 1, a, r, a);          // left side
    }
    // Trace the loop from its lowest-left corner.
    std::vector<int> stair;
    std::vector<Eigen::Vector2d> stairAt;  // in the hole's frame: the ellipse is the unit circle
    std::pair<int, int> at = next.begin()->first;
    const std::pair<int, int> first = at;
    do {
      stair.push_back(g.vertex(at.first, at.second));
      // The angle about the centre, the ellipse taken as the unit circle.
      stairAt.emplace_back((static_cast<double>(at.second) / g.T - p.v0) / p.rv,
                           (static_cast<double>(at.first) / g.T - p.u0) / p.ru);
      const auto it = next.find(at);
      if (it == next.end()) throw std::logic_error("a hole's border does not close");
      at = it->second;
      if (stair.size() > next.size() + 1) throw std::logic_error("a hole's border does not close");
    } while (at != first);
    // The hole's loop: the sleeve's first row.
    const ChainSurface& ps = surfaces_[j.parentChain];
    const int K = surfaces_[j.childChain].points() * (o_.samples - 1);
    std::vector<int> loop;
    std::vector<Eigen::Vector2d> loopAt;
    for (int i = 0; i < K; ++i) {
      const double a = p.phase + 2 * M_PI * i / K;
      loopAt.emplace_back(std::cos(a), std::sin(a));
      const joined::PortPoint q = joined::portAt(ps, p, static_cast<double>(i) / K);
      loop.push_back(addVertex(q.position, q.normal, {q.u, q.v}, ps.segmentAt(q.u), j.parentChain));
    }
    const int index = static_cast<int>(&j - out_.plan.junctions.data());
    holeLoops_[index] = loop;
    const size_t from = out_.mesh.triangles.size();
    zip(stair, stairAt, loop, loopAt);
    tag(from, index, 1);
  }

  // Triangles between two loops about the origin of the plane they are given in, both
  // counter-clockwise, the outer one (a) first. Both start at their smallest angle; each step
  // adds the triangle on the next vertex of one loop: the one that is counter-clockwise and
  // holds no other vertex of the step, the shorter new diagonal when both are, else the one
  // whose next vertex comes first by angle.
  void zip(const std::vector<int>& a, const std::vector<Eigen::Vector2d>& pa,
           const std::vector<int>& b, const std::vector<Eigen::Vector2d>& pb) {
    auto start = [](const std::vector<Eigen::Vector2d>& p, std::vector<double>& angle) {
      const int n = static_cast<int>(p.size());
      int first = 0;
      std::vector<double> raw(n);
      for (int i = 0; i < n; ++i) {
        raw[i] = std::atan2(p[i].y(), p[i].x());
        if (raw[i] < 0) raw[i] += 2 * M_PI;
        if (raw[i] < raw[first]) first = i;
      }
      angle.resize(n + 1);
      for (int i = 0; i <= n; ++i) {
        angle[i] = raw[(first + i) % n];
        while (i > 0 && angle[i] < angle[i - 1]) angle[i] += 2 * M_PI;
      }
      return first;
    };
    std::vector<double> ua, ub;
    const int i0 = start(pa, ua), j0 = start(pb, ub);
    const int na = static_cast<int>(a.size()), nb = static_cast<int>(b.size());
    auto PA = [&](int k) { return pa[(i0 + k) % na]; };
    auto PB = [&](int k) { return pb[(j0 + k) % nb]; };
    auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
      return (p - o).x() * (q - o).y() - (p - o).y() * (q - o).x();
    };
    auto valid = [&](const Eigen::Vector2d& x, const Eigen::Vector2d& y, const Eigen::Vector2d& z,
                     const Eigen::Vector2d& other) {
      if (cross(x, y, z) <= 0) return false;
      const bool inside =
          cross(x, y, other) > 0 && cross(y, z, other) > 0 && cross(z, x, other) > 0;
      return !inside;
    };
    int i = 0, j = 0;
    while (i < na || j < nb) {
      bool advanceA;
      if (j >= nb) {
        advanceA = true;
      } else if (i >= na) {
        advanceA = false;
      } else {
        const bool okA = valid(PA(i), PA(i + 1), PB(j), PB(j + 1));
        const bool okB = valid(PA(i), PB(j + 1), PB(j), PA(i + 1));
        if (okA && okB) {
          advanceA = (PA(i + 1) - PB(j)).squaredNorm() <= (PA(i) - PB(j + 1)).squaredNorm();
        } else if (okA != okB) {
          advanceA = okA;
        } else {
          advanceA = ua[i + 1] <= ub[j + 1];
        }
      }
      if (advanceA) {
        out_.mesh.triangles.push_back({a[(i0 + i) % na], a[(i0 + i + 1) % na], b[(j0 + j) % nb]});
        ++i;
      } else {
        out_.mesh.triangles.push_back({a[(i0 + i) % na], b[(j0 + j + 1) % nb], b[(j0 + j) % nb]});
        ++j;
      }
    }
  }

  void tubeTriangles(TubeGrid& g) {
    for (int b = g.rowBegin / g.T; b < g.rowEnd / g.T; ++b) {
      for (int j = 0; j < g.n; ++j) {
        bool any = false;
        for (int r = b * g.T; r < (b + 1) * g.T && !any; ++r) {
          for (int k = j * g.T; k < (j + 1) * g.T && !any; ++k) any = !g.cell(r, k);
        }
        out_.patches += any;
      }
    }
    for (int r = g.rowBegin; r < g.rowEnd; ++r) {
      const bool poleA = r == g.rowBegin && g.poleBegin;
      const bool poleB = r + 1 == g.rowEnd && g.poleEnd;
      for (int k = 0; k < g.cols; ++k) {
        if (g.cell(r, k)) continue;
        const int a0 = g.vertex(r, k), a1 = g.vertex(r, k + 1);
        const int b0 = g.vertex(r + 1, k), b1 = g.vertex(r + 1, k + 1);
        if (!poleA) out_.mesh.triangles.push_back({a0, a1, b1});
        if (!poleB) out_.mesh.triangles.push_back({a0, b1, b0});
      }
    }
  }

  void sleeve(const Junction& j) {
    const joined::SleeveSurfaces k{&surfaces_[j.parentChain], &surfaces_[j.childChain], &j};
    const TubeGrid& child = grids_[j.childChain];
    const TubeGrid& parent = grids_[j.parentChain];
    const int K = child.cols, R = std::max(o_.sleeveRows, 1);
    std::vector<std::vector<int>> rows(R + 1);
    if (j.port.kind == JunctionPort::Hole) {
      rows[0] = holeLoops_.at(&j - out_.plan.junctions.data());
    } else {
      const int row = static_cast<int>(std::lround(j.port.u * parent.T));
      const int c0 = static_cast<int>(std::lround(j.port.phase * parent.T));
      const int step = j.port.kind == JunctionPort::End ? 1 : -1;
      for (int i = 0; i < K; ++i) rows[0].push_back(parent.vertex(row, c0 + step * i));
    }
    for (int i = 0; i < K; ++i) rows[R].push_back(child.vertex(child.rowBegin, i));
    out_.patches += child.n;
    const int parentSeg =
        k.parent->segmentAt(j.port.kind == JunctionPort::Hole ? j.port.u0 : j.port.u);
    const int childSeg = k.child->segmentAt(j.ring);
    for (int r = 1; r < R; ++r) {
      const double t = static_cast<double>(r) / R;
      for (int i = 0; i < K; ++i) {
        const double s = static_cast<double>(i) / K;
        const PatchSample x = joined::sleeveAt(k, s, t, o_.tangentScale);
        const Eigen::Vector3d nrm = x.dv.cross(x.du).normalized();
        rows[r].push_back(
            addVertex(x.position, nrm, {t, s}, t < 0.5 ? parentSeg : childSeg, j.childChain));
      }
    }
    const size_t from = out_.mesh.triangles.size();
    for (int r = 0; r < R; ++r) {
      for (int i = 0; i < K; ++i) {
        const int i1 = (i + 1) % K;
        const int a0 = rows[r][i], a1 = rows[r][i1], b0 = rows[r + 1][i], b1 = rows[r + 1][i1];
        out_.mesh.triangles.push_back({a0, a1, b1});
        out_.mesh.triangles.push_back({a0, b1, b0});
      }
    }
    tag(from, static_cast<int>(&j - out_.plan.junctions.data()), 2);
  }

  // The control points whose vertices the triangles use: the rest lie in a junction.
  void keptPoints() {
    std::vector<char> used(out_.mesh.positions.size(), 0);
    for (const auto& t : out_.mesh.triangles) used[t[0]] = used[t[1]] = used[t[2]] = 1;
    for (const TubeGrid& g : grids_) {
      const int m = surfaces_[g.chain].rings();
      std::vector<char> kept(static_cast<size_t>(m) * g.n, 0);
      for (int r = 0; r < m; ++r) {
        const int row = r * g.T;
        if (row < g.rowBegin || row > g.rowEnd) continue;
        for (int k = 0; k < g.n; ++k)
          kept[static_cast<size_t>(r) * g.n + k] = used[g.vertex(row, k * g.T)];
      }
      out_.keptPoints.push_back(std::move(kept));
    }
  }

  const Body& body_;
  JoinOptions o_;
  std::vector<Eigen::Isometry3d> world_;
  JoinedSurface out_;
  std::vector<ChainSurface> surfaces_;
  std::vector<TubeGrid> grids_;
  std::map<int, std::vector<int>> holeLoops_;
};

}  // namespace

JoinedSurface joinedSurface(const Body& body, const JoinOptions& options) {
  body.validate();
  return Builder(body, options).build();
}

double junctionSeamJumpDeg(const Body& body, const JoinPlan& plan, int samples,
                           const JoinOptions& options) {
  const std::vector<Eigen::Isometry3d> world = body.worldTransforms();
  std::vector<ChainSurface> surfaces;
  for (const Chain& c : plan.chains) surfaces.emplace_back(body, c, world);
  double worst = 0;
  for (const Junction& j : plan.junctions) {
    const joined::SleeveSurfaces k{&surfaces[j.parentChain], &surfaces[j.childChain], &j};
    const int n = surfaces[j.childChain].points() * (samples - 1);
    for (int i = 0; i < n; ++i) {
      const double s = static_cast<double>(i) / n;
      // Each side's normal as dv x du of its own parameters: the tube's, and the sleeve's with
      // s around and t across, which the construction orients the same way.
      const joined::PortPoint p = joined::portAt(*k.parent, j.port, s);
      const PatchSample a = k.parent->at(p.u, p.v);
      const PatchSample b = joined::sleeveAt(k, s, 0, options.tangentScale);
      const PatchSample c = joined::sleeveAt(k, s, 1, options.tangentScale);
      const PatchSample d = k.child->at(j.ring, surfaces[j.childChain].points() * s);
      worst = std::max(worst, normalAngleDeg(a, b));
      worst = std::max(worst, normalAngleDeg(c, d));
    }
  }
  return worst;
}

SurfaceReport checkJoinedSurface(const Body& body, const JoinedSurface& surface,
                                 const SurfaceCheckOptions& options) {
  SurfaceReport r = checkMesh(surface.mesh, body.size(), options);
  if (r.segments.empty()) r.segments.resize(body.size());
  std::vector<double> seam;
  r.seamNormalJumpDeg = seamNormalJumpDeg(body, options.seamSamples, &seam, &r.worstSeam);
  for (int s = 0; s < body.size(); ++s) r.segments[s].seamNormalJumpDeg = seam[s];
  JoinOptions o;
  o.samples = options.seamSamples;
  r.seamNormalJumpDeg =
      std::max(r.seamNormalJumpDeg, junctionSeamJumpDeg(body, surface.plan, o.samples, o));
  const TriangleDistance tree(surface.mesh);
  const std::vector<Eigen::Isometry3d> world = body.worldTransforms();
  r.controlPointDistance = 0;
  for (size_t c = 0; c < surface.plan.chains.size(); ++c) {
    const Chain& chain = surface.plan.chains[c];
    for (int i = surface.plan.firstRing[c]; i <= surface.plan.lastRing[c]; ++i) {
      const auto& ref = chain.rings[i];
      const Ring& ring = body.segment(ref.segment).rings[ref.ring];
      for (size_t j = 0; j < ring.points.size(); ++j) {
        if (!surface.keptPoints[c][i * ring.points.size() + j]) continue;
        const double d = tree.distance(world[ref.segment] * ring.point(static_cast<int>(j)));
        r.segments[ref.segment].controlPointDistance =
            std::max(r.segments[ref.segment].controlPointDistance, d);
        if (d > r.controlPointDistance) {
          r.controlPointDistance = d;
          r.worstControlPoint = {ref.segment, ref.ring, static_cast<int>(j), 0, 0};
        }
      }
    }
  }
  return r;
}

}  // namespace human
