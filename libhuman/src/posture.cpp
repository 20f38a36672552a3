#include "human/posture.h"

#include <cmath>
#include <sstream>

#include "human/format.h"
#include "human/io.h"
#include "json_reader.h"

namespace human {
namespace {

constexpr int kVersion = 1;
constexpr size_t kMaxBytes = 1u << 20;  // a posture of 1000 joints is about 50 KB
constexpr size_t kMaxJoints = 1000;

using json::Value;
using Type = json::Value::Type;

}  // namespace

Eigen::Vector3d jointAngles(const Eigen::Matrix3d& r) {
  // R_y R_x R_z: row 1 is (cx sz, cx cz, -sx). rz from it, then R R_z(-rz) = R_y R_x, whose
  // entries give ry and rx well even near the lock (cx -> 0), where rz is poorly determined
  // and ry takes up what rz leaves.
  const double cx = std::hypot(r(1, 0), r(1, 1));
  const double rz = cx > 1e-12 ? std::atan2(r(1, 0), r(1, 1)) : 0.0;
  const Eigen::Matrix3d yx =
      r * Eigen::AngleAxisd(-rz, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // R_y R_x = [[cy, sy sx, sy cx], [0, cx, -sx], [-sy, cy sx, cy cx]].
  return {std::atan2(-yx(1, 2), yx(1, 1)), std::atan2(-yx(2, 0), yx(0, 0)), rz};
}

Eigen::Isometry3d RootPlacement::transform() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(position);
  t.rotate(jointRotation(angles));
  return t;
}

RootPlacement RootPlacement::of(const Eigen::Isometry3d& t) {
  RootPlacement r;
  r.position = t.translation();
  r.angles = jointAngles(t.linear());
  return r;
}

Posture parsePosture(const std::string& text, const std::string& name) {
  const json::Reader rd(name);
  const Value doc = json::parse(text, name);
  rd.expectType(doc, Type::Object, "the posture file");
  rd.header(doc, "human-posture", kVersion, "the posture file");
  rd.allowOnly(doc, {"format", "version", "model", "notes", "clamp_to_limits", "root", "joints"},
               "the posture file");
  Posture p;
  p.source = name;
  if (const Value* m = doc.find("model")) p.model = rd.string(*m, "\"model\"");
  if (const Value* n = doc.find("notes")) {
    rd.expectType(*n, Type::Array, "\"notes\"");
    for (const Value& s : n->items) rd.string(s, "a note");
  }
  if (const Value* c = doc.find("clamp_to_limits")) {
    p.clampToLimits = rd.boolean(*c, "\"clamp_to_limits\"");
  }
  if (const Value* root = doc.find("root")) {
    rd.expectType(*root, Type::Object, "\"root\"");
    rd.allowOnly(*root, {"position", "rotation_deg"}, "\"root\"");
    RootPlacement r;
    r.position = rd.vec3(rd.require(*root, "position", "\"root\""), "the root \"position\"");
    r.angles = radians(
        rd.vec3(rd.require(*root, "rotation_deg", "\"root\""), "the root \"rotation_deg\""));
    p.root = r;
  }
  const Value& joints = rd.require(doc, "joints", "the posture file");
  rd.expectType(joints, Type::Object, "\"joints\"");
  if (joints.members.size() > kMaxJoints) {
    rd.fail(joints, "more than " + std::to_string(kMaxJoints) + " joints");
  }
  for (size_t i = 0; i < joints.members.size(); ++i) {
    const auto& [segment, angles] = joints.members[i];
    if (segment.empty()) rd.failAtKey(joints, i, "a joint has an empty segment name");
    Posture::Joint j;
    j.segment = segment;
    j.angles = radians(rd.vec3(angles, "the angles of '" + segment + "'"));
    j.line = joints.keyPlaces[i].first;
    j.column = joints.keyPlaces[i].second;
    p.joints.push_back(std::move(j));
  }
  return p;
}

Posture loadPosture(const std::string& path) {
  return parsePosture(readFile(path, kMaxBytes, "a posture file"), path);
}

std::string formatPosture(const Posture& p) {
  std::ostringstream o;
  o << "{\n  \"format\": \"human-posture\",\n  \"version\": " << kVersion << ",\n";
  if (!p.model.empty()) o << "  \"model\": " << json::quote(p.model) << ",\n";
  o << "  \"clamp_to_limits\": " << (p.clampToLimits ? "true" : "false") << ",\n";
  if (p.root) {
    o << "  \"root\": {\"position\": " << formatVector(p.root->position)
      << ", \"rotation_deg\": " << formatDegreesVector(p.root->angles) << "},\n";
  }
  o << "  \"joints\": {";
  for (size_t i = 0; i < p.joints.size(); ++i) {
    o << (i ? ",\n" : "\n") << "    " << json::quote(p.joints[i].segment) << ": "
      << formatDegreesVector(p.joints[i].angles);
  }
  o << (p.joints.empty() ? "}\n}\n" : "\n  }\n}\n");
  return o.str();
}

void savePosture(const Posture& p, const std::string& path) {
  writeFileKeepingBackup(path, formatPosture(p));
}

Posture postureOfBody(const Body& body) {
  Posture p;
  p.model = body.name;
  p.root = RootPlacement::of(body.root);
  for (const Segment& s : body.segments()) p.joints.push_back({s.name, s.pose, 0, 0});
  return p;
}

void applyPosture(Body& body, const Posture& p, std::vector<std::string>* warnings) {
  const std::string where = p.source.empty() ? std::string("posture") : p.source;
  auto place = [&](const Posture::Joint& j) {
    return where + ":" + std::to_string(j.line) + ":" + std::to_string(j.column) + ": ";
  };
  Body out = body;  // all or nothing: the caller's body changes only when everything applies
  std::vector<std::string> notes;
  if (!p.model.empty() && !body.name.empty() && p.model != body.name) {
    notes.push_back(where + ": made for the model '" + p.model + "', applied to '" + body.name +
                    "'");
  }
  if (p.root) {
    if (!p.root->position.allFinite() || !p.root->angles.allFinite()) {
      throw ParseError(where + ": the root must be finite");
    }
    out.root = p.root->transform();
  }
  std::vector<char> seen(body.size(), 0);
  for (const Posture::Joint& j : p.joints) {
    const int i = out.find(j.segment);
    if (i < 0) {
      throw ParseError(place(j) + "segment '" + j.segment + "' is not in the model" +
                       (body.name.empty() ? std::string() : " '" + body.name + "'"));
    }
    if (seen[i]) throw ParseError(place(j) + "segment '" + j.segment + "' is listed twice");
    seen[i] = 1;
    if (!j.angles.allFinite()) {
      throw ParseError(place(j) + "the angles of '" + j.segment + "' must be finite");
    }
    if (!p.clampToLimits) {
      out.segment(i).pose = j.angles;
      continue;
    }
    const ClampReport rep = out.setPose(i, j.angles);
    static const char* axes[] = {"rx", "ry", "rz"};
    for (const auto& item : rep.items) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "%s%s of '%s' clamped from %g to %g degrees (its limit)",
                    place(j).c_str(), axes[item.axis], j.segment.c_str(), degrees(item.requested),
                    degrees(item.applied));
      notes.push_back(buf);
    }
  }
  body = std::move(out);
  if (warnings) warnings->insert(warnings->end(), notes.begin(), notes.end());
}

}  // namespace human
