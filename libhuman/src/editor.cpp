#include "human/editor.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "editor_internal.h"
#include "human/tessellate.h"
#include "human/units.h"

namespace human {
namespace {

// Ranges that keep every edit inside numbers a body can be surfaced with; a user who runs into
// one is far outside any human shape.
constexpr double kMinLength = 0.005, kMaxLength = 5;  // m
constexpr double kMaxScale = 20;
constexpr double kMaxOffset = 5;  // m, for tz and point coordinates
constexpr double kMaxTilt = radians(85.0);

bool sameLimit(const Limit& a, const Limit& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->first == b->first && a->second == b->second);
}

bool sameRing(const Ring& a, const Ring& b) {
  return a.tz == b.tz && a.tilt == b.tilt && a.twist == b.twist && a.sx == b.sx && a.sy == b.sy &&
         a.points == b.points;
}

}  // namespace

Editor::Editor(Body body) : body_(std::move(body)) {}

// --- commands ---------------------------------------------------------------------------------

void Editor::begin(const std::string& label) {
  if (depth_++ > 0) return;
  // One copy a command (a whole drag), not one an event; end() compares only what the
  // command's change record names.
  snapshot_ = body_;
  label_ = label;
  notice_.clear();
  inCommand_.clear();
  if (!joints_.empty()) jointsSnapshot_ = joints_;
  snapshotStandards_ = standardsRevision_;
}

bool Editor::end() {
  if (depth_ == 0 || --depth_ > 0) return false;
  Command c;
  c.label = label_;
  for (int i : inCommand_.segments()) {
    if (!sameSegment(body_.segment(i), snapshot_.segment(i))) {
      c.before.emplace_back(i, snapshot_.segment(i));
      c.after.emplace_back(i, body_.segment(i));
    }
  }
  c.rootBefore = snapshot_.root;
  c.rootAfter = body_.root;
  c.rootChanged = !(snapshot_.root.matrix() == body_.root.matrix());
  c.topology = inCommand_.rebuild();
  c.standards = standardsRevision_ != snapshotStandards_;
  if (c.standards) {
    c.jointsBefore = std::move(jointsSnapshot_);
    c.jointsAfter = joints_;
  }
  jointsSnapshot_.clear();
  snapshot_ = Body();
  inCommand_.clear();
  if (c.before.empty() && !c.rootChanged && !c.standards) return false;
  c.serial = ++serial_;
  undo_.push_back(std::move(c));
  redo_.clear();
  return true;
}

void Editor::cancel() {
  if (depth_ == 0) return;
  depth_ = 0;
  BodyChange change = inCommand_;
  for (int i : inCommand_.segments()) body_.segment(i) = snapshot_.segment(i);
  if (!(body_.root.matrix() == snapshot_.root.matrix())) change.root();
  body_.root = snapshot_.root;
  if (standardsRevision_ != snapshotStandards_) {
    joints_ = std::move(jointsSnapshot_);
    ++standardsRevision_;
  }
  jointsSnapshot_.clear();
  snapshot_ = Body();
  inCommand_.clear();
  touched(change);
}

void Editor::apply(const Command& c, bool forward) {
  BodyChange change;
  for (const auto& [i, s] : forward ? c.after : c.before) {
    body_.segment(i) = s;
    change.shaped(i);
    change.placed(i);
    for (int k : s.children) change.placed(k);  // its length places them
  }
  if (c.rootChanged) {
    body_.root = forward ? c.rootAfter : c.rootBefore;
    change.root();
  }
  if (c.topology) change.topology();
  if (c.standards) {
    joints_ = forward ? c.jointsAfter : c.jointsBefore;
    ++standardsRevision_;
  }
  touched(change);
}

BodyChange Editor::takeChange() {
  BodyChange out = std::move(pending_);
  pending_.clear();
  return out;
}

bool Editor::undo() {
  if (depth_ > 0) {
    depth_ = 1;
    end();
  }
  if (undo_.empty()) return false;
  apply(undo_.back(), false);
  redo_.push_back(std::move(undo_.back()));
  undo_.pop_back();
  return true;
}

bool Editor::redo() {
  if (depth_ > 0 || redo_.empty()) return false;
  apply(redo_.back(), true);
  undo_.push_back(std::move(redo_.back()));
  redo_.pop_back();
  return true;
}

std::string Editor::undoLabel() const { return undo_.empty() ? "" : undo_.back().label; }
std::string Editor::redoLabel() const { return redo_.empty() ? "" : redo_.back().label; }

