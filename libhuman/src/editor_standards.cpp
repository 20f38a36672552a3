// The Editor's standard shapes (thesis 4.3.3, 6.2): SHAPE after every posture change, and
// edits of the segments it shapes kept in the standards, so that no posture change loses them.
#include <algorithm>
#include <cmath>

#include "editor_internal.h"
#include "human/units.h"

namespace human {
namespace {

// Prepares the standards; a grid that is no longer whole (a standard added off its nodes or
// one of its nodes deleted) changes to the radial basis, which takes scattered keys. Returns
// the note for the user ("" when nothing had to change). Throws ModelError when neither works.
std::string prepareOrScatter(JointShapes& js) {
  try {
    js.prepare();
    return "";
  } catch (const ModelError&) {
    if (js.method == Interpolator::RadialBasis) throw;
  }
  js.method = Interpolator::RadialBasis;
  js.prepare();
  return "; the standards no longer fill a grid, so SHAPE is now radial-basis";
}

std::string countText(size_t n) {
  return std::to_string(n) + (n == 1 ? " standard" : " standards");
}

}  // namespace

void Editor::setJointShapes(std::vector<JointShapes> joints, std::vector<int> groups) {
  joints_ = std::move(joints);
  if (groups.size() != joints_.size()) {
    groups.resize(joints_.size());
    for (size_t j = 0; j < groups.size(); ++j) groups[j] = static_cast<int>(j);
  }
  groups_ = std::move(groups);
  ++standardsRevision_;
}

std::vector<int> Editor::jointsShaping(int segment) const {
  std::vector<int> out;
  for (size_t j = 0; j < joints_.size(); ++j) {
    if (!joints_[j].enabled || !joints_[j].prepared()) continue;
    try {
      const std::vector<int> s = joints_[j].segmentsIn(body_);
      if (s[0] == segment || s[1] == segment) out.push_back(static_cast<int>(j));
    } catch (const ModelError&) {
    }
  }
  return out;
}

int Editor::editTarget(int segment) const {
  // A segment that standards shape is edited as it is drawn, even when it mirrors another:
  // its standards take the edit, and SHAPE then gives each side its own posture's rings.
  return jointsShaping(segment).empty() ? source(segment) : segment;
}

std::string Editor::jointName(int joint) const {
  const JointShapes& js = joints_[joint];
  return js.label.empty() ? js.child : js.label;
}

void Editor::reshape(const std::vector<int>& joints, BodyChange& change) {
  for (int j : joints) {
    const JointShapes& js = joints_[j];
    if (!js.enabled || !js.prepared()) continue;
    // Standards that no longer fit the joint's segments leave them as they are
    // (setShapeState checks before it writes).
    try {
      js.apply(body_);
      const std::vector<int> s = js.segmentsIn(body_);
      change.shaped(s[0]);
      change.shaped(s[1]);
    } catch (const ModelError&) {
    }
  }
}

void Editor::storeStandards(int joint, JointShapes next) {
  // Every joint reading the same standards takes them (each keeps its own names and side);
  // all are prepared before any is replaced, so a failure changes nothing.
  std::vector<std::pair<int, JointShapes>> members;
  for (size_t i = 0; i < joints_.size(); ++i) {
    if (groups_[i] != groups_[joint]) continue;
    JointShapes js = joints_[i];
    js.standards = next.standards;
    js.method = next.method;
    js.enabled = next.enabled;
    js.takeLayoutFrom(body_);
    js.prepare();
    members.emplace_back(static_cast<int>(i), std::move(js));
  }
  for (auto& [i, js] : members) joints_[i] = std::move(js);
  ++standardsRevision_;
}

void Editor::matchRingCounts(int joint, int segment, ShapeEditKind kind, int ring) {
  // The same segment on the other side (and in any joint sharing the standards) takes the
  // ring too, so that every joint of the group keeps the standards' layout; SHAPE then
  // writes its rings.
  const std::vector<int> own = joints_[joint].segmentsIn(body_);
  const int role = own[0] == segment ? 0 : 1;
  const size_t count = body_.segment(segment).rings.size();
  for (size_t i = 0; i < joints_.size(); ++i) {
    if (groups_[i] != groups_[joint]) continue;
    const int s = joints_[i].segmentsIn(body_)[role];
    std::vector<Ring>& rings = body_.segment(s).rings;
    if (s == segment || rings.size() == count) continue;
    if (kind == ShapeEditKind::Insert && ring < static_cast<int>(rings.size())) {
      rings.insert(rings.begin() + ring + 1, rings[ring]);
    } else if (kind == ShapeEditKind::Delete && ring < static_cast<int>(rings.size())) {
      rings.erase(rings.begin() + ring);
    }
  }
}

Editor::ShapedEdit Editor::startShapedEdit(int segment, ShapeEditKind kind) const {
  ShapedEdit e;
  e.segment = segment;
  for (int j : jointsShaping(segment)) e.before.emplace_back(j, joints_[j].stateOf(body_));
  if (!e.before.empty() && (kind == ShapeEditKind::Insert || kind == ShapeEditKind::Delete)) {
    e.body = body_;
  }
  return e;
}

void Editor::finishShapedEdit(const ShapedEdit& e, ShapeEditKind kind, int ring,
                              double lengthFactor, double girth, double depth) {
  if (e.before.empty()) {
    standardsNote_.clear();
    return;
  }
  std::vector<int> touchedJoints;
  std::string note;
  for (const auto& [j, before] : e.before) {
    JointShapes next = joints_[j];
    const std::vector<int> segs = next.segmentsIn(body_);
    const std::string name = jointName(j);
    const Eigen::VectorXd key = next.orientationOf(body_);
    const bool every = standardsEdit_ == StandardsEdit::Every;
    if (kind == ShapeEditKind::Insert || kind == ShapeEditKind::Delete) {
      // The ring goes in (or out of) every standard: each standard is put on a copy of the
      // body as it was, posed at its key, and the ring made there as INSERT RING makes it.
      for (StandardShape& st : next.standards) {
        Body b = e.body;
        next.setStateOf(b, st.state);
        Eigen::Vector3d parentPose, childPose;
        next.posesAt(b, st.key, &parentPose, &childPose);
        b.setPose(segs[0], parentPose);
        b.setPose(segs[1], childPose);
        std::vector<Ring>& rings = b.segment(e.segment).rings;
        if (kind == ShapeEditKind::Insert) {
          const std::optional<Ring> g = ringBetween(b, e.segment, ring);
          rings.insert(rings.begin() + ring + 1, g ? *g : rings[ring]);
        } else {
          rings.erase(rings.begin() + ring);
        }
        st.state = next.stateOf(b);
      }
      note = name + ": ring " + (kind == ShapeEditKind::Insert ? "inserted in" : "deleted from") +
             " all " + countText(next.standards.size());
    } else if (kind == ShapeEditKind::Resize && (every || lengthFactor != 1)) {
      // A longer segment is longer at every posture: its rings' places scale in every standard
      // (and its girth with them).
      const size_t first = e.segment == segs[0] ? 0 : next.ringsPerSegment[0];
      const size_t count = body_.segment(e.segment).rings.size();
      for (StandardShape& st : next.standards) {
        size_t k = 0;
        for (size_t r = 0; r < first; ++r) k += 5 + 2 * next.pointsPerRing[r];
        for (size_t r = first; r < first + count; ++r) {
          st.state[k] *= lengthFactor;
          st.state[k + 3] *= girth;
          st.state[k + 4] *= girth * depth;
          k += 5 + 2 * next.pointsPerRing[r];
        }
      }
      note = name + ": every standard edited (" + countText(next.standards.size()) + ")";
    } else if (every) {
      const std::vector<double> after = next.stateOf(body_);
      for (StandardShape& st : next.standards) {
        for (size_t k = 0; k < after.size(); ++k) st.state[k] += after[k] - before[k];
      }
      note = name + ": every standard edited (" + countText(next.standards.size()) + ")";
    } else {
      note = keepHere(j, next, "edited");
    }
    try {
      if (kind == ShapeEditKind::Insert || kind == ShapeEditKind::Delete) {
        matchRingCounts(j, e.segment, kind, ring);
        next.takeLayoutFrom(body_);
      }
      note += prepareOrScatter(next);
      storeStandards(j, std::move(next));
    } catch (const ModelError& err) {
      note = name + ": the edit is not kept in the standards (" + err.what() + ")";
    }
    for (size_t i = 0; i < joints_.size(); ++i) {
      if (groups_[i] == groups_[j]) touchedJoints.push_back(static_cast<int>(i));
    }
  }
  std::sort(touchedJoints.begin(), touchedJoints.end());
  touchedJoints.erase(std::unique(touchedJoints.begin(), touchedJoints.end()), touchedJoints.end());
  BodyChange change;
  if (kind == ShapeEditKind::Insert || kind == ShapeEditKind::Delete) change.topology();
  reshape(touchedJoints, change);
  touched(change);
  standardsNote_ = note;
}

// --- standards commands -----------------------------------------------------------------------

std::string Editor::keepHere(int joint, JointShapes& next, const char* verb) const {
  const Eigen::VectorXd key = next.orientationOf(body_);
  const std::string where = jointName(joint) + " " + keyText(next, key);
  const int at = next.standardAt(key);
  if (at >= 0) {
    next.standards[at].state = next.stateOf(body_);
    // A drag's first motion adds the standard and the rest edit it: the whole drag added it.
    const bool addedInCommand = static_cast<size_t>(joint) < jointsSnapshot_.size() &&
                                jointsSnapshot_[joint].standardAt(key) < 0;
    if (addedInCommand) {
      return where + ": new standard added (" + countText(next.standards.size()) + ")";
    }
    return where + ": standard " + std::to_string(at + 1) + " of " +
           std::to_string(next.standards.size()) + " " + verb;
  }
  StandardShape added;
  added.key = key;
  added.state = next.stateOf(body_);
  added.label = keyText(next, key);
  next.standards.push_back(std::move(added));
  return where + ": new standard added (" + countText(next.standards.size()) + ")";
}

bool Editor::commitStandards(int joint, JointShapes next, const std::string& note) {
  try {
    storeStandards(joint, std::move(next));
  } catch (const ModelError& e) {
    return refuse(e.what());
  }
  standardsNote_ = note;
  BodyChange change;
  for (size_t i = 0; i < joints_.size(); ++i) {
    if (groups_[i] == groups_[joint]) reshape({static_cast<int>(i)}, change);
  }
  touched(change);
  message_.clear();
  return true;
}

bool Editor::addStandardHere(int joint) {
  if (joint < 0 || joint >= static_cast<int>(joints_.size())) return refuse("no such joint");
  Scope scope(*this, "add standard");
  JointShapes next = joints_[joint];
  try {
    std::string note = keepHere(joint, next, "replaced");
    note += prepareOrScatter(next);
    return commitStandards(joint, std::move(next), note);
  } catch (const ModelError& e) {
    return refuse(e.what());
  }
}

bool Editor::replaceStandard(int joint, int k) {
  if (joint < 0 || joint >= static_cast<int>(joints_.size())) return refuse("no such joint");
  if (k < 0 || k >= static_cast<int>(joints_[joint].standards.size())) {
    return refuse("no such standard");
  }
  Scope scope(*this, "replace standard");
  JointShapes next = joints_[joint];
  next.standards[k].state = next.stateOf(body_);
  return commitStandards(joint, std::move(next),
                         jointName(joint) + ": standard " + std::to_string(k + 1) + " replaced");
}

bool Editor::deleteStandard(int joint, int k) {
  if (joint < 0 || joint >= static_cast<int>(joints_.size())) return refuse("no such joint");
  JointShapes next = joints_[joint];
  if (k < 0 || k >= static_cast<int>(next.standards.size())) return refuse("no such standard");
  if (next.standards.size() == 1) {
    return refuse("the last standard of a joint cannot be deleted (switch SHAPE off instead)");
  }
  Scope scope(*this, "delete standard");
  next.standards.erase(next.standards.begin() + k);
  try {
    const std::string note = jointName(joint) + ": standard " + std::to_string(k + 1) +
                             " deleted (" + countText(next.standards.size()) + " left)" +
                             prepareOrScatter(next);
    return commitStandards(joint, std::move(next), note);
  } catch (const ModelError& e) {
    return refuse(e.what());
  }
}

bool Editor::poseAtStandard(int joint, int k) {
  if (joint < 0 || joint >= static_cast<int>(joints_.size())) return refuse("no such joint");
  const JointShapes& js = joints_[joint];
  if (k < 0 || k >= static_cast<int>(js.standards.size())) return refuse("no such standard");
  try {
    const std::vector<int> segs = js.segmentsIn(body_);
    Eigen::Vector3d parentPose, childPose;
    js.posesAt(body_, js.standards[k].key, &parentPose, &childPose);
    Scope scope(*this, "go to standard");
    bool clamped = setPose(segs[0], parentPose).clamped();
    clamped = setPose(segs[1], childPose).clamped() || clamped;
    standardsNote_ = jointName(joint) + ": standard " + std::to_string(k + 1) + " of " +
                     std::to_string(js.standards.size()) + ", " + keyText(js, js.standards[k].key) +
                     (clamped ? " (clamped to the joint limits)" : "");
  } catch (const ModelError& e) {
    return refuse(e.what());
  }
  message_.clear();
  return true;
}

bool Editor::setInterpolationEnabled(int joint, bool on) {
  if (joint < 0 || joint >= static_cast<int>(joints_.size())) return refuse("no such joint");
  if (joints_[joint].enabled == on) return true;
  Scope scope(*this, on ? "interpolation on" : "interpolation off");
  JointShapes next = joints_[joint];
  next.enabled = on;
  try {
    storeStandards(joint, std::move(next));
  } catch (const ModelError& e) {
    return refuse(e.what());
  }
  standardsNote_ = jointName(joint) + (on ? ": SHAPE on" : ": SHAPE off (no interpolation)");
  BodyChange change;
  for (size_t i = 0; i < joints_.size(); ++i) {
    if (groups_[i] != groups_[joint]) continue;
    reshape({static_cast<int>(i)}, change);
    if (on) continue;
    // Without SHAPE a mirror image's rings are its source's again, as the model file has them.
    for (int s : joints_[i].segmentsIn(body_)) {
      const int src = body_.segment(s).mirrorOf;
      if (src < 0) continue;
      body_.segment(s).rings = mirroredRings(body_.segment(src).rings);
      change.shaped(s);
    }
  }
  touched(change);
  message_.clear();
  return true;
}

bool Editor::setInterpolator(int joint, Interpolator method) {
  if (joint < 0 || joint >= static_cast<int>(joints_.size())) return refuse("no such joint");
  JointShapes next = joints_[joint];
  next.method = method;
  try {
    next.prepare();
  } catch (const ModelError& e) {
    return refuse(e.what());
  }
  Scope scope(*this, "choose interpolator");
  return commitStandards(joint, std::move(next),
                         jointName(joint) + ": SHAPE is " + toString(method));
}

}  // namespace human
