// GCC 12 warns inside Eigen's AVX-512 matrix kernels (-Wmaybe-uninitialized, a false positive
// of that compiler in Eigen's packet transposes); the dense solve below instantiates them.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "human/shapes.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "human/units.h"

namespace human {

namespace {

constexpr double kTurn = 2 * M_PI;
constexpr int kRingHeader = 5;  // tz, tilt, twist, sx, sy

struct Names {
  const char* parameters[4] = {"rx", "ry", "rz", "parent_rz"};
  const char* methods[4] = {"multilinear", "inverse-square", "cubic", "radial-basis"};
} const kNames;

}  // namespace

const char* toString(ShapeParameter p) { return kNames.parameters[static_cast<int>(p)]; }
const char* toString(Interpolator m) { return kNames.methods[static_cast<int>(m)]; }

bool parseShapeParameter(const std::string& s, ShapeParameter* out) {
  for (int i = 0; i < 4; ++i) {
    if (s == kNames.parameters[i]) {
      *out = static_cast<ShapeParameter>(i);
      return true;
    }
  }
  return false;
}

bool parseInterpolator(const std::string& s, Interpolator* out) {
  for (int i = 0; i < 4; ++i) {
    if (s == kNames.methods[i]) {
      *out = static_cast<Interpolator>(i);
      return true;
    }
  }
  return false;
}

std::vector<double> shapeStateOf(const Body& body, const std::vector<int>& segments) {
  std::vector<double> v;
  for (int s : segments) {
    for (const Ring& r : body.segment(s).rings) {
      v.insert(v.end(), {r.tz, r.tilt, r.twist, r.sx, r.sy});
      for (const auto& p : r.points) v.insert(v.end(), {p.x(), p.y()});
    }
  }
  return v;
}

void setShapeState(Body& body, const std::vector<int>& segments, const std::vector<double>& state,
                   bool mirrored) {
  size_t need = 0;
  for (int s : segments) {
    for (const Ring& r : body.segment(s).rings) need += kRingHeader + 2 * r.points.size();
  }
  if (need != state.size()) {
    throw ModelError("a shape state of " + std::to_string(state.size()) +
                         " numbers does not fit segment '" + body.segment(segments.back()).name +
                         "' and its parent, which need " + std::to_string(need),
                     segments.back());
  }
  size_t k = 0;
  for (int s : segments) {
    for (Ring& r : body.segment(s).rings) {
      r.tz = state[k];
      r.tilt = state[k + 1];
      r.twist = mirrored ? -state[k + 2] : state[k + 2];
      r.sx = state[k + 3];
      r.sy = state[k + 4];
      k += kRingHeader;
      const int n = static_cast<int>(r.points.size());
      for (int j = 0; j < n; ++j) {
        // The mirror image reverses the winding; reversing the order keeps it counter-clockwise.
        const int src = mirrored ? (n - j) % n : j;
        const double x = state[k + 2 * src], y = state[k + 2 * src + 1];
        r.points[j] = Eigen::Vector2d(mirrored ? -x : x, y);
      }
      k += 2 * n;
    }
  }
}

// ---------------------------------------------------------------------------------------------

void JointShapes::prepare() {
  prepared_ = false;
  const int d = static_cast<int>(parameters.size());
  const std::string who = "the standard shapes of joint '" + child + "'";
  if (d == 0) throw ModelError(who + " name no orientation parameter");
  if (standards.empty()) throw ModelError(who + " are empty");
  for (size_t i = 0; i < standards.size(); ++i) {
    const StandardShape& s = standards[i];
    if (s.key.size() != d) {
      throw ModelError(who + ": standard " + std::to_string(i) + " has " +
                       std::to_string(s.key.size()) + " key values for " + std::to_string(d) +
                       " parameters");
    }
    if (!s.key.allFinite()) throw ModelError(who + ": standard " + std::to_string(i) + " key");
    if (s.state.size() != standards[0].state.size()) {
      throw ModelError(who + ": standard " + std::to_string(i) + " has a state of " +
                       std::to_string(s.state.size()) + " numbers, standard 0 of " +
                       std::to_string(standards[0].state.size()));
    }
    for (double v : s.state) {
      if (!std::isfinite(v)) {
        throw ModelError(who + ": standard " + std::to_string(i) + " holds a non-finite number");
      }
    }
    for (size_t j = 0; j < i; ++j) {
      if (standards[j].key == s.key) {
        throw ModelError(who + ": standards " + std::to_string(j) + " and " + std::to_string(i) +
                         " have the same orientation");
      }
    }
  }
  if (!ringsPerSegment.empty()) {
    size_t need = 0;
    for (size_t n : pointsPerRing) need += kRingHeader + 2 * n;
    if (need != standards[0].state.size()) {
      throw ModelError(who + ": the states hold " + std::to_string(standards[0].state.size()) +
                       " numbers but the ring layout needs " + std::to_string(need));
    }
  }
  axes_.assign(d, {});
  for (int a = 0; a < d; ++a) {
    for (const auto& s : standards) axes_[a].push_back(s.key[a]);
    std::sort(axes_[a].begin(), axes_[a].end());
    axes_[a].erase(std::unique(axes_[a].begin(), axes_[a].end()), axes_[a].end());
  }
  if (method != Interpolator::RadialBasis) {
    size_t nodes = 1;
    for (const auto& ax : axes_) nodes *= ax.size();
    if (nodes != standards.size()) {
      throw ModelError(who + " do not fill a grid (" + std::to_string(standards.size()) +
                       " standards for " + std::to_string(nodes) +
                       " grid nodes); use radial-basis for scattered standards");
    }
    node_.assign(nodes, -1);
    for (size_t i = 0; i < standards.size(); ++i) {
      size_t index = 0;
      for (int a = 0; a < d; ++a) {
        const auto& ax = axes_[a];
        index = index * ax.size() +
                (std::lower_bound(ax.begin(), ax.end(), standards[i].key[a]) - ax.begin());
      }
      node_[index] = static_cast<int>(i);
    }
  } else {
    // Cubic radial basis phi(r) = r^3 with a linear polynomial, over keys scaled by their range.
    const int n = static_cast<int>(standards.size());
    scale_.resize(d);
    std::vector<int> varying;
    for (int a = 0; a < d; ++a) {
      const double range = axes_[a].back() - axes_[a].front();
      scale_[a] = range > 0 ? 1 / range : 1;
      if (range > 0) varying.push_back(a);
    }
    // A linear term needs the keys to span the varying axes; otherwise keep the constant only.
    polyTerms_ = 1;
    if (n > static_cast<int>(varying.size()) && !varying.empty()) {
      Eigen::MatrixXd p(n, 1 + varying.size());
      for (int i = 0; i < n; ++i) {
        p(i, 0) = 1;
        for (size_t k = 0; k < varying.size(); ++k) {
          p(i, 1 + k) = standards[i].key[varying[k]] * scale_[varying[k]];
        }
      }
      Eigen::FullPivLU<Eigen::MatrixXd> lu(p);
      if (lu.rank() == p.cols()) polyTerms_ = static_cast<int>(p.cols());
    }
    if (polyTerms_ == 1) varying.clear();
    const int m = n + polyTerms_;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, m);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double r = (standards[i].key - standards[j].key).cwiseProduct(scale_).norm();
        a(i, j) = r * r * r;
      }
      a(i, n) = a(n, i) = 1;
      for (size_t k = 0; k < varying.size(); ++k) {
        a(i, n + 1 + k) = a(n + 1 + k, i) = standards[i].key[varying[k]] * scale_[varying[k]];
      }
    }
    const int values = static_cast<int>(standards[0].state.size());
    Eigen::MatrixXd f = Eigen::MatrixXd::Zero(m, values);
    for (int i = 0; i < n; ++i) {
      for (int v = 0; v < values; ++v) f(i, v) = standards[i].state[v];
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
    if (lu.rank() < m) throw ModelError(who + ": the radial basis system is singular");
    rbfWeights_ = lu.solve(f);
    rbfVarying_ = varying;
  }
  prepared_ = true;
}

