#include "human/tessellate.h"

#include <algorithm>
#include <cmath>

#include "geometry_util.h"
#include "human/samples.h"

namespace human {

namespace {

// The phantom ring beyond a pole: the neighbouring ring turned half way round, so that each
// meridian runs on through the pole into the opposite one and the cap is smooth.
void poleNeighbour(const Eigen::Vector3d* ring, int n, double a, Eigen::Vector3d* out) {
  for (int j = 0; j < n; ++j) {
    if (n % 2 == 0) {
      out[j] = ring[(j + n / 2) % n];
    } else {
      const int h = (n - 1) / 2;
      out[j] = cardinalCurve(ring[(j + h - 1 + n) % n], ring[(j + h) % n], ring[(j + h + 1) % n],
                             ring[(j + h + 2) % n], 0.5, a);
    }
  }
}

bool isPoleRing(const Body& body, const Chain::RingRef& r) {
  return ringShape(body.segment(r.segment).rings[r.ring]) == RingShape::Pole;
}

}  // namespace

ChainTable chainTable(const Body& body, const Chain& chain,
                      const std::vector<Eigen::Isometry3d>& world) {
  ChainTable t;
  chainTable(body, chain, world, t);
  return t;
}

void chainTable(const Body& body, const Chain& chain, const std::vector<Eigen::Isometry3d>& world,
                ChainTable& t) {
  t.rings = static_cast<int>(chain.rings.size());
  const auto& r0 = chain.rings.front();
  t.points = static_cast<int>(body.segment(r0.segment).rings[r0.ring].points.size());
  const int m = t.rings, n = t.points;
  t.p.resize(static_cast<size_t>(m + 2) * n);
  t.segmentOfRing.resize(m + 2);
  for (int i = 0; i < m; ++i) {
    const auto& ref = chain.rings[i];
    const Ring& ring = body.segment(ref.segment).rings[ref.ring];
    const Eigen::Affine3d x = world[ref.segment] * ring.transform();
    for (int j = 0; j < n; ++j) {
      t.p[static_cast<size_t>(i + 1) * n + j] =
          x * Eigen::Vector3d(ring.points[j].x(), ring.points[j].y(), 0);
    }
    t.segmentOfRing[i + 1] = ref.segment;
  }
  t.closedStart = isPoleRing(body, chain.rings.front());
  t.closedEnd = isPoleRing(body, chain.rings.back());
  Eigen::Vector3d* first = &t.p[0];
  Eigen::Vector3d* last = &t.p[static_cast<size_t>(m + 1) * n];
  const Eigen::Vector3d* ring0 = &t.p[n];
  const Eigen::Vector3d* ring1 = &t.p[2 * n];
  const Eigen::Vector3d* ringM1 = &t.p[static_cast<size_t>(m) * n];
  const Eigen::Vector3d* ringM2 = &t.p[static_cast<size_t>(m - 1) * n];
  if (t.closedStart) {
    poleNeighbour(ring1, n, body.tension, first);
  } else {
    for (int j = 0; j < n; ++j) first[j] = 2 * ring0[j] - ring1[j];
  }
  if (t.closedEnd) {
    poleNeighbour(ringM2, n, body.tension, last);
  } else {
    for (int j = 0; j < n; ++j) last[j] = 2 * ringM1[j] - ringM2[j];
  }
  t.segmentOfRing[0] = t.segmentOfRing[1];
  t.segmentOfRing[m + 1] = t.segmentOfRing[m];
}

PatchControl extractPatch(const ChainTable& t, int i, int j) {
  PatchControl g;
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) g.g[a][b] = t.at(i - 1 + a, j - 1 + b);
  }
  return g;
}

// ---------------------------------------------------------------------------------------------
// Layout: chain c has m rings, hence m - 1 bands of n patches. With S samples an edge, the chain
// is a grid of R = (m - 1)(S - 1) + 1 rows by C = n (S - 1) columns (the last column wraps onto
// the first); a pole row is one vertex. Band b owns rows b(S-1)+1 .. (b+1)(S-1), band 0 also
// row 0, so every vertex is made by exactly one band and seams are never duplicated.

