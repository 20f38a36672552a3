#include "human/slots.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <mutex>
#include <sstream>

#include "human/format.h"
#include "human/posture.h"
#include "human/read_file.h"
#include "json_reader.h"

namespace human {
namespace {

// Slot files hold one model's posture or two segments' rings: a few hundred KB at most.
constexpr size_t kMaxSlotBytes = 16u << 20;
using json::Value;
using Type = json::Value::Type;

// The reader of the slot formats before human-posture: old posture slots and shape slots.
class SlotReader {
 public:
  explicit SlotReader(std::string name) : name_(std::move(name)) {}
  [[noreturn]] void fail(const Value& v, const std::string& what) const {
    throw ParseError(name_ + ":" + std::to_string(v.line) + ":" + std::to_string(v.column) + ": " +
                     what);
  }
  const Value& member(const Value& obj, const char* key, Type t) const {
    const Value* v = obj.find(key);
    if (!v) fail(obj, std::string("needs the member \"") + key + "\"");
    if (v->type != t) {
      fail(*v, std::string("\"") + key + "\" must be " + json::typeName(t) + ", not " +
                   json::typeName(v->type));
    }
    return *v;
  }
  double number(const Value& v) const {
    if (v.type != Type::Number)
      fail(v, std::string("expected a number, not ") + json::typeName(v.type));
    if (!std::isfinite(v.number)) fail(v, "the number is not finite");
    return v.number;
  }
  std::vector<double> numbers(const Value& v, size_t count) const {
    if (v.type != Type::Array || v.items.size() != count) {
      fail(v, "expected an array of " + std::to_string(count) + " numbers");
    }
    std::vector<double> out;
    for (const Value& x : v.items) out.push_back(number(x));
    return out;
  }
  void format(const Value& doc, const char* expected) const {
    if (doc.type != Type::Object) fail(doc, "a slot file is a JSON object");
    const Value& f = member(doc, "format", Type::String);
    if (f.string != expected) fail(f, std::string("the format must be \"") + expected + "\"");
    const Value& v = member(doc, "version", Type::Number);
    if (v.number != 1) fail(v, "only version 1 is known");
  }
  Eigen::Isometry3d root(const Value& v) const {
    const std::vector<double> p = numbers(member(v, "position", Type::Array), 3);
    const std::vector<double> m = numbers(member(v, "rotation_matrix", Type::Array), 9);
    Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) r.linear()(a, b) = m[3 * a + b];
    }
    const Eigen::Matrix3d q = r.linear();
    if ((q * q.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 || q.determinant() < 0) {
      fail(v, "rotation_matrix is not a rotation");
    }
    r.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    return r;
  }
  Ring ring(const Value& v) const {
    if (v.type != Type::Object) fail(v, "a ring is an object");
    Ring r;
    r.tz = number(member(v, "tz", Type::Number));
    r.tilt = radians(number(member(v, "tilt_deg", Type::Number)));
    r.twist = radians(number(member(v, "twist_deg", Type::Number)));
    r.sx = number(member(v, "sx", Type::Number));
    r.sy = number(member(v, "sy", Type::Number));
    const Value& pts = member(v, "points", Type::Array);
    if (pts.items.size() > 1000) fail(pts, "more than 1000 points");
    for (const Value& p : pts.items) {
      const std::vector<double> xy = numbers(p, 2);
      r.points.emplace_back(xy[0], xy[1]);
    }
    return r;
  }

 private:
  std::string name_;
};

}  // namespace

PostureSlot postureOf(const Body& body) {
  PostureSlot p;
  for (const Segment& s : body.segments()) p.poses[s.name] = s.pose;
  p.root = body.root;
  p.model = body.name;
  return p;
}

ShapeSlot shapeOf(const Body& body, int child) {
  ShapeSlot s;
  const Segment& c = body.segment(child);
  s.child = c.name;
  s.key = c.pose;
  s.rings[c.name] = c.rings;
  if (c.parent >= 0) {
    const Segment& p = body.segment(c.parent);
    s.parent = p.name;
    s.parentTwist = p.pose.z();
    s.rings[p.name] = p.rings;
  }
  return s;
}

std::string formatPostureSlot(const PostureSlot& slot) {
  Posture p;
  p.model = slot.model;
  if (slot.setsRoot) p.root = RootPlacement::of(slot.root);
  for (const auto& [name, angles] : slot.poses) p.joints.push_back({name, angles, 0, 0});
  return formatPosture(p);
}