Eigen::VectorXd JointShapes::wrapAndClamp(const Eigen::VectorXd& q,
                                          std::vector<ShapeClamp>* clamps) const {
  Eigen::VectorXd out = q;
  for (int a = 0; a < q.size(); ++a) {
    const double lo = axes_[a].front(), hi = axes_[a].back();
    double v = q[a];
    // Move by whole turns to the equivalent angle nearest the range (a twist of 350 degrees is
    // a twist of -10 degrees).
    const double mid = 0.5 * (lo + hi);
    v -= kTurn * std::round((v - mid) / kTurn);
    const double clamped = std::min(std::max(v, lo), hi);
    if (clamped != v && clamps) clamps->push_back({a, q[a], clamped});
    out[a] = clamped;
  }
  return out;
}

namespace {

// One-dimensional weights over the nodes of one axis.
struct AxisWeights {
  int index[4];
  double weight[4];
  int count = 0;
};

// The cell of `x` on a sorted axis: a with ax[a] <= x <= ax[a+1] (a = 0 for a single node).
int cellOf(const std::vector<double>& ax, double x) {
  if (ax.size() < 2) return 0;
  const int a = static_cast<int>(std::upper_bound(ax.begin(), ax.end(), x) - ax.begin()) - 1;
  return std::clamp(a, 0, static_cast<int>(ax.size()) - 2);
}

AxisWeights linearWeights(const std::vector<double>& ax, double x) {
  AxisWeights w;
  if (ax.size() == 1) {
    w.index[0] = 0;
    w.weight[0] = 1;
    w.count = 1;
    return w;
  }
  const int a = cellOf(ax, x);
  const double t = (x - ax[a]) / (ax[a + 1] - ax[a]);
  w.index[0] = a;
  w.weight[0] = 1 - t;
  w.index[1] = a + 1;
  w.weight[1] = t;
  w.count = 2;
  return w;
}

// Cubic Hermite on the cell, with the tangent at each node taken from the parabola through
// it and its two neighbours (the nearest three nodes at the ends), so that it is second-order
// accurate on non-uniform keys and the interpolant third-order. It passes through every node, is
// C1 across nodes, and is written as weights on the node values (formula 4.1 with k = 1).
AxisWeights cubicWeights(const std::vector<double>& ax, double x) {
  const int n = static_cast<int>(ax.size());
  if (n <= 2) return linearWeights(ax, x);
  const int a = cellOf(ax, x);
  const double h = ax[a + 1] - ax[a];
  const double t = (x - ax[a]) / h, t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2,
               h11 = t3 - t2;
  double acc[4] = {0, 0, 0, 0};  // nodes a-1 .. a+2
  const int base = a - 1;
  auto add = [&](int node, double w) { acc[node - base] += w; };
  // Tangent at node k as weights on the three nodes of its parabola.
  auto tangent = [&](int k, double factor) {
    const int first = std::clamp(k - 1, 0, n - 3);
    const double x0 = ax[first], x1 = ax[first + 1], x2 = ax[first + 2], xk = ax[k];
    add(first, factor * ((xk - x1) + (xk - x2)) / ((x0 - x1) * (x0 - x2)));
    add(first + 1, factor * ((xk - x0) + (xk - x2)) / ((x1 - x0) * (x1 - x2)));
    add(first + 2, factor * ((xk - x0) + (xk - x1)) / ((x2 - x0) * (x2 - x1)));
  };
  add(a, h00);
  add(a + 1, h01);
  tangent(a, h10 * h);
  tangent(a + 1, h11 * h);
  AxisWeights w;
  for (int i = 0; i < 4; ++i) {
    if (base + i < 0 || base + i >= n) continue;
    w.index[w.count] = base + i;
    w.weight[w.count] = acc[i];
    ++w.count;
  }
  return w;
}

}  // namespace