struct BandInfo {
  int chain = 0, band = 0;
  int owner = 0;                  // segment of the band's first ring: it moves with this one
  int firstSeg = 0, lastSeg = 0;  // positions in the chain's segment list that shape the band
  int rowBegin = 0, rowEnd = 0;   // owned rows [rowBegin, rowEnd)
  int vertexBegin = 0, vertexEnd = 0;
  int rigidMoves = 0;  // rigid transforms applied since the band was last evaluated
};

struct ChainInfo {
  Chain chain;
  int m = 0, n = 0, rows = 0, cols = 0;
  bool closedStart = false, closedEnd = false;
  std::vector<int> rowStart;  // first vertex of each row, plus one past the end
  std::vector<int> chainPos;  // position in chain.segments of each ring's segment
  int firstBand = 0;
};

struct SegmentSnapshot {
  std::vector<Ring> rings;
  std::vector<char> pole;  // whether each ring is a pole
  // The parameters of the local transform, to see cheaply whether it changed.
  Eigen::Vector3d pose, restOffset, restRotation;
  double parentLength = 0;
  Eigen::Isometry3d local;
  Eigen::Isometry3d world;
};

struct Tessellator::Impl {
  int samples;
  Mesh mesh;
  Stats stats;
  std::vector<ChainInfo> chains;
  std::vector<BandInfo> bands;
  std::vector<SegmentSnapshot> snap;
  std::vector<int> parents;
  double tension = 0;

  std::vector<std::pair<int, int>> written;  // vertex ranges the last build or update wrote

  // Notes a range of vertices written, joined with the previous one when they touch.
  void wrote(int begin, int end) {
    if (begin >= end) return;
    if (!written.empty() && written.back().second == begin) {
      written.back().second = end;
    } else {
      written.emplace_back(begin, end);
    }
  }

  // Re-evaluates the bands whose rings changed or whose segments moved relative to each other,
  // moves the rest rigidly.
  const Mesh& apply(Tessellator& self, const Body& body,
                    const std::vector<std::vector<char>>& ringChanged,
                    const std::vector<char>& localChanged);
  bool built = false;
  // Basis weights at the sample parameters, shared by every patch (SoA for vectorisation).
  std::vector<double> w[4], dw[4];
  std::vector<Eigen::Vector3d> qbuf, dqbuf;  // scratch rows for evaluate()
  // Scratch of update() and apply(), kept so that an event allocates nothing.
  std::vector<std::vector<char>> ringChangedBuf;
  std::vector<char> localChangedBuf;
  std::vector<Eigen::Isometry3d> worldBuf;
  ChainTable tableBuf;

  explicit Impl(int s) : samples(s) {
    for (int k = 0; k < 4; ++k) {
      w[k].resize(s);
      dw[k].resize(s);
    }
  }

  void setWeights(double a) {
    for (int i = 0; i < samples; ++i) {
      const double t = static_cast<double>(i) / (samples - 1);
      const Eigen::Vector4d c = cardinalWeights(t, a), d = cardinalDerivativeWeights(t, a);
      for (int k = 0; k < 4; ++k) {
        w[k][i] = c[k];
        dw[k][i] = d[k];
      }
    }
  }

  bool sameTopology(const Body& body) const {
    if (!built || body.tension != tension || body.size() != static_cast<int>(parents.size())) {
      return false;
    }
    for (int i = 0; i < body.size(); ++i) {
      const Segment& s = body.segment(i);
      if (s.parent != parents[i] || s.rings.size() != snap[i].rings.size()) return false;
      for (size_t r = 0; r < s.rings.size(); ++r) {
        if (s.rings[r].points.size() != snap[i].rings[r].points.size()) return false;
      }
    }
    return true;
  }

  // A ring turning into a pole, or back, changes the mesh's topology.
  bool samePoles(const Body& body) const {
    for (int i = 0; i < body.size(); ++i) {
      for (size_t r = 0; r < body.segment(i).rings.size(); ++r) {
        if ((ringShape(body.segment(i).rings[r]) == RingShape::Pole) != (snap[i].pole[r] != 0)) {
          return false;
        }
      }
    }
    return true;
  }

