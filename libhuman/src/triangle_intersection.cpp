#include "human/triangle_intersection.h"

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

namespace human {

namespace {

// Expansion arithmetic of Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast
// Robust Geometric Predicates" (1997): a number is kept exactly as a sum of doubles, smallest
// first, that do not overlap. Only reached when the floating-point filter cannot decide.
using Expansion = std::vector<double>;

void twoSum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

void twoProduct(double a, double b, double& x, double& y) {
  x = a * b;
  y = std::fma(a, b, -x);
}

// h = e + b (Grow-Expansion), zero components dropped: with them gone, the exact path stays
// short on the many inputs where coordinates coincide and most products vanish.
void grow(const Expansion& e, double b, Expansion& h) {
  h.clear();
  double q = b;
  for (double ei : e) {
    double sum, err;
    twoSum(q, ei, sum, err);
    if (err != 0) h.push_back(err);
    q = sum;
  }
  if (q != 0 || h.empty()) h.push_back(q);
}

Expansion add(const Expansion& e, const Expansion& f) {
  Expansion h = e, next;
  for (double fi : f) {
    if (fi == 0) continue;
    grow(h, fi, next);
    h.swap(next);
  }
  return h;
}

// e * b (Scale-Expansion).
Expansion scale(const Expansion& e, double b) {
  Expansion h;
  if (e.empty()) return h;
  double q, err;
  twoProduct(e[0], b, q, err);
  if (err != 0) h.push_back(err);
  for (size_t i = 1; i < e.size(); ++i) {
    double hi, lo, sum, sumErr;
    twoProduct(e[i], b, hi, lo);
    twoSum(q, lo, sum, sumErr);
    if (sumErr != 0) h.push_back(sumErr);
    twoSum(hi, sum, q, sumErr);
    if (sumErr != 0) h.push_back(sumErr);
  }
  if (q != 0) h.push_back(q);
  return h;
}

Expansion multiply(const Expansion& e, const Expansion& f) {
  Expansion h;
  if (e.empty()) return h;
  for (double fi : f) h = add(h, scale(e, fi));
  return h;
}

Expansion negate(Expansion e) {
  for (double& x : e) x = -x;
  return e;
}

// a - b exactly, as two components.
Expansion difference(double a, double b) {
  double x, y;
  twoSum(a, -b, x, y);
  if (y == 0) return x == 0 ? Expansion{} : Expansion{x};
  return {y, x};
}

// The largest component decides the sign of a non-overlapping expansion.
int sign(const Expansion& e) {
  for (auto it = e.rbegin(); it != e.rend(); ++it) {
    if (*it > 0) return 1;
    if (*it < 0) return -1;
  }
  return 0;
}

constexpr double kEpsilon = 0x1p-53;
// Shewchuk's first error bounds, doubled for margin (a wider filter only costs speed).
constexpr double kOrient3dBound = 2 * (7 + 56 * kEpsilon) * kEpsilon;
constexpr double kOrient2dBound = 2 * (3 + 16 * kEpsilon) * kEpsilon;

int orient3dExact(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  const Eigen::Vector3d& d) {
  Expansion u[3], v[3], w[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = difference(b[k], a[k]);
    v[k] = difference(c[k], a[k]);
    w[k] = difference(d[k], a[k]);
  }
  // u . (v x w) = (b-a) x (c-a) . (d-a)
  Expansion det;
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    const Expansion cross = add(multiply(v[k1], w[k2]), negate(multiply(v[k2], w[k1])));
    det = add(det, multiply(u[k], cross));
  }
  return sign(det);
}

}  // namespace