void Editor::touched(const BodyChange& change) {
  ++revision_;
  if (change.rebuild()) ++topologyRevision_;
  if (depth_ > 0) inCommand_.merge(change);
  pending_.merge(change);
}

bool Editor::refuse(const std::string& why) {
  message_ = why;
  return false;
}

bool Editor::keepValid(int segment, const Segment& before) {
  try {
    for (size_t r = 0; r < body_.segment(segment).rings.size(); ++r) {
      body_.validateRing(segment, static_cast<int>(r));
    }
  } catch (const ModelError& e) {
    body_.segment(segment) = before;
    return refuse(e.what());
  }
  message_.clear();
  return true;
}

// --- posture ----------------------------------------------------------------------------------

int Editor::mirrorPartner(int segment) const {
  if (segment < 0 || segment >= body_.size()) return -1;
  if (body_.segment(segment).mirrorOf >= 0) return body_.segment(segment).mirrorOf;
  for (int k = 0; k < body_.size(); ++k) {
    if (body_.segment(k).mirrorOf == segment) return k;
  }
  return -1;
}

void Editor::afterPosture(int segment, BodyChange& change) {
  change.placed(segment);
  reshape(jointsShaping(segment), change);
  if (shapeHook_) shapeHook_(body_, segment, change);
}

ClampReport Editor::setPose(int segment, const Eigen::Vector3d& angles) {
  if (segment < 0 || segment >= body_.size() || !angles.allFinite()) {
    refuse("no such segment, or angles that are not finite");
    return {};
  }
  Scope scope(*this, "move joint");
  // An angle without limits is kept in (-180, 180] degrees; the rotation is the same.
  Eigen::Vector3d a = angles;
  for (int k = 0; k < 3; ++k) {
    if (!body_.segment(segment).limits[k]) a[k] = wrapAngle(a[k]);
  }
  BodyChange change;
  ClampReport report = body_.setPose(segment, a);
  afterPosture(segment, change);
  const int partner = mirrorPartner(segment);
  if (mirrorPosture_ && partner >= 0) {
    const Eigen::Vector3d& p = body_.segment(segment).pose;
    const ClampReport more = body_.setPose(partner, Eigen::Vector3d(p.x(), -p.y(), -p.z()));
    report.items.insert(report.items.end(), more.items.begin(), more.items.end());
    afterPosture(partner, change);
  }
  message_.clear();
  touched(change);
  return report;
}

ClampReport Editor::rotateJoint(int segment, const Eigen::Vector3d& delta) {
  if (segment < 0 || segment >= body_.size()) {
    refuse("no such segment");
    return {};
  }
  return setPose(segment, body_.segment(segment).pose + delta);
}

void Editor::setRoot(const Eigen::Isometry3d& root) {
  if (!root.matrix().allFinite()) {
    refuse("the placement is not finite");
    return;
  }
  Scope scope(*this, "move object");
  body_.root = root;
  message_.clear();
  BodyChange change;
  change.root();
  touched(change);
}

void Editor::applyPosture(const std::map<std::string, Eigen::Vector3d>& poses,
                          const Eigen::Isometry3d& root) {
  for (const auto& [name, angles] : poses) {
    if (body_.find(name) < 0) {
      refuse("the posture names a segment '" + name + "' that the model does not have");
      return;
    }
    if (!angles.allFinite()) {
      refuse("the posture of '" + name + "' is not finite");
      return;
    }
  }
  if (!root.matrix().allFinite()) {
    refuse("the posture's root placement is not finite");
    return;
  }
  Scope scope(*this, "load posture");
  BodyChange change;
  for (const auto& [name, angles] : poses) {
    const int i = body_.find(name);
    body_.setPose(i, angles);
    afterPosture(i, change);
  }
  body_.root = root;
  change.root();
  message_.clear();
  touched(change);
}

// --- shape ------------------------------------------------------------------------------------

int Editor::source(int segment) const {
  const int m = body_.segment(segment).mirrorOf;
  return m >= 0 ? m : segment;
}

bool Editor::finishShape(int segment, const Segment& before, int ring, bool topology) {
  if (!keepValid(segment, before)) return false;
  BodyChange change;
  change.shaped(segment, ring);
  if (topology) change.topology();
  syncMirrorsOf(segment, ring, change);
  touched(change);
  return true;
}