  void layout(const Body& body) {
    chains.clear();
    bands.clear();
    const int S = samples;
    int vertex = 0;
    std::vector<Chain> cs = body.chains();
    for (size_t c = 0; c < cs.size(); ++c) {
      ChainInfo ci;
      ci.chain = cs[c];
      ci.m = static_cast<int>(ci.chain.rings.size());
      const auto& r0 = ci.chain.rings.front();
      ci.n = static_cast<int>(body.segment(r0.segment).rings[r0.ring].points.size());
      ci.rows = (ci.m - 1) * (S - 1) + 1;
      ci.cols = ci.n * (S - 1);
      ci.closedStart = isPoleRing(body, ci.chain.rings.front());
      ci.closedEnd = isPoleRing(body, ci.chain.rings.back());
      ci.rowStart.resize(ci.rows + 1);
      for (int r = 0; r < ci.rows; ++r) {
        ci.rowStart[r] = vertex;
        const bool pole = (r == 0 && ci.closedStart) || (r == ci.rows - 1 && ci.closedEnd);
        vertex += pole ? 1 : ci.cols;
      }
      ci.rowStart[ci.rows] = vertex;
      for (const auto& ref : ci.chain.rings) {
        const auto it = std::find(ci.chain.segments.begin(), ci.chain.segments.end(), ref.segment);
        ci.chainPos.push_back(static_cast<int>(it - ci.chain.segments.begin()));
      }
      ci.firstBand = static_cast<int>(bands.size());
      for (int b = 0; b + 1 < ci.m; ++b) {
        BandInfo bi;
        bi.chain = static_cast<int>(c);
        bi.band = b;
        bi.owner = ci.chain.rings[b].segment;
        bi.firstSeg = ci.chainPos[std::max(b - 1, 0)];
        bi.lastSeg = ci.chainPos[std::min(b + 2, ci.m - 1)];
        bi.rowBegin = b == 0 ? 0 : b * (S - 1) + 1;
        bi.rowEnd = (b + 1) * (S - 1) + 1;
        bi.vertexBegin = ci.rowStart[bi.rowBegin];
        bi.vertexEnd = ci.rowStart[bi.rowEnd];
        bands.push_back(bi);
      }
      chains.push_back(std::move(ci));
    }
    mesh = Mesh();
    mesh.positions.resize(vertex);
    mesh.normals.resize(vertex);
    mesh.uv.resize(vertex);
    mesh.segment.resize(vertex);
    mesh.chainOfVertex.resize(vertex);
    for (size_t c = 0; c < chains.size(); ++c) triangulate(chains[c], static_cast<int>(c));
    for (const BandInfo& bi : bands) attributes(chains[bi.chain], bi);
  }

  void triangulate(const ChainInfo& ci, int c) {
    const int C = ci.cols;
    for (int v = ci.rowStart[0]; v < ci.rowStart[ci.rows]; ++v) mesh.chainOfVertex[v] = c;
    for (int r = 0; r + 1 < ci.rows; ++r) {
      const bool poleA = r == 0 && ci.closedStart;
      const bool poleB = r + 1 == ci.rows - 1 && ci.closedEnd;
      for (int k = 0; k < C; ++k) {
        const int k1 = (k + 1) % C;
        const int a0 = ci.rowStart[r] + (poleA ? 0 : k), a1 = ci.rowStart[r] + (poleA ? 0 : k1);
        const int b0 = ci.rowStart[r + 1] + (poleB ? 0 : k);
        const int b1 = ci.rowStart[r + 1] + (poleB ? 0 : k1);
        if (!poleA) mesh.triangles.push_back({a0, a1, b1});
        if (!poleB) mesh.triangles.push_back({a0, b1, b0});
      }
    }
  }

  void keepLocal(const Body& body, int i) {
    const Segment& s = body.segment(i);
    snap[i].local = body.localTransform(i);
    snap[i].pose = s.pose;
    snap[i].restOffset = s.restOffset;
    snap[i].restRotation = s.restRotation;
    snap[i].parentLength = s.parent >= 0 ? body.segment(s.parent).length : 0;
  }

  bool sameLocal(const Body& body, int i) const {
    const Segment& s = body.segment(i);
    const SegmentSnapshot& o = snap[i];
    return s.pose == o.pose && s.restOffset == o.restOffset && s.restRotation == o.restRotation &&
           (s.parent >= 0 ? body.segment(s.parent).length : 0) == o.parentLength;
  }

