#include "human/retarget.h"

#include <cmath>
#include <sstream>

#include "human/format.h"
#include "json_reader.h"

namespace human {
namespace {

constexpr int kVersion = 1;
constexpr size_t kMaxBytes = 1u << 20;  // each JSON value costs about 130 bytes parsed
constexpr size_t kMaxEntries = 10000;

using json::Value;
using Type = json::Value::Type;

const Eigen::Vector3d kZ = Eigen::Vector3d::UnitZ();

bool parseAxis(const std::string& s, Eigen::Vector3d& out) {
  std::string t = s;
  double sign = 1;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) {
    sign = t[0] == '-' ? -1 : 1;
    t = t.substr(1);
  }
  if (t == "x" || t == "X")
    out = sign * Eigen::Vector3d::UnitX();
  else if (t == "y" || t == "Y")
    out = sign * Eigen::Vector3d::UnitY();
  else if (t == "z" || t == "Z")
    out = sign * Eigen::Vector3d::UnitZ();
  else
    return false;
  return true;
}

std::string axisName(const Eigen::Vector3d& v) {
  const char* names = "xyz";
  for (int k = 0; k < 3; ++k) {
    if (v[k] != 0) return std::string(v[k] > 0 ? "+" : "-") + names[k];
  }
  return "?";
}

// The name after the last ':' ("mixamorig:Hips" -> "Hips").
std::string bareName(const std::string& n) {
  const size_t c = n.rfind(':');
  return c == std::string::npos ? n : n.substr(c + 1);
}

// A joint by exact name, or else the one whose bare name is `n`; -1 when none or ambiguous.
int resolveJoint(const Bvh& bvh, const std::string& n) {
  const int exact = bvh.find(n);
  if (exact >= 0) return exact;
  int found = -1;
  for (size_t i = 0; i < bvh.joints.size(); ++i) {
    if (bareName(bvh.joints[i].name) == n) {
      if (found >= 0) return -1;
      found = static_cast<int>(i);
    }
  }
  return found;
}

bool isBelow(const Bvh& bvh, int j, int ancestor) {
  for (int k = bvh.joints[j].parent; k >= 0; k = bvh.joints[k].parent) {
    if (k == ancestor) return true;
  }
  return false;
}

std::string placeOf(const BvhMap& map, const BvhMapEntry& e) {
  if (e.line > 0) {
    return map.source + ":" + std::to_string(e.line) + ":" + std::to_string(e.column) + ": ";
  }
  return map.source + ": ";
}

BvhMap builtIn(const char* name, const char* source,
               std::initializer_list<std::array<const char*, 3>> rows) {
  BvhMap m;
  m.name = name;
  m.source = source;
  m.skipMissing = true;
  for (const auto& r : rows) m.entries.push_back({r[0], r[1], r[2], 0, 0});
  return m;
}

// The smallest rotation taking unit vector `from` onto unit vector `to`; half a turn about an
// axis at right angles to `from` when they are opposite.
Eigen::Matrix3d minimalRotation(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d axis = from.cross(to);
  const double s = axis.norm(), c = from.dot(to);
  if (s < 1e-15) {
    if (c > 0) return Eigen::Matrix3d::Identity();
    const Eigen::Vector3d other =
        std::abs(from.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    return Eigen::AngleAxisd(M_PI, from.cross(other).normalized()).toRotationMatrix();
  }
  return Eigen::AngleAxisd(std::atan2(s, c), axis / s).toRotationMatrix();
}

}  // namespace

BvhMap parseBvhMap(const std::string& text, const std::string& name) {
  const json::Reader rd(name);
  const Value doc = json::parse(text, name);
  rd.expectType(doc, Type::Object, "the BVH map file");
  rd.allowOnly(doc,
               {"format", "version", "name", "notes", "bvh_up", "bvh_forward", "scale", "translate",
                "joints"},
               "the BVH map file");
  rd.header(doc, "human-bvh-map", kVersion, "the BVH map file");
  BvhMap m;
  m.source = name;
  if (const Value* n = doc.find("name")) m.name = rd.string(*n, "\"name\"");
  if (const Value* n = doc.find("notes")) {
    rd.expectType(*n, Type::Array, "\"notes\"");
    for (const Value& s : n->items) rd.string(s, "a note");
  }
  if (const Value* u = doc.find("bvh_up")) {
    if (!parseAxis(rd.string(*u, "\"bvh_up\""), m.up)) {
      rd.fail(*u, "\"bvh_up\" must be one of +x, -x, +y, -y, +z, -z");
    }
  }
  if (const Value* f = doc.find("bvh_forward")) {
    if (!parseAxis(rd.string(*f, "\"bvh_forward\""), m.forward)) {
      rd.fail(*f, "\"bvh_forward\" must be one of +x, -x, +y, -y, +z, -z");
    }
    if (m.forward.dot(m.up) != 0) rd.fail(*f, "\"bvh_forward\" must be at right angles to up");
  }
  if (const Value* s = doc.find("scale")) {
    if (s->type == Type::String) {
      if (s->string != "auto") rd.fail(*s, "\"scale\" must be a positive number or \"auto\"");
    } else {
      const double k = rd.number(*s, "\"scale\"");
      if (!(k > 0)) rd.fail(*s, "\"scale\" must be positive");
      m.scale = k;
    }
  }
  if (const Value* t = doc.find("translate")) m.translate = rd.vec3(*t, "\"translate\"");
  const Value& joints = rd.require(doc, "joints", "the BVH map file");
  rd.expectType(joints, Type::Array, "\"joints\"");
  if (joints.items.empty()) rd.fail(joints, "the map lists no joints");
  if (joints.items.size() > kMaxEntries) {
    rd.fail(joints, "more than " + std::to_string(kMaxEntries) + " entries");
  }
  for (const Value& e : joints.items) {
    rd.expectType(e, Type::Object, "an entry of \"joints\"");
    rd.allowOnly(e, {"joint", "segment", "to"}, "an entry of \"joints\"");
    BvhMapEntry en;
    en.joint = rd.string(rd.require(e, "joint", "an entry"), "\"joint\"");
    en.segment = rd.string(rd.require(e, "segment", "an entry"), "\"segment\"");
    if (const Value* to = e.find("to")) en.to = rd.string(*to, "\"to\"");
    if (en.joint.empty() || en.segment.empty()) rd.fail(e, "\"joint\" and \"segment\" need names");
    for (const BvhMapEntry& other : m.entries) {
      if (other.segment == en.segment) {
        rd.fail(e, "segment '" + en.segment + "' is mapped twice (first at line " +
                       std::to_string(other.line) + ")");
      }
    }
    en.line = e.line;
    en.column = e.column;
    m.entries.push_back(std::move(en));
  }
  return m;
}

BvhMap loadBvhMap(const std::string& path) {
  return parseBvhMap(readFile(path, kMaxBytes, "a BVH map file"), path);
}

std::string formatBvhMap(const BvhMap& m) {
  std::ostringstream o;
  o << "{\n  \"format\": \"human-bvh-map\",\n  \"version\": " << kVersion << ",\n";
  if (!m.name.empty()) o << "  \"name\": " << json::quote(m.name) << ",\n";
  o << "  \"bvh_up\": \"" << axisName(m.up) << "\",\n  \"bvh_forward\": \"" << axisName(m.forward)
    << "\",\n";
  o << "  \"scale\": " << (m.scale ? formatNumber(*m.scale) : std::string("\"auto\"")) << ",\n";
  o << "  \"translate\": " << formatVector(m.translate) << ",\n  \"joints\": [";
  for (size_t i = 0; i < m.entries.size(); ++i) {
    const BvhMapEntry& e = m.entries[i];
    o << (i ? ",\n" : "\n") << "    {\"joint\": " << json::quote(e.joint)
      << ", \"segment\": " << json::quote(e.segment);
    if (!e.to.empty()) o << ", \"to\": " << json::quote(e.to);
    o << "}";
  }
  o << "\n  ]\n}\n";
  return o.str();
}

BvhMap cmuBvhMap() {
  return builtIn("CMU", "built-in CMU map",
                 {{"LowerBack", "pelvis", "Spine"},
                  {"Spine", "lower_torso", "Spine1"},
                  {"Spine1", "upper_torso", "Neck1"},
                  {"Neck1", "neck", "Head"},
                  {"Head", "head", "Head_End"},
                  {"RightShoulder", "right_clavicle", "RightArm"},
                  {"RightArm", "right_upper_arm", "RightForeArm"},
                  {"RightForeArm", "right_forearm", "RightHand"},
                  {"RightHand", "right_hand", "RightHandIndex1"},
                  {"LeftShoulder", "left_clavicle", "LeftArm"},
                  {"LeftArm", "left_upper_arm", "LeftForeArm"},
                  {"LeftForeArm", "left_forearm", "LeftHand"},
                  {"LeftHand", "left_hand", "LeftHandIndex1"},
                  {"RHipJoint", "right_hip", "RightUpLeg"},
                  {"RightUpLeg", "right_thigh", "RightLeg"},
                  {"RightLeg", "right_shank", "RightFoot"},
                  {"RightFoot", "right_foot", "RightToeBase"},
                  {"LHipJoint", "left_hip", "LeftUpLeg"},
                  {"LeftUpLeg", "left_thigh", "LeftLeg"},
                  {"LeftLeg", "left_shank", "LeftFoot"},
                  {"LeftFoot", "left_foot", "LeftToeBase"}});
}

BvhMap mixamoBvhMap() {
  return builtIn("Mixamo", "built-in Mixamo map",
                 {{"Hips", "pelvis", "Spine"},
                  {"Spine", "lower_torso", "Spine2"},
                  {"Spine2", "upper_torso", "Neck"},
                  {"Neck", "neck", "Head"},
                  {"Head", "head", "HeadTop_End"},
                  {"RightShoulder", "right_clavicle", "RightArm"},
                  {"RightArm", "right_upper_arm", "RightForeArm"},
                  {"RightForeArm", "right_forearm", "RightHand"},
                  {"RightHand", "right_hand", "RightHandMiddle1"},
                  {"LeftShoulder", "left_clavicle", "LeftArm"},
                  {"LeftArm", "left_upper_arm", "LeftForeArm"},
                  {"LeftForeArm", "left_forearm", "LeftHand"},
                  {"LeftHand", "left_hand", "LeftHandMiddle1"},
                  {"Hips", "right_hip", "RightUpLeg"},
                  {"RightUpLeg", "right_thigh", "RightLeg"},
                  {"RightLeg", "right_shank", "RightFoot"},
                  {"RightFoot", "right_foot", "RightToeBase"},
                  {"Hips", "left_hip", "LeftUpLeg"},
                  {"LeftUpLeg", "left_thigh", "LeftLeg"},
                  {"LeftLeg", "left_shank", "LeftFoot"},
                  {"LeftFoot", "left_foot", "LeftToeBase"}});
}

namespace {

// The child segment of `s` that starts at its distal joint, or -1.
int childAtDistal(const Body& body, int s, const std::vector<Eigen::Isometry3d>& world) {
  const Eigen::Vector3d distal = world[s] * Eigen::Vector3d(0, 0, body.segment(s).length);
  for (int c : body.segment(s).children) {
    if ((world[c].translation() - distal).norm() < 1e-12) return c;
  }
  return -1;
}

// The figure at pose 0 (its rest), with the model's root.
std::vector<Eigen::Isometry3d> restTransforms(const Body& body) {
  Body rest = body;
  for (int i = 0; i < rest.size(); ++i) rest.segment(i).pose.setZero();
  return rest.worldTransforms();
}

}  // namespace

BvhMap identityBvhMap(const Body& body) {
  BvhMap m;
  m.name = "figure";
  m.source = "built-in map of a BVH made from the figure";
  m.skipMissing = true;
  const auto rest = restTransforms(body);
  for (int s : body.preorder()) {
    const int c = childAtDistal(body, s, rest);
    m.entries.push_back({body.segment(s).name, body.segment(s).name,
                         c >= 0 ? body.segment(c).name : body.segment(s).name + "_End", 0, 0});
  }
  return m;
}

BvhMap defaultBvhMap(const Bvh& bvh, const Body& body) {
  const BvhMap candidates[] = {cmuBvhMap(), mixamoBvhMap(), identityBvhMap(body)};
  const int root = body.preorder().empty() ? -1 : body.preorder().front();
  int best = -1, bestCount = 0;
  for (int k = 0; k < 3; ++k) {
    int count = 0;
    bool rootMapped = false;
    for (const BvhMapEntry& e : candidates[k].entries) {
      const int s = body.find(e.segment);
      if (s < 0 || resolveJoint(bvh, e.joint) < 0 || resolveJoint(bvh, e.to) < 0) continue;
      ++count;
      rootMapped = rootMapped || s == root;
    }
    if (rootMapped && count > bestCount) {
      best = k;
      bestCount = count;
    }
  }
  if (best < 0) {
    throw ParseError(bvh.source +
                     ":1:1: no built-in map (CMU, Mixamo or the figure's own names) fits this "
                     "BVH's joint names; give a map file with --bvh-map");
  }
  return candidates[best];
}

BvhRetarget::BvhRetarget(const Body& body, const Bvh& bvh, const BvhMap& map)
    : body_(body), bvh_(bvh), targetOf_(body.size(), -1) {
  const Eigen::Vector3d right = map.forward.cross(map.up);
  axes_.row(0) = right.transpose();
  axes_.row(1) = map.forward.transpose();
  axes_.row(2) = map.up.transpose();
  translate_ = map.translate;
  if (map.up.norm() != 1 || map.forward.norm() != 1 || map.up.dot(map.forward) != 0) {
    throw ParseError(map.source + ": the BVH's up and forward axes must be at right angles");
  }

  struct Resolved {
    const BvhMapEntry* entry;
    int segment, joint, to;
  };
  std::vector<Resolved> resolved;
  for (const BvhMapEntry& e : map.entries) {
    const int s = body.find(e.segment);
    const int a = resolveJoint(bvh, e.joint);
    const int b = e.to.empty() ? -2 : resolveJoint(bvh, e.to);
    if (s < 0 || a < 0 || b == -1) {
      if (map.skipMissing) continue;
      if (s < 0)
        throw ParseError(placeOf(map, e) + "segment '" + e.segment + "' is not in the model");
      if (a < 0) {
        throw ParseError(placeOf(map, e) + "joint '" + e.joint + "' is not in " + bvh.source);
      }
      throw ParseError(placeOf(map, e) + "joint '" + e.to + "' is not in " + bvh.source);
    }
    if (targetOf_[s] >= 0)
      throw ParseError(placeOf(map, e) + "segment '" + e.segment + "' is mapped twice");
    targetOf_[s] = static_cast<int>(resolved.size());
    resolved.push_back({&e, s, a, b});
  }
  // An omitted "to": the joint's only child, or the child above the joint of a mapped child
  // segment.
  for (Resolved& r : resolved) {
    if (r.to != -2) continue;
    const BvhJoint& j = bvh.joints[r.joint];
    if (j.children.size() == 1) {
      r.to = j.children[0];
      continue;
    }
    for (int c : body.segment(r.segment).children) {
      if (targetOf_[c] < 0) continue;
      const int cj = resolved[targetOf_[c]].joint;
      for (int k : j.children) {
        if (k == cj || isBelow(bvh, cj, k)) r.to = k;
      }
      if (r.to >= 0) break;
    }
    if (r.to < 0) {
      throw ParseError(placeOf(map, *r.entry) + "joint '" + j.name + "' has " +
                       std::to_string(j.children.size()) +
                       " children; say with \"to\" which one segment '" +
                       body.segment(r.segment).name + "' points to");
    }
  }
  const std::vector<int> order = body.preorder();
  const int root = order.front();
  if (targetOf_[root] < 0) {
    throw ParseError(map.source + ": the map must drive the figure's root segment '" +
                     body.segment(root).name + "'");
  }

  const std::vector<Eigen::Isometry3d> rest = bvh.pose(-1);
  const std::vector<Eigen::Isometry3d> figureRest = restTransforms(body);
  restWorld_.resize(body.size());
  for (int i = 0; i < body.size(); ++i) restWorld_[i] = figureRest[i].linear();
  double extent = 0;
  for (const auto& t : rest) extent = std::max(extent, t.translation().norm());

  std::vector<Target> byOrder;
  double figureLength = 0, bvhLength = 0;
  std::vector<int> newIndex(body.size(), -1);
  for (int s : order) {
    if (targetOf_[s] < 0) continue;
    const Resolved& r = resolved[targetOf_[s]];
    if (r.to == r.joint || !isBelow(bvh, r.to, r.joint)) {
      throw ParseError(placeOf(map, *r.entry) + "joint '" + bvh.joints[r.to].name +
                       "' is not below joint '" + bvh.joints[r.joint].name + "'");
    }
    const Eigen::Vector3d bone = rest[r.to].translation() - rest[r.joint].translation();
    if (bone.norm() <= 1e-9 * (1 + extent)) {
      throw ParseError(placeOf(map, *r.entry) + "the bone from '" + bvh.joints[r.joint].name +
                       "' to '" + bvh.joints[r.to].name +
                       "' has no length in the BVH's rest pose; choose another \"to\"");
    }
    Target t;
    t.segment = s;
    t.joint = r.joint;
    t.to = r.to;
    t.align = minimalRotation(restWorld_[s] * kZ, (axes_ * bone).normalized());
    newIndex[s] = static_cast<int>(byOrder.size());
    byOrder.push_back(t);
    figureLength += body.segment(s).length;
    bvhLength += bone.norm();
  }
  targets_ = std::move(byOrder);
  targetOf_ = newIndex;
  if (map.scale) {
    scale_ = *map.scale;
  } else if (figureLength > 0) {
    scale_ = figureLength / bvhLength;
  } else {
    throw ParseError(map.source + ": the mapped segments have no length; give \"scale\"");
  }
}

Eigen::Vector3d BvhRetarget::toFigure(const Eigen::Vector3d& p) const {
  return scale_ * (axes_ * p) + translate_;
}

std::vector<Eigen::Matrix3d> BvhRetarget::solve(const std::vector<Eigen::Isometry3d>& pose) const {
  std::vector<Eigen::Matrix3d> world(body_.size());
  const Eigen::Matrix3d rootR = body_.root.linear();
  for (int s : body_.preorder()) {
    const Segment& seg = body_.segment(s);
    const Eigen::Matrix3d frame =
        (seg.parent < 0 ? rootR : world[seg.parent]) * jointRotation(seg.restRotation);
    const int ti = targetOf_[s];
    if (ti < 0) {
      world[s] = frame * jointRotation(seg.pose);
      continue;
    }
    const Target& t = targets_[ti];
    const Eigen::Matrix3d q = axes_ * pose[t.joint].linear() * axes_.transpose();
    const Eigen::Matrix3d guess = q * t.align * restWorld_[s];
    const Eigen::Vector3d bone = pose[t.to].translation() - pose[t.joint].translation();
    Eigen::Matrix3d r = guess;
    if (bone.norm() > 0) r = minimalRotation(guess * kZ, (axes_ * bone).normalized()) * guess;
    if (seg.parent < 0) {
      world[s] = r;  // the root's orientation goes into the root placement
    } else {
      world[s] = frame * jointRotation(jointAngles(frame.transpose() * r));
    }
  }
  return world;
}

Posture BvhRetarget::posture(int f) const {
  const std::vector<Eigen::Isometry3d> pose = bvh_.pose(f);
  const std::vector<Eigen::Matrix3d> world = solve(pose);
  Posture p;
  p.model = body_.name;
  p.source = bvh_.source + (f < 0 ? " rest pose" : " frame " + std::to_string(f));
  p.clampToLimits = false;
  const int root = body_.preorder().front();
  const Target& rt = targets_[targetOf_[root]];
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
  placement.translate(toFigure(pose[rt.joint].translation()));
  placement.rotate(world[root] * jointRotation(body_.segment(root).restRotation).transpose());
  p.root = RootPlacement::of(placement);
  for (const Target& t : targets_) {
    const Segment& seg = body_.segment(t.segment);
    Eigen::Vector3d angles = Eigen::Vector3d::Zero();
    if (seg.parent >= 0) {
      const Eigen::Matrix3d frame = world[seg.parent] * jointRotation(seg.restRotation);
      angles = jointAngles(frame.transpose() * world[t.segment]);
    }
    p.joints.push_back({seg.name, angles, 0, 0});
  }
  return p;
}

Body BvhRetarget::fittedBody() const {
  Body out = body_;
  out.syncMirrors();
  for (int i = 0; i < out.size(); ++i) out.segment(i).mirrorOf = -1;
  const std::vector<Eigen::Isometry3d> rest = bvh_.pose(-1);
  for (const Target& t : targets_) {
    Segment& s = out.segment(t.segment);
    const double length = scale_ * (rest[t.to].translation() - rest[t.joint].translation()).norm();
    if (s.length > 0) {
      for (Ring& r : s.rings) r.tz *= length / s.length;
    }
    s.length = length;
  }
  // Place each mapped segment's proximal joint where the BVH's rest pose puts its joint, in the
  // frame its parent has when the figure takes that rest pose.
  const std::vector<Eigen::Matrix3d> world = solve(rest);
  std::vector<Eigen::Vector3d> proximal(out.size());
  for (int s : out.preorder()) {
    Segment& seg = out.segment(s);
    const int ti = targetOf_[s];
    if (seg.parent < 0) {
      proximal[s] = toFigure(rest[targets_[ti].joint].translation());
      continue;
    }
    const Segment& parent = out.segment(seg.parent);
    const Eigen::Vector3d distal = proximal[seg.parent] + parent.length * (world[seg.parent] * kZ);
    if (ti >= 0) {
      seg.restOffset = world[seg.parent].transpose() *
                       (toFigure(rest[targets_[ti].joint].translation()) - distal);
    }
    proximal[s] = distal + world[seg.parent] * seg.restOffset;
  }
  return out;
}

Bvh bvhFromPostures(const Body& body, const std::vector<Posture>& frames, double frameTime) {
  // BVH axes from the figure's: Y up, facing +Z, so x_bvh = -x, y_bvh = z, z_bvh = y.
  Eigen::Matrix3d toBvh;
  toBvh << -1, 0, 0, 0, 0, 1, 0, 1, 0;
  const double cm = 100;
  const std::vector<Eigen::Isometry3d> rest = restTransforms(body);
  const std::vector<int> order = body.preorder();
  Bvh b;
  b.source = "figure";
  b.frameTime = frameTime;
  std::vector<int> jointOf(body.size(), -1);
  for (int s : order) {
    BvhJoint j;
    const Segment& seg = body.segment(s);
    j.name = seg.name;
    j.parent = seg.parent < 0 ? -1 : jointOf[seg.parent];
    if (seg.parent >= 0) {
      j.offset = cm * toBvh * (rest[s].translation() - rest[seg.parent].translation());
    }
    if (seg.parent < 0) {
      j.channels = {BvhChannel::Xposition, BvhChannel::Yposition, BvhChannel::Zposition};
    }
    for (BvhChannel c : {BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation}) {
      j.channels.push_back(c);
    }
    j.firstChannel = b.channels;
    b.channels += static_cast<int>(j.channels.size());
    jointOf[s] = static_cast<int>(b.joints.size());
    if (j.parent >= 0) b.joints[j.parent].children.push_back(jointOf[s]);
    b.joints.push_back(std::move(j));
  }
  for (int s : order) {
    if (childAtDistal(body, s, rest) >= 0) continue;
    BvhJoint e;
    e.name = body.segment(s).name + "_End";
    e.parent = jointOf[s];
    e.endSite = true;
    e.offset = cm * toBvh * (rest[s].linear() * Eigen::Vector3d(0, 0, body.segment(s).length));
    b.joints[e.parent].children.push_back(static_cast<int>(b.joints.size()));
    b.joints.push_back(std::move(e));
  }
  b.frames = static_cast<int>(frames.size());
  for (const Posture& p : frames) {
    Body posed = body;
    applyPosture(posed, p);
    const std::vector<Eigen::Isometry3d> w = posed.worldTransforms();
    std::vector<Eigen::Matrix3d> g(body.size());
    for (int s : order) {
      const Segment& seg = body.segment(s);
      // The joint's rotation away from the rest pose, in BVH axes, relative to its parent's.
      g[s] = toBvh * (w[s].linear() * rest[s].linear().transpose()) * toBvh.transpose();
      const Eigen::Matrix3d local = seg.parent < 0 ? g[s] : g[seg.parent].transpose() * g[s];
      const Eigen::Vector3d zxy = degrees(local.eulerAngles(2, 0, 1));
      if (seg.parent < 0) {
        const Eigen::Vector3d t = cm * toBvh * w[s].translation();
        b.motion.insert(b.motion.end(), {t.x(), t.y(), t.z()});
      }
      b.motion.insert(b.motion.end(), {zxy[0], zxy[1], zxy[2]});
    }
  }
  return b;
}

}  // namespace human