void Editor::syncMirrorsOf(int segment, int ring, BodyChange& change) {
  // What Body::syncMirrors does, for the mirrors of one source only.
  const std::vector<Ring>& rings = body_.segment(segment).rings;
  for (int k = 0; k < body_.size(); ++k) {
    if (body_.segment(k).mirrorOf != segment) continue;
    // A mirror that standards shape has its own posture's rings: SHAPE writes them (after the
    // edit went into the standards). Only a change of the ring count is copied.
    const bool shaped = !jointsShaping(k).empty();
    if (shaped && body_.segment(k).rings.size() == rings.size()) continue;
    body_.segment(k).rings = mirroredRings(rings);
    change.shaped(k, shaped ? -1 : ring);
  }
}

bool Editor::pointMotion(int segment, int ring, int point, const Eigen::Vector3d& delta, int& src,
                         int& j, Eigen::Vector3d& d) {
  if (segment < 0 || segment >= body_.size()) return refuse("no such segment");
  src = editTarget(segment);
  const Segment& s = body_.segment(src);
  if (ring < 0 || ring >= static_cast<int>(s.rings.size())) return refuse("no such ring");
  const int n = static_cast<int>(s.rings[ring].points.size());
  if (point < 0 || point >= n) return refuse("no such point");
  if (!delta.allFinite()) return refuse("the motion is not finite");
  // A mirrored segment's frame is the reflection x -> -x of its source's, and its point j is the
  // source's point n - j.
  d = delta;
  j = point;
  if (src != segment) {
    d.x() = -d.x();
    j = (n - point) % n;
  }
  return true;
}

bool Editor::movePoint(int segment, int ring, int point, const Eigen::Vector3d& delta) {
  int src, j;
  Eigen::Vector3d d;
  if (!pointMotion(segment, ring, point, delta, src, j, d)) return false;
  Segment& s = body_.segment(src);
  Ring& g = s.rings[ring];
  const ShapedEdit shaped = startShapedEdit(segment, ShapeEditKind::Shape);
  // The ring plane's two axes, scaled: least squares drops the part along the normal.
  const Eigen::Matrix<double, 3, 2> a = g.transform().linear().leftCols<2>();
  const Eigen::Matrix2d normal = a.transpose() * a;
  if (std::abs(normal.determinant()) < 1e-12) {
    return refuse("this ring has no size (a pole): expand it with CHANGE RING first");
  }
  const Eigen::Vector2d step = normal.ldlt().solve(a.transpose() * d);
  Scope scope(*this, "drag point");
  const Segment before = s;
  Eigen::Vector2d& p = g.points[j];
  p = (p + step).cwiseMax(-kMaxOffset).cwiseMin(kMaxOffset);
  if (!finishShape(src, before, ring)) return false;
  finishShapedEdit(shaped, ShapeEditKind::Shape);
  return true;
}

bool Editor::moveRing(int segment, int ring, double dtz, double dtilt, double syFactor) {
  if (segment < 0 || segment >= body_.size()) return refuse("no such segment");
  const int src = editTarget(segment);
  Segment& s = body_.segment(src);
  if (ring < 0 || ring >= static_cast<int>(s.rings.size())) return refuse("no such ring");
  if (!std::isfinite(dtz) || !std::isfinite(dtilt) || !std::isfinite(syFactor) || syFactor < 0) {
    return refuse("the change is not finite");
  }
  Scope scope(*this, "move ring");
  const ShapedEdit shaped = startShapedEdit(segment, ShapeEditKind::Shape);
  const Segment before = s;
  Ring& g = s.rings[ring];
  // A reflection x -> -x leaves a rotation about x as it is: the tilt needs no change. The
  // ring stops short of its neighbours along the chain (rings keep their order).
  const auto [low, high] = ringRoom(body_, src, ring);
  const double wanted = std::clamp(g.tz + dtz, -kMaxOffset, kMaxOffset);
  g.tz = low < high ? std::clamp(wanted, std::min(low, g.tz), std::max(high, g.tz)) : g.tz;
  notice_ = g.tz != wanted ? "the ring stops at its neighbour (rings keep their order)" : "";
  g.tilt = std::clamp(g.tilt + dtilt, -kMaxTilt, kMaxTilt);
  g.sy = std::clamp(g.sy * syFactor, 0.0, kMaxScale);
  if (!finishShape(src, before, ring)) return false;
  finishShapedEdit(shaped, ShapeEditKind::Shape);
  return true;
}