  void snapshot(const Body& body, const std::vector<Eigen::Isometry3d>& world) {
    snap.resize(body.size());
    parents.resize(body.size());
    for (int i = 0; i < body.size(); ++i) {
      snap[i].rings = body.segment(i).rings;
      snap[i].pole.resize(snap[i].rings.size());
      for (size_t r = 0; r < snap[i].rings.size(); ++r) {
        snap[i].pole[r] = ringShape(snap[i].rings[r]) == RingShape::Pole;
      }
      keepLocal(body, i);
      snap[i].world = world[i];
      parents[i] = body.segment(i).parent;
    }
    tension = body.tension;
  }

  // Parameters and segment ids of the vertices a band owns; they change only with the layout.
  void attributes(const ChainInfo& ci, const BandInfo& bi) {
    const int T = samples - 1, b = bi.band;
    for (int r = bi.rowBegin; r < bi.rowEnd; ++r) {
      const double s = static_cast<double>(r - b * T) / T;
      const int segmentId = ci.chain.rings[b + (s <= 0.5 ? 0 : 1)].segment;
      const int v0 = ci.rowStart[r], count = ci.rowStart[r + 1] - v0;
      for (int k = 0; k < count; ++k) {
        mesh.uv[v0 + k] = Eigen::Vector2d(b + s, count == 1 ? 0.0 : static_cast<double>(k) / T);
        mesh.segment[v0 + k] = segmentId;
      }
    }
  }

  // One row of samples across all n patches of a band: q and dq are the ring curve at this s
  // and its s-derivative, at the n points. T is the number of samples a patch edge owns; the
  // compile-time version lets the compiler keep each quantity in one vector register.
  template <int kT>
  void row(int T, int n, const Eigen::Vector3d* q, const Eigen::Vector3d* dq, int v0) {
    if constexpr (kT > 0) T = kT;
    for (int j = 0; j < n; ++j) {
      const int j0 = (j - 1 + n) % n, j2 = (j + 1) % n, j3 = (j + 2) % n;
      const Eigen::Vector3d &q0 = q[j0], &q1 = q[j], &q2 = q[j2], &q3 = q[j3];
      const Eigen::Vector3d &d0 = dq[j0], &d1 = dq[j], &d2 = dq[j2], &d3 = dq[j3];
      double px[64], py[64], pz[64], nx[64], ny[64], nz[64];
      for (int k = 0; k < T; ++k) {
        const double a0 = w[0][k], a1 = w[1][k], a2 = w[2][k], a3 = w[3][k];
        const double e0 = dw[0][k], e1 = dw[1][k], e2 = dw[2][k], e3 = dw[3][k];
        px[k] = a0 * q0.x() + a1 * q1.x() + a2 * q2.x() + a3 * q3.x();
        py[k] = a0 * q0.y() + a1 * q1.y() + a2 * q2.y() + a3 * q3.y();
        pz[k] = a0 * q0.z() + a1 * q1.z() + a2 * q2.z() + a3 * q3.z();
        const double sx = a0 * d0.x() + a1 * d1.x() + a2 * d2.x() + a3 * d3.x();
        const double sy = a0 * d0.y() + a1 * d1.y() + a2 * d2.y() + a3 * d3.y();
        const double sz = a0 * d0.z() + a1 * d1.z() + a2 * d2.z() + a3 * d3.z();
        const double tx = e0 * q0.x() + e1 * q1.x() + e2 * q2.x() + e3 * q3.x();
        const double ty = e0 * q0.y() + e1 * q1.y() + e2 * q2.y() + e3 * q3.y();
        const double tz = e0 * q0.z() + e1 * q1.z() + e2 * q2.z() + e3 * q3.z();
        // Outward normal = dp/dv x dp/du (v around the ring, u along the chain).
        const double cx = ty * sz - tz * sy, cy = tz * sx - tx * sz, cz = tx * sy - ty * sx;
        const double len2 = cx * cx + cy * cy + cz * cz;
        // A ring pinched to a point mid-chain has no tangent plane: keep the normal finite.
        const bool ok = len2 > 0;
        const double inv = ok ? 1 / std::sqrt(ok ? len2 : 1) : 0;
        nx[k] = cx * inv;
        ny[k] = cy * inv;
        nz[k] = ok ? cz * inv : 1;
      }
      Eigen::Vector3d* pos = mesh.positions.data() + v0 + j * T;
      Eigen::Vector3d* nor = mesh.normals.data() + v0 + j * T;
      for (int k = 0; k < T; ++k) {
        pos[k] = Eigen::Vector3d(px[k], py[k], pz[k]);
        nor[k] = Eigen::Vector3d(nx[k], ny[k], nz[k]);
      }
    }
  }