std::string formatShapeSlot(const ShapeSlot& slot) {
  std::ostringstream o;
  o << "{\n  \"format\": \"human-shape-slot\",\n  \"version\": 1,\n  \"child\": "
    << json::quote(slot.child) << ",\n  \"parent\": " << json::quote(slot.parent)
    << ",\n  \"key_deg\": " << formatDegreesVector(slot.key)
    << ",\n  \"parent_rz_deg\": " << formatDegrees(slot.parentTwist) << ",\n  \"rings\": {";
  bool first = true;
  for (const auto& [name, rings] : slot.rings) {
    o << (first ? "\n    " : ",\n    ") << json::quote(name) << ": [";
    for (size_t r = 0; r < rings.size(); ++r)
      o << (r ? ",\n      " : "\n      ") << json::formatRing(rings[r]);
    o << "\n    ]";
    first = false;
  }
  o << "\n  }\n}\n";
  return o.str();
}

namespace {

PostureSlot parseOldPostureSlot(const Value& doc, const std::string& name) {
  const SlotReader rd(name);
  rd.format(doc, "human-posture-slot");
  PostureSlot p;
  p.root = rd.root(rd.member(doc, "root", Type::Object));
  const Value& poses = rd.member(doc, "pose_deg", Type::Object);
  for (const auto& [segment, v] : poses.members) {
    const std::vector<double> a = rd.numbers(v, 3);
    p.poses[segment] = radians(Eigen::Vector3d(a[0], a[1], a[2]));
  }
  p.notice = name +
             ": an old posture slot file (human-posture-slot); it loads as before, and saving "
             "into the slot writes a human-posture file";
  static std::once_flag told;
  std::call_once(told, [&] { std::fprintf(stderr, "human: %s\n", p.notice.c_str()); });
  return p;
}

}  // namespace

PostureSlot parsePostureSlot(const std::string& text, const std::string& name) {
  const Value doc = json::parse(text, name);
  const Value* format = doc.type == Type::Object ? doc.find("format") : nullptr;
  if (format && format->type == Type::String && format->string == "human-posture-slot") {
    return parseOldPostureSlot(doc, name);
  }
  const Posture posture = parsePosture(text, name);
  PostureSlot p;
  p.model = posture.model;
  p.setsRoot = posture.root.has_value();
  if (posture.root) p.root = posture.root->transform();
  for (const Posture::Joint& j : posture.joints) {
    if (!p.poses.emplace(j.segment, j.angles).second) {
      throw ParseError(name + ":" + std::to_string(j.line) + ":" + std::to_string(j.column) +
                       ": segment '" + j.segment + "' is listed twice");
    }
  }
  return p;
}

ShapeSlot parseShapeSlot(const std::string& text, const std::string& name) {
  const Value doc = json::parse(text, name);
  const SlotReader rd(name);
  rd.format(doc, "human-shape-slot");
  ShapeSlot s;
  s.child = rd.member(doc, "child", Type::String).string;
  s.parent = rd.member(doc, "parent", Type::String).string;
  const std::vector<double> k = rd.numbers(rd.member(doc, "key_deg", Type::Array), 3);
  s.key = radians(Eigen::Vector3d(k[0], k[1], k[2]));
  s.parentTwist = radians(rd.number(rd.member(doc, "parent_rz_deg", Type::Number)));
  const Value& rings = rd.member(doc, "rings", Type::Object);
  for (const auto& [segment, list] : rings.members) {
    if (list.type != Type::Array) rd.fail(list, "the rings of '" + segment + "' must be an array");
    if (list.items.size() > 1000) rd.fail(list, "more than 1000 rings");
    std::vector<Ring>& out = s.rings[segment];
    for (const Value& r : list.items) out.push_back(rd.ring(r));
  }
  return s;
}

std::string slotPath(const std::string& dir, SlotKind kind, int number) {
  return (dir.empty() ? std::string(".") : dir) + "/" +
         (kind == SlotKind::Posture ? "posture-" : "shape-") + std::to_string(number) + ".json";
}

std::string readSlotFile(const std::string& path) {
  return readFile(path, kMaxSlotBytes, "a slot file");
}

bool slotReadable(const std::string& path) { return access(path.c_str(), R_OK) == 0; }

}  // namespace human