bool Editor::changeRing(int segment, int ring, double expandFactor, double dtwist,
                        double sxFactor) {
  if (segment < 0 || segment >= body_.size()) return refuse("no such segment");
  const int src = editTarget(segment);
  Segment& s = body_.segment(src);
  if (ring < 0 || ring >= static_cast<int>(s.rings.size())) return refuse("no such ring");
  if (!std::isfinite(expandFactor) || !std::isfinite(dtwist) || !std::isfinite(sxFactor) ||
      expandFactor < 0 || sxFactor < 0) {
    return refuse("the change is not finite");
  }
  Scope scope(*this, "change ring");
  const ShapedEdit shaped = startShapedEdit(segment, ShapeEditKind::Shape);
  const Segment before = s;
  Ring& g = s.rings[ring];
  g.sx = std::clamp(g.sx * expandFactor * sxFactor, 0.0, kMaxScale);
  g.sy = std::clamp(g.sy * expandFactor, 0.0, kMaxScale);
  g.twist = wrapAngle(g.twist + (src != segment ? -dtwist : dtwist));
  if (!finishShape(src, before, ring)) return false;
  finishShapedEdit(shaped, ShapeEditKind::Shape);
  return true;
}

bool Editor::changeSegment(int segment, double lengthFactor, double girthFactor,
                           double depthFactor) {
  if (segment < 0 || segment >= body_.size()) return refuse("no such segment");
  if (!std::isfinite(lengthFactor) || !std::isfinite(girthFactor) || !std::isfinite(depthFactor) ||
      lengthFactor <= 0 || girthFactor < 0 || depthFactor < 0) {
    return refuse("the change is not finite");
  }
  const int src = editTarget(segment);
  Segment& s = body_.segment(src);
  Scope scope(*this, "change segment");
  const ShapedEdit shaped = startShapedEdit(segment, ShapeEditKind::Resize);
  const Segment before = s;
  const double oldLength = s.length;
  s.length = std::clamp(s.length * lengthFactor, kMinLength, kMaxLength);
  const double f = oldLength > 0 ? s.length / oldLength : 1;
  for (Ring& g : s.rings) {
    g.tz = std::clamp(g.tz * f, -kMaxOffset, kMaxOffset);
    g.sx = std::clamp(g.sx * girthFactor, 0.0, kMaxScale);
    g.sy = std::clamp(g.sy * girthFactor * depthFactor, 0.0, kMaxScale);
  }
  if (!keepValid(src, before)) return false;
  BodyChange change;
  change.shaped(src);
  for (int k : s.children) change.placed(k);
  // The mirror image has the same proportions: its length follows by the same factor.
  const int partner = mirrorPartner(src);
  if (partner >= 0 && partner != src) {
    Segment& m = body_.segment(partner);
    m.length = std::clamp(m.length * f, kMinLength, kMaxLength);
    for (int k : m.children) change.placed(k);
  }
  syncMirrorsOf(src, -1, change);
  touched(change);
  finishShapedEdit(shaped, ShapeEditKind::Resize, -1, f, girthFactor, depthFactor);
  return true;
}

bool Editor::insertRing(int segment, int ring) {
  if (segment < 0 || segment >= body_.size()) return refuse("no such segment");
  const int src = editTarget(segment);
  Segment& s = body_.segment(src);
  const int count = static_cast<int>(s.rings.size());
  if (count < 2) return refuse("a segment needs two rings to insert one between them");
  if (ring < 0 || ring >= count) return refuse("no such ring");
  const int a = std::min(ring, count - 2);  // the new ring goes between a and a + 1
  std::optional<Ring> g = ringBetween(body_, src, a);
  if (!g) return refuse("the segment is in no chain");
  Scope scope(*this, "insert ring");
  const ShapedEdit shaped = startShapedEdit(segment, ShapeEditKind::Insert);
  const Segment before = s;
  s.rings.insert(s.rings.begin() + a + 1, std::move(*g));
  if (!finishShape(src, before, -1, true)) return false;
  finishShapedEdit(shaped, ShapeEditKind::Insert, a);
  return true;
}

bool Editor::deleteRing(int segment, int ring) {
  if (segment < 0 || segment >= body_.size()) return refuse("no such segment");
  const int src = editTarget(segment);
  Segment& s = body_.segment(src);
  if (ring < 0 || ring >= static_cast<int>(s.rings.size())) return refuse("no such ring");
  if (s.rings.size() <= 1) return refuse("the last ring of a segment cannot be deleted");
  Chain chain;
  int first = 0;
  if (!findChain(body_, src, chain, first)) return refuse("the segment is in no chain");
  if (chain.rings.size() <= 4) return refuse("a chain needs at least 4 rings");
  Scope scope(*this, "delete ring");
  const ShapedEdit shaped = startShapedEdit(segment, ShapeEditKind::Delete);
  const Segment before = s;
  s.rings.erase(s.rings.begin() + ring);
  if (!finishShape(src, before, -1, true)) return false;
  finishShapedEdit(shaped, ShapeEditKind::Delete, ring);
  return true;
}