  // Evaluates positions and normals of the rows one band owns, in world coordinates.
  void evaluate(const ChainInfo& ci, const ChainTable& t, const BandInfo& bi) {
    const int n = ci.n, T = samples - 1, b = bi.band;
    qbuf.resize(n);
    dqbuf.resize(n);
    Eigen::Vector3d *q = qbuf.data(), *dq = dqbuf.data();
    const Eigen::Vector3d *r0 = &t.at(b - 1, 0), *r1 = &t.at(b, 0), *r2 = &t.at(b + 1, 0),
                          *r3 = &t.at(b + 2, 0);
    for (int r = bi.rowBegin; r < bi.rowEnd; ++r) {
      const int si = r - b * T;  // sample index inside the band, 0..S-1
      const double ws[4] = {w[0][si], w[1][si], w[2][si], w[3][si]};
      const double dws[4] = {dw[0][si], dw[1][si], dw[2][si], dw[3][si]};
      // Collapse the four rings along the chain first (the patch is separable).
      for (int j = 0; j < n; ++j) {
        q[j] = ws[0] * r0[j] + ws[1] * r1[j] + ws[2] * r2[j] + ws[3] * r3[j];
        dq[j] = dws[0] * r0[j] + dws[1] * r1[j] + dws[2] * r2[j] + dws[3] * r3[j];
      }
      const int v0 = ci.rowStart[r];
      if (ci.rowStart[r + 1] - v0 == 1) {
        pole(r == 0, n, T, q, dq, v0);
      } else if (T == 8) {
        row<8>(T, n, q, dq, v0);
      } else if (T == 4) {
        row<4>(T, n, q, dq, v0);
      } else {
        row<0>(T, n, q, dq, v0);
      }
    }
  }

  // A pole row is one vertex; its normal is the axis about which the meridians' tangents turn.
  void pole(bool start, int n, int T, const Eigen::Vector3d* q, const Eigen::Vector3d* dq, int v0) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), prev = Eigen::Vector3d::Zero();
    Eigen::Vector3d firstTangent = Eigen::Vector3d::Zero();
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d &d0 = dq[(j - 1 + n) % n], &d1 = dq[j], &d2 = dq[(j + 1) % n],
                            &d3 = dq[(j + 2) % n];
      for (int k = 0; k < T; ++k) {
        const Eigen::Vector3d ps = w[0][k] * d0 + w[1][k] * d1 + w[2][k] * d2 + w[3][k] * d3;
        if (j == 0 && k == 0) {
          firstTangent = ps;
        } else {
          sum += prev.cross(ps);
        }
        prev = ps;
      }
    }
    sum += prev.cross(firstTangent);
    if (start) sum = -sum;  // at the start the meridians leave the pole
    const double len = sum.norm();
    mesh.positions[v0] = q[0];
    mesh.normals[v0] = len > 0 ? Eigen::Vector3d(sum / len) : Eigen::Vector3d::UnitZ();
  }

  void transformBand(const BandInfo& bi, const Eigen::Isometry3d& d) {
    // Flat loops over x, y, z triples vectorise better than Vector3d products.
    const Eigen::Matrix3d r = d.linear();
    const Eigen::Vector3d t = d.translation();
    const double r00 = r(0, 0), r01 = r(0, 1), r02 = r(0, 2), r10 = r(1, 0), r11 = r(1, 1),
                 r12 = r(1, 2), r20 = r(2, 0), r21 = r(2, 1), r22 = r(2, 2);
    const double t0 = t.x(), t1 = t.y(), t2 = t.z();
    double* p = mesh.positions[bi.vertexBegin].data();
    double* n = mesh.normals[bi.vertexBegin].data();
    const int count = bi.vertexEnd - bi.vertexBegin;
    for (int v = 0; v < count; ++v, p += 3) {
      const double x = p[0], y = p[1], z = p[2];
      p[0] = r00 * x + r01 * y + r02 * z + t0;
      p[1] = r10 * x + r11 * y + r12 * z + t1;
      p[2] = r20 * x + r21 * y + r22 * z + t2;
    }
    for (int v = 0; v < count; ++v, n += 3) {
      const double x = n[0], y = n[1], z = n[2];
      n[0] = r00 * x + r01 * y + r02 * z;
      n[1] = r10 * x + r11 * y + r12 * z;
      n[2] = r20 * x + r21 * y + r22 * z;
    }
  }
};