std::vector<double> JointShapes::gridShape(const Eigen::VectorXd& q) const {
  const int d = static_cast<int>(parameters.size());
  const size_t values = standards[0].state.size();
  std::vector<double> out(values, 0.0);
  auto accumulate = [&](size_t node, double w) {
    if (w == 0) return;
    const std::vector<double>& s = standards[node_[node]].state;
    for (size_t v = 0; v < values; ++v) out[v] += w * s[v];
  };
  if (method == Interpolator::InverseSquare) {
    // Thesis 5.3 over the cell's 2^d corners: w_c = 1 / |x - corner_c|^2 in cell coordinates.
    // Multiplying every weight by the product of all squared distances gives
    // w_c = prod_{c' != c} |x - corner_c'|^2: the same ratios, no division by zero, and at a
    // corner every other weight vanishes, so each standard is returned exactly.
    std::vector<int> cell(d);
    std::vector<double> t(d);
    for (int a = 0; a < d; ++a) {
      const auto& ax = axes_[a];
      cell[a] = cellOf(ax, q[a]);
      t[a] = ax.size() < 2 ? 0 : (q[a] - ax[cell[a]]) / (ax[cell[a] + 1] - ax[cell[a]]);
    }
    // Corners along an axis with a single node coincide: keep one of each.
    std::vector<int> corners;
    for (int c = 0; c < (1 << d); ++c) {
      bool keep = true;
      for (int a = 0; a < d; ++a) keep = keep && !(axes_[a].size() < 2 && ((c >> a) & 1));
      if (keep) corners.push_back(c);
    }
    std::vector<double> dist2(corners.size(), 0.0);
    for (size_t k = 0; k < corners.size(); ++k) {
      for (int a = 0; a < d; ++a) {
        const double e = ((corners[k] >> a) & 1) ? 1 - t[a] : t[a];
        dist2[k] += e * e;
      }
    }
    std::vector<double> w(corners.size(), 1.0);
    double sum = 0;
    for (size_t k = 0; k < corners.size(); ++k) {
      for (size_t o = 0; o < corners.size(); ++o) {
        if (o != k) w[k] *= dist2[o];
      }
      sum += w[k];
    }
    for (size_t k = 0; k < corners.size(); ++k) {
      size_t node = 0;
      for (int a = 0; a < d; ++a) {
        const int i = axes_[a].size() < 2 ? 0 : cell[a] + ((corners[k] >> a) & 1);
        node = node * axes_[a].size() + i;
      }
      accumulate(node, w[k] / sum);
    }
    return out;
  }
  // Tensor product of one-dimensional weights (multilinear or cubic).
  std::vector<AxisWeights> aw(d);
  for (int a = 0; a < d; ++a) {
    aw[a] = method == Interpolator::Cubic ? cubicWeights(axes_[a], q[a])
                                          : linearWeights(axes_[a], q[a]);
  }
  std::vector<int> pick(d, 0);
  for (;;) {
    size_t node = 0;
    double w = 1;
    for (int a = 0; a < d; ++a) {
      node = node * axes_[a].size() + aw[a].index[pick[a]];
      w *= aw[a].weight[pick[a]];
    }
    accumulate(node, w);
    int a = d - 1;
    while (a >= 0 && ++pick[a] == aw[a].count) pick[a--] = 0;
    if (a < 0) break;
  }
  return out;
}

