#include "human/grid.h"

#include <algorithm>

#include "geometry_util.h"
#include "human/basis.h"
#include "human/tessellate.h"

namespace human {

GridCurves gridCurves(const Body& body, int samples, const std::vector<char>& show) {
  GridCurves g;
  samples = std::max(samples, 1);
  const std::vector<Eigen::Isometry3d> world = body.worldTransforms();
  auto shown = [&](int s) {
    return show.empty() || (s < static_cast<int>(show.size()) && show[s]);
  };
  std::vector<Eigen::Vector4d> w(samples + 1);
  for (int k = 0; k <= samples; ++k) {
    w[k] = cardinalWeights(static_cast<double>(k) / samples, body.tension);
  }
  auto sample = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                    const Eigen::Vector3d& d, int k) {
    return Eigen::Vector3d(w[k][0] * a + w[k][1] * b + w[k][2] * c + w[k][3] * d);
  };

  for (const Chain& chain : body.chains()) {
    bool any = false;
    for (int s : chain.segments) any = any || shown(s);
    if (!any) continue;
    const ChainTable t = chainTable(body, chain, world);
    const int m = t.rings, n = t.points;

    for (int i = 0; i < m; ++i) {
      const Chain::RingRef& ref = chain.rings[i];
      if (!shown(ref.segment)) continue;
      if (ringShape(body.segment(ref.segment).rings[ref.ring]) == RingShape::Pole) continue;
      GridCurves::Curve c;
      c.segment = ref.segment;
      c.ring = ref.ring;
      c.first = static_cast<int>(g.points.size());
      c.closed = true;
      for (int j = 0; j < n; ++j) {
        for (int k = 0; k < samples; ++k) {
          g.points.push_back(sample(t.at(i, j - 1), t.at(i, j), t.at(i, j + 1), t.at(i, j + 2), k));
        }
      }
      c.count = static_cast<int>(g.points.size()) - c.first;
      g.curves.push_back(c);
    }

    // Spans [i, i+1] belong to the segment of ring i; a segment's spans are consecutive.
    for (int s : chain.segments) {
      if (!shown(s)) continue;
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
        c.first = static_cast<int>(g.points.size());
        for (int i = begin; i < end; ++i) {
          const int last = i + 1 == end ? samples : samples - 1;
          for (int k = 0; k <= last; ++k) {
            g.points.push_back(
                sample(t.at(i - 1, j), t.at(i, j), t.at(i + 1, j), t.at(i + 2, j), k));
          }
        }
        c.count = static_cast<int>(g.points.size()) - c.first;
        g.curves.push_back(c);
      }
    }
  }
  return g;
}

}  // namespace human