int orient3dSign(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                 const Eigen::Vector3d& d) {
  const Eigen::Vector3d u = b - a, v = c - a, w = d - a;
  const double x0 = v.y() * w.z(), x1 = v.z() * w.y();
  const double y0 = v.z() * w.x(), y1 = v.x() * w.z();
  const double z0 = v.x() * w.y(), z1 = v.y() * w.x();
  const double det = u.x() * (x0 - x1) + u.y() * (y0 - y1) + u.z() * (z0 - z1);
  const double permanent = std::abs(u.x()) * (std::abs(x0) + std::abs(x1)) +
                           std::abs(u.y()) * (std::abs(y0) + std::abs(y1)) +
                           std::abs(u.z()) * (std::abs(z0) + std::abs(z1));
  const double bound = kOrient3dBound * permanent;
  if (det > bound) return 1;
  if (det < -bound) return -1;
  if (permanent == 0) return 0;
  return orient3dExact(a, b, c, d);
}

int orient2dSign(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                 int drop) {
  const int i = (drop + 1) % 3, j = (drop + 2) % 3;
  const double l = (b[i] - a[i]) * (c[j] - a[j]);
  const double r = (b[j] - a[j]) * (c[i] - a[i]);
  const double det = l - r;
  const double bound = kOrient2dBound * (std::abs(l) + std::abs(r));
  if (det > bound) return 1;
  if (det < -bound) return -1;
  if (l == 0 && r == 0) return 0;
  const Expansion e = add(multiply(difference(b[i], a[i]), difference(c[j], a[j])),
                          negate(multiply(difference(b[j], a[j]), difference(c[i], a[i]))));
  return sign(e);
}

bool triangleDegenerate(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c) {
  return orient2dSign(a, b, c, 0) == 0 && orient2dSign(a, b, c, 1) == 0 &&
         orient2dSign(a, b, c, 2) == 0;
}

namespace {

// The axis along which the triangle's normal is largest: dropping it keeps the projected
// triangle non-degenerate (the exact normal's component there is far from zero).
int dominantAxis(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a).cwiseAbs();
  return n.x() >= n.y() ? (n.x() >= n.z() ? 0 : 2) : (n.y() >= n.z() ? 1 : 2);
}

// On the closed segment ab, given that p is collinear with it (projected coordinates).
bool onSegment2(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& p,
                int drop) {
  for (int k = 0; k < 3; ++k) {
    if (k == drop) continue;
    if (p[k] < std::min(a[k], b[k]) || p[k] > std::max(a[k], b[k])) return false;
  }
  return true;
}

bool segmentsMeet2(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a,
                   const Eigen::Vector3d& b, int drop) {
  const int d1 = orient2dSign(p, q, a, drop), d2 = orient2dSign(p, q, b, drop);
  const int d3 = orient2dSign(a, b, p, drop), d4 = orient2dSign(a, b, q, drop);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && onSegment2(p, q, a, drop)) || (d2 == 0 && onSegment2(p, q, b, drop)) ||
         (d3 == 0 && onSegment2(a, b, p, drop)) || (d4 == 0 && onSegment2(a, b, q, drop));
}

bool pointInTriangle2(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      const Eigen::Vector3d& c, int drop) {
  const int s1 = orient2dSign(a, b, p, drop), s2 = orient2dSign(b, c, p, drop),
            s3 = orient2dSign(c, a, p, drop);
  const bool negative = s1 < 0 || s2 < 0 || s3<0, positive = s1> 0 || s2 > 0 || s3 > 0;
  return !(negative && positive);
}

bool coplanarSegmentMeetsTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                                  const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c, int drop) {
  return pointInTriangle2(p, a, b, c, drop) || pointInTriangle2(q, a, b, c, drop) ||
         segmentsMeet2(p, q, a, b, drop) || segmentsMeet2(p, q, b, c, drop) ||
         segmentsMeet2(p, q, c, a, drop);
}

}  // namespace

bool segmentMeetsTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                          const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& c) {
  const int op = orient3dSign(a, b, c, p), oq = orient3dSign(a, b, c, q);
  if (op * oq > 0) return false;
  if (op == 0 && oq == 0) return coplanarSegmentMeetsTriangle(p, q, a, b, c, dominantAxis(a, b, c));
  // The segment reaches the plane; its line passes through the closed triangle when it sees
  // the three edges turning the same way (or lies on one of them).
  const int s1 = orient3dSign(p, q, a, b), s2 = orient3dSign(p, q, b, c),
            s3 = orient3dSign(p, q, c, a);
  const bool negative = s1 < 0 || s2 < 0 || s3<0, positive = s1> 0 || s2 > 0 || s3 > 0;
  return !(negative && positive);
}