std::vector<double> JointShapes::radialShape(const Eigen::VectorXd& q) const {
  const int n = static_cast<int>(standards.size());
  Eigen::RowVectorXd basis(n + polyTerms_);
  for (int i = 0; i < n; ++i) {
    const double r = (q - standards[i].key).cwiseProduct(scale_).norm();
    basis[i] = r * r * r;
  }
  basis[n] = 1;
  for (size_t k = 0; k < rbfVarying_.size(); ++k) {
    basis[n + 1 + k] = q[rbfVarying_[k]] * scale_[rbfVarying_[k]];
  }
  std::vector<double> out(rbfWeights_.cols(), 0.0);
  for (int r = 0; r < basis.size(); ++r) {
    for (size_t v = 0; v < out.size(); ++v) out[v] += basis[r] * rbfWeights_(r, v);
  }
  return out;
}

std::vector<double> JointShapes::shape(const Eigen::VectorXd& orientation,
                                       std::vector<ShapeClamp>* clamps) const {
  if (!prepared_) throw ModelError("joint '" + child + "': prepare() the standard shapes first");
  if (orientation.size() != static_cast<int>(parameters.size()) || !orientation.allFinite()) {
    throw ModelError("joint '" + child + "': SHAPE needs " + std::to_string(parameters.size()) +
                     " finite orientation values");
  }
  const Eigen::VectorXd q = wrapAndClamp(orientation, clamps);
  if (method == Interpolator::RadialBasis) {
    // At a standard's own orientation, return it as it is: exact, whatever the solve's rounding.
    for (const auto& s : standards) {
      if (s.key == q) return s.state;
    }
    return radialShape(q);
  }
  return gridShape(q);
}

