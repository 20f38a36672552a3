#include "human/grid.h"

#include <algorithm>

#include "geometry_util.h"
#include "human/basis.h"
#include "human/tessellate.h"

namespace human {
namespace {

// The cardinal weights of each sample along a span, shared by every curve.
struct SampleWeights {
  std::vector<Eigen::Vector4d> w;
  SampleWeights(int samples, double tension) : w(samples + 1) {
    for (int k = 0; k <= samples; ++k) {
      w[k] = cardinalWeights(static_cast<double>(k) / samples, tension);
    }
  }
  Eigen::Vector3d operator()(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c, const Eigen::Vector3d& d, int k) const {
    return w[k][0] * a + w[k][1] * b + w[k][2] * c + w[k][3] * d;
  }
};

bool shownIn(const std::vector<char>& show, int s) {
  return show.empty() || (s < static_cast<int>(show.size()) && show[s]);
}

// Where appendChain puts the curves of a chain: at the end of a GridCurves.
struct Append {
  GridCurves& g;
  int next() const { return static_cast<int>(g.points.size()); }
  void point(const Eigen::Vector3d& p) { g.points.push_back(p); }
  void curve(const GridCurves::Curve& c) { g.curves.push_back(c); }
};

// Or over the chain's own samples, in place, noting which curves changed; the layout must come
// out as it was (`same` says whether it did).
struct Overwrite {
  GridCurves& g;
  const GridCurves::ChainSpan& span;
  const std::vector<char>& moved;  // per segment: its placement changed
  int at = span.firstPoint, curveAt = span.firstCurve;
  bool same = true, changed = false;
  int next() const { return at; }
  void point(const Eigen::Vector3d& p) {
    if (at < span.firstPoint + span.pointCount) {
      Eigen::Vector3d& q = g.points[at];
      changed = changed || q != p;
      q = p;
    } else {
      same = false;
    }
    ++at;
  }
  void curve(const GridCurves::Curve& c) {
    if (curveAt < span.firstCurve + span.curveCount) {
      GridCurves::Curve& o = g.curves[curveAt];
      same = same && o.segment == c.segment && o.ring == c.ring && o.point == c.point &&
             o.first == c.first && o.count == c.count && o.closed == c.closed;
      o.changed = changed || moved[c.segment];
    } else {
      same = false;
    }
    ++curveAt;
    changed = false;
  }
  bool done() const {
    return same && at == span.firstPoint + span.pointCount &&
           curveAt == span.firstCurve + span.curveCount;
  }
};

// Appends the curves of one chain: its ring curves, then each segment's vertical curves.
template <class Out>
void appendChain(const Body& body, const Chain& chain, const ChainTable& t, int samples,
                 const SampleWeights& sample, const std::vector<char>& show, Out& out) {
  const int m = t.rings, n = t.points;
  for (int i = 0; i < m; ++i) {
    const Chain::RingRef& ref = chain.rings[i];
    if (!shownIn(show, ref.segment)) continue;
    if (ringShape(body.segment(ref.segment).rings[ref.ring]) == RingShape::Pole) continue;
    GridCurves::Curve c;
    c.segment = ref.segment;
    c.ring = ref.ring;
    c.first = out.next();
    c.closed = true;
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d &a = t.at(i, j - 1), &b = t.at(i, j), &d = t.at(i, j + 1),
                            &e = t.at(i, j + 2);
      for (int k = 0; k < samples; ++k) out.point(sample(a, b, d, e, k));
    }
    c.count = out.next() - c.first;
    out.curve(c);
  }

  // Spans [i, i+1] belong to the segment of ring i; a segment's spans are consecutive.
  for (int s : chain.segments) {
    if (!shownIn(show, s)) continue;
    int begin = -1, end = -1;
    for (int i = 0; i + 1 < m; ++i) {
      if (chain.rings[i].segment != s) continue;
      if (begin < 0) begin = i;
      end = i + 1;
    }
    if (begin < 0) continue;
    for (int j = 0; j < n; ++j) {
      GridCurves::Curve c;
      c.segment = s;
      c.point = j;
      c.first = out.next();
      for (int i = begin; i < end; ++i) {
        const int last = i + 1 == end ? samples : samples - 1;
        const Eigen::Vector3d &a = t.at(i - 1, j), &b = t.at(i, j), &d = t.at(i + 1, j),
                              &e = t.at(i + 2, j);
        for (int k = 0; k <= last; ++k) out.point(sample(a, b, d, e, k));
      }
      c.count = out.next() - c.first;
      out.curve(c);
    }
  }
}

bool anyShown(const Chain& chain, const std::vector<char>& show) {
  for (int s : chain.segments) {
    if (shownIn(show, s)) return true;
  }
  return false;
}

}  // namespace

GridCurves gridCurves(const Body& body, int samples, const std::vector<char>& show) {
  return gridCurves(body, body.worldTransforms(), samples, show);
}

GridCurves gridCurves(const Body& body, const std::vector<Eigen::Isometry3d>& world, int samples,
                      const std::vector<char>& show) {
  GridCurves g;
  g.samples = std::max(samples, 1);
  g.show = show;
  const SampleWeights sample(g.samples, body.tension);
  for (Chain& chain : body.chains()) {
    if (!anyShown(chain, show)) continue;
    GridCurves::ChainSpan span;
    span.firstPoint = static_cast<int>(g.points.size());
    span.firstCurve = static_cast<int>(g.curves.size());
    Append out{g};
    appendChain(body, chain, chainTable(body, chain, world), g.samples, sample, show, out);
    span.pointCount = static_cast<int>(g.points.size()) - span.firstPoint;
    span.curveCount = static_cast<int>(g.curves.size()) - span.firstCurve;
    span.chain = std::move(chain);
    g.chains.push_back(std::move(span));
  }
  return g;
}

bool updateGridCurves(const Body& body, const std::vector<Eigen::Isometry3d>& world,
                      const BodyChange& change, GridCurves& g) {
  if (change.rebuild()) {
    g = gridCurves(body, world, g.samples, g.show);
    return true;
  }
  const std::vector<char> moved = change.moved(body);
  const SampleWeights sample(g.samples, body.tension);
  ChainTable table;
  for (GridCurves::ChainSpan& span : g.chains) {
    bool dirty = false;
    for (int s : span.chain.segments) dirty = dirty || moved[s] || change.segmentShaped(s);
    if (!dirty) continue;
    chainTable(body, span.chain, world, table);
    Overwrite out{g, span, moved};
    appendChain(body, span.chain, table, g.samples, sample, g.show, out);
    if (!out.done()) {
      // A ring became a pole or stopped being one: the layout changed.
      g = gridCurves(body, world, g.samples, g.show);
      return true;
    }
    span.dirty = true;
  }
  return false;
}

}  // namespace human