Tessellator::Tessellator(int samples) {
  if (samples < kMinSamples || samples > kMaxSamples) {
    throw std::invalid_argument("samples per patch edge must be between " +
                                std::to_string(kMinSamples) + " and " +
                                std::to_string(kMaxSamples));
  }
  impl_ = std::make_unique<Impl>(samples);
}

Tessellator::~Tessellator() = default;

const Mesh& Tessellator::mesh() const { return impl_->mesh; }
const Tessellator::Stats& Tessellator::stats() const { return impl_->stats; }
const std::vector<std::pair<int, int>>& Tessellator::written() const { return impl_->written; }
int Tessellator::samples() const { return impl_->samples; }

const Mesh& Tessellator::build(const Body& body) {
  body.validate();
  Impl& d = *impl_;
  // Keep the layout (and the memory of the mesh) while the topology stays the same.
  if (!d.sameTopology(body) || !d.samePoles(body)) {
    d.setWeights(body.tension);
    d.layout(body);
  }
  const std::vector<Eigen::Isometry3d> world = body.worldTransforms();
  d.stats = Stats();
  d.stats.full = true;
  d.written.assign(1, {0, static_cast<int>(d.mesh.positions.size())});
  for (size_t c = 0; c < d.chains.size(); ++c) {
    const ChainInfo& ci = d.chains[c];
    const ChainTable t = chainTable(body, ci.chain, world);
    for (int b = 0; b + 1 < ci.m; ++b) {
      BandInfo& bi = d.bands[ci.firstBand + b];
      d.evaluate(ci, t, bi);
      bi.rigidMoves = 0;
      d.stats.patchesEvaluated += ci.n;
    }
  }
  d.stats.patchesTotal = d.stats.patchesEvaluated;
  d.snapshot(body, world);
  d.built = true;
  return d.mesh;
}

const Mesh& Tessellator::update(const Body& body) {
  Impl& d = *impl_;
  if (!d.built || !d.sameTopology(body)) return build(body);
  const int count = body.size();
  // Check only what changed since the last build: the rest was valid then.
  std::vector<std::vector<char>>& ringChanged = d.ringChangedBuf;
  std::vector<char>& localChanged = d.localChangedBuf;
  ringChanged.resize(count);
  localChanged.assign(count, 0);
  for (int i = 0; i < count; ++i) {
    const Segment& s = body.segment(i);
    ringChanged[i].resize(s.rings.size());
    for (size_t r = 0; r < s.rings.size(); ++r) {
      const Ring &a = s.rings[r], &o = d.snap[i].rings[r];
      ringChanged[i][r] = a.tz != o.tz || a.tilt != o.tilt || a.twist != o.twist || a.sx != o.sx ||
                          a.sy != o.sy || a.points != o.points;
    }
    localChanged[i] = !d.sameLocal(body, i);
  }
  return d.apply(*this, body, ringChanged, localChanged);
}

const Mesh& Tessellator::update(const Body& body, const BodyChange& change) {
  Impl& d = *impl_;
  if (!d.built || change.rebuild() || static_cast<int>(d.snap.size()) != body.size()) {
    return build(body);
  }
  const int count = body.size();
  std::vector<std::vector<char>>& ringChanged = d.ringChangedBuf;
  std::vector<char>& localChanged = d.localChangedBuf;
  ringChanged.resize(count);
  localChanged.assign(count, 0);
  for (int i = 0; i < count; ++i) {
    const Segment& s = body.segment(i);
    if (s.rings.size() != d.snap[i].rings.size()) return build(body);
    ringChanged[i].assign(s.rings.size(), 0);
    if (change.segmentShaped(i)) {
      for (size_t r = 0; r < s.rings.size(); ++r) {
        ringChanged[i][r] = change.ringShaped(i, static_cast<int>(r));
        if (ringChanged[i][r] && s.rings[r].points.size() != d.snap[i].rings[r].points.size()) {
          return build(body);
        }
      }
    }
    // A length changes the children's placement; the record names them too.
    localChanged[i] = change.wasPlaced(i);
  }
  return d.apply(*this, body, ringChanged, localChanged);
}