std::vector<int> JointShapes::segmentsIn(const Body& body) const {
  // Resolved by name once; later calls only check that the two indices still hold the names
  // (two string compares instead of two searches through the body).
  const auto [cp, cc] = resolved_;
  if (cc >= 0 && cc < body.size() && cp >= 0 && cp < body.size() && body.segment(cc).parent == cp &&
      body.segment(cc).name == child && body.segment(cp).name == parent) {
    return {cp, cc};
  }
  const int c = body.find(child), p = body.find(parent);
  if (c < 0) throw ModelError("the standard shapes name joint '" + child + "', not in the body");
  if (p < 0 || body.segment(c).parent != p) {
    throw ModelError("the standard shapes of joint '" + child + "' name '" + parent +
                         "' as its parent, but the body's parent is '" +
                         (body.segment(c).parent < 0 ? std::string("(none)")
                                                     : body.segment(body.segment(c).parent).name) +
                         "'",
                     c);
  }
  resolved_ = {p, c};
  return {p, c};
}

Eigen::VectorXd JointShapes::orientationOf(const Body& body) const {
  const std::vector<int> seg = segmentsIn(body);
  const Eigen::Vector3d& c = body.segment(seg[1]).pose;
  const Eigen::Vector3d& p = body.segment(seg[0]).pose;
  // A mirror image turns the other way about y and z and the same way about x.
  const double flip = mirrored ? -1 : 1;
  Eigen::VectorXd q(parameters.size());
  for (size_t i = 0; i < parameters.size(); ++i) {
    switch (parameters[i]) {
      case ShapeParameter::ChildRx:
        q[i] = c.x();
        break;
      case ShapeParameter::ChildRy:
        q[i] = flip * c.y();
        break;
      case ShapeParameter::ChildRz:
        q[i] = flip * c.z();
        break;
      case ShapeParameter::ParentRz:
        q[i] = flip * p.z();
        break;
    }
  }
  return q;
}

void JointShapes::takeLayoutFrom(const Body& body) {
  ringsPerSegment.clear();
  pointsPerRing.clear();
  for (int s : segmentsIn(body)) {
    ringsPerSegment.push_back(body.segment(s).rings.size());
    for (const Ring& r : body.segment(s).rings) pointsPerRing.push_back(r.points.size());
  }
}

void checkJointShapesFit(const JointShapes& shapes, const Body& body) {
  JointShapes probe;
  probe.child = shapes.child;
  probe.parent = shapes.parent;
  probe.takeLayoutFrom(body);
  if (probe.ringsPerSegment != shapes.ringsPerSegment ||
      probe.pointsPerRing != shapes.pointsPerRing) {
    const int c = body.find(shapes.child);
    throw ModelError("the standard shapes of joint '" + shapes.child +
                         "' do not fit its segments: their rings or points differ in number",
                     c);
  }
}