bool Editor::applyRings(const std::map<std::string, std::vector<Ring>>& rings) {
  for (const auto& entry : rings) {
    if (body_.find(entry.first) < 0) {
      return refuse("the shape names a segment '" + entry.first + "' that the model does not have");
    }
  }
  Scope scope(*this, "load shape");
  std::vector<std::pair<int, Segment>> before;
  std::vector<ShapedEdit> shaped;
  bool topology = false;
  for (const auto& [name, list] : rings) {
    const int i = body_.find(name);
    const int src = editTarget(i);
    // Rings saved from a mirrored segment are its source's, mirrored back.
    std::vector<Ring> r = src != i ? mirroredRings(list) : list;
    Segment& s = body_.segment(src);
    bool other = r.size() != s.rings.size();
    for (size_t k = 0; k < r.size() && k < s.rings.size() && !other; ++k) {
      other = r[k].points.size() != s.rings[k].points.size();
    }
    if (other && !jointsShaping(i).empty()) {
      for (auto it = before.rbegin(); it != before.rend(); ++it)
        body_.segment(it->first) = it->second;
      return refuse("segment '" + name +
                    "' is shaped by standards with other rings: switch SHAPE off at its joint "
                    "to load rings of another layout");
    }
    topology = topology || other;
    shaped.push_back(startShapedEdit(i, ShapeEditKind::Shape));
    before.emplace_back(src, s);
    s.rings = std::move(r);
  }
  Body trial = body_;
  trial.syncMirrors();
  try {
    trial.validate();
  } catch (const ModelError& e) {
    for (auto it = before.rbegin(); it != before.rend(); ++it)
      body_.segment(it->first) = it->second;
    return refuse(e.what());
  }
  message_.clear();
  BodyChange change;
  for (const auto& [i, unused] : before) {
    change.shaped(i);
    syncMirrorsOf(i, -1, change);
  }
  if (topology) change.topology();
  touched(change);
  for (const ShapedEdit& e : shaped) finishShapedEdit(e, ShapeEditKind::Shape);
  return true;
}

bool Editor::allFinite(const Body& body) {
  if (!body.root.matrix().allFinite() || !std::isfinite(body.tension)) return false;
  for (const Segment& s : body.segments()) {
    if (!std::isfinite(s.length) || !s.restOffset.allFinite() || !s.restRotation.allFinite() ||
        !s.pose.allFinite()) {
      return false;
    }
    for (const Ring& r : s.rings) {
      if (!std::isfinite(r.tz) || !std::isfinite(r.tilt) || !std::isfinite(r.twist) ||
          !std::isfinite(r.sx) || !std::isfinite(r.sy)) {
        return false;
      }
      for (const Eigen::Vector2d& p : r.points) {
        if (!p.allFinite()) return false;
      }
    }
  }
  return true;
}

bool Editor::sameSegment(const Segment& a, const Segment& b) {
  if (a.name != b.name || a.parent != b.parent || a.children != b.children ||
      a.length != b.length || a.restOffset != b.restOffset || a.restRotation != b.restRotation ||
      a.pose != b.pose || a.mirrorOf != b.mirrorOf || a.rings.size() != b.rings.size()) {
    return false;
  }
  for (int k = 0; k < 3; ++k) {
    if (!sameLimit(a.limits[k], b.limits[k])) return false;
  }
  for (size_t r = 0; r < a.rings.size(); ++r) {
    if (!sameRing(a.rings[r], b.rings[r])) return false;
  }
  return true;
}

Body relocatedModel(const Body& body, const std::string& fromPath, const std::string& toPath) {
  namespace fs = std::filesystem;
  const fs::path from = fs::absolute(fs::path(fromPath)).parent_path();
  const fs::path to = fs::absolute(fs::path(toPath)).parent_path();
  Body out = body;
  if (from.lexically_normal() == to.lexically_normal()) return out;
  for (JointShapesRef& r : out.jointShapes) {
    const fs::path file(r.file);
    if (file.is_absolute()) continue;
    r.file = (from / file).lexically_normal().lexically_relative(to).string();
  }
  return out;
}

}  // namespace human