const Mesh& Tessellator::Impl::apply(Tessellator& self, const Body& body,
                                     const std::vector<std::vector<char>>& ringChanged,
                                     const std::vector<char>& localChanged) {
  Impl& d = *this;
  const int count = body.size();
  for (int i = 0; i < count; ++i) {
    for (size_t r = 0; r < ringChanged[i].size(); ++r) {
      if (!ringChanged[i][r]) continue;
      body.validateRing(i, static_cast<int>(r));
      const bool pole = ringShape(body.segment(i).rings[r]) == RingShape::Pole;
      if (pole != (d.snap[i].pole[r] != 0)) return self.build(body);
    }
  }
  std::vector<Eigen::Isometry3d>& world = d.worldBuf;
  world.resize(count);
  for (int i = 0; i < count; ++i) {
    const Eigen::Isometry3d local = localChanged[i] ? body.localTransform(i) : d.snap[i].local;
    if (localChanged[i] && !local.matrix().allFinite()) body.validate();  // throws, naming it
    const int p = body.segment(i).parent;
    world[i] = (p < 0 ? body.root : world[p]) * local;
  }
  if (!body.root.matrix().allFinite()) body.validate();
  // A band stays rigid when neither the shape nor the relative placement of the segments that
  // shape it changed; then only its owner's motion is applied to what it made before.
  constexpr int kMaxRigidMoves = 256;  // re-evaluate now and then so rounding cannot build up
  d.stats = Stats();
  d.written.clear();
  for (size_t c = 0; c < d.chains.size(); ++c) {
    const ChainInfo& ci = d.chains[c];
    bool table = false;  // d.tableBuf holds this chain's table
    for (int b = 0; b + 1 < ci.m; ++b) {
      BandInfo& bi = d.bands[ci.firstBand + b];
      // The band's patches use rings b-1..b+2; the phantom rings beyond the ends come from the
      // two end rings, which this range already holds.
      bool dirty = bi.rigidMoves >= kMaxRigidMoves;
      for (int r = std::max(b - 1, 0); r <= std::min(b + 2, ci.m - 1) && !dirty; ++r) {
        dirty = ringChanged[ci.chain.rings[r].segment][ci.chain.rings[r].ring];
      }
      for (int p = bi.firstSeg + 1; p <= bi.lastSeg && !dirty; ++p) {
        dirty = localChanged[ci.chain.segments[p]];
      }
      d.stats.patchesTotal += ci.n;
      if (dirty) {
        if (!table) chainTable(body, ci.chain, world, d.tableBuf);
        table = true;
        d.evaluate(ci, d.tableBuf, bi);
        bi.rigidMoves = 0;
        d.stats.patchesEvaluated += ci.n;
        d.wrote(bi.vertexBegin, bi.vertexEnd);
      } else if (!(world[bi.owner].matrix() == d.snap[bi.owner].world.matrix())) {
        d.transformBand(bi, world[bi.owner] * d.snap[bi.owner].world.inverse());
        ++bi.rigidMoves;
        d.stats.patchesTransformed += ci.n;
        d.wrote(bi.vertexBegin, bi.vertexEnd);
      }
    }
  }
  for (int i = 0; i < count; ++i) {
    SegmentSnapshot& o = d.snap[i];
    for (size_t r = 0; r < ringChanged[i].size(); ++r) {
      if (!ringChanged[i][r]) continue;
      o.rings[r] = body.segment(i).rings[r];
      o.pole[r] = ringShape(o.rings[r]) == RingShape::Pole;
    }
    if (localChanged[i]) d.keepLocal(body, i);
    o.world = world[i];
  }
  return d.mesh;
}

}  // namespace human