std::vector<ShapeClamp> JointShapes::apply(Body& body) const {
  std::vector<ShapeClamp> clamps;
  if (!enabled) return clamps;
  const std::vector<double> state = shape(orientationOf(body), &clamps);
  setShapeState(body, segmentsIn(body), state, mirrored);
  return clamps;
}

std::vector<double> JointShapes::stateOf(const Body& body) const {
  const std::vector<int> segs = segmentsIn(body);
  std::vector<double> state = shapeStateOf(body, segs);
  if (!mirrored) return state;
  // The mirror image is its own inverse: mirroring the rings gives them in the file's terms
  // (twist and x negated, point j taken from point n - j, as setShapeState does).
  std::vector<double> out(state.size());
  size_t k = 0;
  for (int s : segs) {
    for (const Ring& r : body.segment(s).rings) {
      std::copy(state.begin() + k, state.begin() + k + kRingHeader, out.begin() + k);
      out[k + 2] = -state[k + 2];
      k += kRingHeader;
      const size_t n = r.points.size();
      for (size_t j = 0; j < n; ++j) {
        const size_t from = (n - j) % n;
        out[k + 2 * j] = -state[k + 2 * from];
        out[k + 2 * j + 1] = state[k + 2 * from + 1];
      }
      k += 2 * n;
    }
  }
  return out;
}

void JointShapes::setStateOf(Body& body, const std::vector<double>& state) const {
  setShapeState(body, segmentsIn(body), state, mirrored);
}

int JointShapes::standardAt(const Eigen::VectorXd& key) const {
  for (size_t i = 0; i < standards.size(); ++i) {
    const Eigen::VectorXd& k = standards[i].key;
    if (k.size() == key.size() && (k - key).cwiseAbs().maxCoeff() <= 1e-9) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

void JointShapes::posesAt(const Body& body, const Eigen::VectorXd& key, Eigen::Vector3d* parentPose,
                          Eigen::Vector3d* childPose) const {
  const std::vector<int> seg = segmentsIn(body);
  Eigen::Vector3d c = body.segment(seg[1]).pose, p = body.segment(seg[0]).pose;
  // A mirror image turns the other way about y and z.
  const double flip = mirrored ? -1 : 1;
  for (size_t i = 0; i < parameters.size() && i < static_cast<size_t>(key.size()); ++i) {
    switch (parameters[i]) {
      case ShapeParameter::ChildRx:
        c.x() = key[i];
        break;
      case ShapeParameter::ChildRy:
        c.y() = flip * key[i];
        break;
      case ShapeParameter::ChildRz:
        c.z() = flip * key[i];
        break;
      case ShapeParameter::ParentRz:
        p.z() = flip * key[i];
        break;
    }
  }
  *parentPose = p;
  *childPose = c;
}

std::string keyText(const JointShapes& js, const Eigen::VectorXd& key) {
  std::string o;
  for (int i = 0; i < key.size() && i < static_cast<int>(js.parameters.size()); ++i) {
    char b[64];
    std::snprintf(b, sizeof b, "%s%s %.6g", i ? ", " : "", toString(js.parameters[i]),
                  degrees(key[i]) + 0.0);
    o += b;
  }
  return o;
}

StandardShape JointShapes::interpolateStandard(const Eigen::VectorXd& key,
                                               const std::string& label) const {
  StandardShape s;
  s.key = key;
  s.state = shape(key);
  s.label = label;
  return s;
}

void JointShapes::addStandard(StandardShape s) {
  auto same = std::find_if(standards.begin(), standards.end(),
                           [&](const StandardShape& o) { return o.key == s.key; });
  if (same != standards.end()) {
    *same = std::move(s);
  } else {
    standards.push_back(std::move(s));
  }
  prepare();
}

std::vector<ShapeClamp> applyJointShapes(Body& body, const std::vector<JointShapes>& joints) {
  std::vector<ShapeClamp> all;
  for (const JointShapes& j : joints) {
    const std::vector<ShapeClamp> c = j.apply(body);
    all.insert(all.end(), c.begin(), c.end());
  }
  return all;
}

}  // namespace human
