#include "test_models.h"

#include <cmath>

namespace human::models {

std::vector<Eigen::Vector2d> ellipse(int n, double rx, double ry, double phase) {
  std::vector<Eigen::Vector2d> p;
  for (int j = 0; j < n; ++j) {
    const double a = phase + 2 * M_PI * j / n;
    p.emplace_back(rx * std::cos(a), ry * std::sin(a));
  }
  return p;
}

namespace {

Ring ring(double tz, std::vector<Eigen::Vector2d> pts, double s = 1) {
  Ring r;
  r.tz = tz;
  r.sx = r.sy = s;
  r.points = std::move(pts);
  return r;
}

}  // namespace

Body straightTube(int rings, int points, double radius, double length, bool closed) {
  Body b;
  Segment s;
  s.name = "tube";
  s.length = length;
  for (int i = 0; i < rings; ++i) {
    const bool pole = closed && (i == 0 || i == rings - 1);
    s.rings.push_back(
        ring(length * i / (rings - 1), ellipse(points, radius, radius), pole ? 0 : 1));
  }
  b.addSegment(s);
  return b;
}

Body bentChain(int segments, int ringsPerSegment, int points, double bendDeg) {
  Body b;
  for (int k = 0; k < segments; ++k) {
    Segment s;
    s.name = "seg" + std::to_string(k);
    s.parent = k - 1;
    s.length = 1;
    s.pose = Eigen::Vector3d(k == 0 ? 0 : bendDeg * M_PI / 180, 0, 0);
    for (int i = 0; i < ringsPerSegment; ++i) {
      const bool pole = (k == 0 && i == 0) || (k == segments - 1 && i == ringsPerSegment - 1);
      const double tz = (i + 0.5) / ringsPerSegment;
      s.rings.push_back(
          ring(pole ? (k == 0 ? 0.0 : 1.0) : tz, ellipse(points, 0.2, 0.15), pole ? 0 : 1));
    }
    b.addSegment(s);
  }
  return b;
}

Body randomTube(std::mt19937& rng, int segments, int ringsPerSegment, int points) {
  std::uniform_real_distribution<double> u(-1, 1);
  Body b = bentChain(segments, ringsPerSegment, points, 0);
  for (int k = 0; k < b.size(); ++k) {
    Segment& s = b.segment(k);
    s.pose = Eigen::Vector3d(0.4 * u(rng), 0.4 * u(rng), 0.4 * u(rng));
    if (k == 0) s.pose.setZero();
    for (Ring& r : s.rings) {
      r.tilt = 0.2 * u(rng);
      r.twist = 0.3 * u(rng);
      if (r.sx == 0) continue;
      r.sx = 1 + 0.2 * u(rng);
      r.sy = 1 + 0.2 * u(rng);
      for (auto& p : r.points) p *= 1 + 0.15 * u(rng);
    }
  }
  return b;
}

std::string defaultFigurePath() { return std::string(HUMAN_DATA_DIR) + "/default.json"; }

}  // namespace human::models