bool trianglesIntersect(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                        const Eigen::Vector3d& a2, const Eigen::Vector3d& b0,
                        const Eigen::Vector3d& b1, const Eigen::Vector3d& b2) {
  const int sb0 = orient3dSign(a0, a1, a2, b0), sb1 = orient3dSign(a0, a1, a2, b1),
            sb2 = orient3dSign(a0, a1, a2, b2);
  if ((sb0 > 0 && sb1 > 0 && sb2 > 0) || (sb0 < 0 && sb1 < 0 && sb2 < 0)) return false;
  if (sb0 == 0 && sb1 == 0 && sb2 == 0) {
    const int drop = dominantAxis(a0, a1, a2);
    const Eigen::Vector3d* a[3] = {&a0, &a1, &a2};
    const Eigen::Vector3d* b[3] = {&b0, &b1, &b2};
    for (int i = 0; i < 3; ++i) {
      if (coplanarSegmentMeetsTriangle(*b[i], *b[(i + 1) % 3], a0, a1, a2, drop)) return true;
    }
    return pointInTriangle2(*a[0], b0, b1, b2, drop);
  }
  const int sa0 = orient3dSign(b0, b1, b2, a0), sa1 = orient3dSign(b0, b1, b2, a1),
            sa2 = orient3dSign(b0, b1, b2, a2);
  if ((sa0 > 0 && sa1 > 0 && sa2 > 0) || (sa0 < 0 && sa1 < 0 && sa2 < 0)) return false;
  // Not coplanar: the intersection is a segment on the planes' common line, and each of its
  // ends lies on an edge of one triangle inside the other.
  return segmentMeetsTriangle(a0, a1, b0, b1, b2) || segmentMeetsTriangle(a1, a2, b0, b1, b2) ||
         segmentMeetsTriangle(a2, a0, b0, b1, b2) || segmentMeetsTriangle(b0, b1, a0, a1, a2) ||
         segmentMeetsTriangle(b1, b2, a0, a1, a2) || segmentMeetsTriangle(b2, b0, a0, a1, a2);
}

bool meshTrianglesIntersect(const Eigen::Vector3d* positions, const int* ta, const int* tb) {
  int shared = 0, sa[3], sb[3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (ta[i] == tb[j]) {
        sa[shared] = i;
        sb[shared] = j;
        ++shared;
      }
    }
  }
  const auto A = [&](int i) -> const Eigen::Vector3d& { return positions[ta[i]]; };
  const auto B = [&](int i) -> const Eigen::Vector3d& { return positions[tb[i]]; };
  if (shared == 0) return trianglesIntersect(A(0), A(1), A(2), B(0), B(1), B(2));
  if (shared >= 3) return true;
  if (shared == 1) {
    // Both triangles hold the shared vertex v; if they share another point p, the segment vp
    // lies in both, and the shorter of their two cuts through the common line ends on the
    // edge opposite v.
    const int i = sa[0], j = sb[0];
    return segmentMeetsTriangle(A((i + 1) % 3), A((i + 2) % 3), B(0), B(1), B(2)) ||
           segmentMeetsTriangle(B((j + 1) % 3), B((j + 2) % 3), A(0), A(1), A(2));
  }
  // A shared edge uv: beyond it the triangles meet only when folded flat onto each other.
  const int oa = 3 - sa[0] - sa[1], ob = 3 - sb[0] - sb[1];
  const Eigen::Vector3d &u = A(sa[0]), &v = A(sa[1]);
  if (orient3dSign(u, v, A(oa), B(ob)) != 0) return false;
  const int drop = dominantAxis(u, v, A(oa));
  return orient2dSign(u, v, A(oa), drop) * orient2dSign(u, v, B(ob), drop) > 0;
}

}  // namespace human
