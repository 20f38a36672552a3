#include "human/io.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "human/format.h"
#include "json_reader.h"

namespace human {

using json::Reader;
using json::Value;
using Type = json::Value::Type;

namespace {

constexpr int kFormatVersion = 1;
constexpr size_t kMaxSegments = 1000, kMaxRings = 1000;
// The default figure is 25 KB; a densely digitized body (40 segments of 100 rings of 100 points,
// about 25 bytes a point) is about 10 MB. 16 MiB holds every real model and keeps a wrong file
// (a scan, a video) from being read whole.
constexpr size_t kMaxBytes = 16u << 20;

void readJointShapes(const Reader& rd, const Value& js, Body& body) {
  rd.expectType(js, Type::Array, "\"joint_shapes\"");
  for (const Value& v : js.items) {
    rd.expectType(v, Type::Object, "a \"joint_shapes\" entry");
    rd.allowOnly(v, {"file", "joint", "parent", "mirror"}, "a \"joint_shapes\" entry");
    JointShapesRef ref;
    const Value& f = rd.require(v, "file", "a \"joint_shapes\" entry");
    rd.expectType(f, Type::String, "\"file\"");
    ref.file = f.string;
    if (const Value* j = v.find("joint")) {
      rd.expectType(*j, Type::String, "\"joint\"");
      ref.joint = j->string;
    }
    if (const Value* p = v.find("parent")) {
      rd.expectType(*p, Type::String, "\"parent\"");
      ref.parent = p->string;
    }
    if (const Value* m = v.find("mirror")) {
      rd.expectType(*m, Type::Bool, "\"mirror\"");
      ref.mirror = m->boolean;
    }
    if (ref.joint.empty() != ref.parent.empty()) {
      rd.fail(v, "a \"joint_shapes\" entry names both \"joint\" and \"parent\", or neither");
    }
    ref.place = rd.place(v);
    body.jointShapes.push_back(ref);
  }
}

void readLimits(const Reader& rd, const Value& lim, const std::string& what, Segment& s) {
  rd.expectType(lim, Type::Object, what + " \"limits_deg\"");
  rd.allowOnly(lim, {"rx", "ry", "rz"}, what + " \"limits_deg\"");
  static const char* axes[] = {"rx", "ry", "rz"};
  for (int a = 0; a < 3; ++a) {
    const Value* l = lim.find(axes[a]);
    if (!l) continue;
    const std::string lw = what + " limit " + axes[a];
    rd.expectType(*l, Type::Array, lw);
    if (l->items.size() != 2) rd.fail(*l, lw + " must be [min, max]");
    const double lo = rd.number(l->items[0], lw), hi = rd.number(l->items[1], lw);
    if (lo > hi) rd.fail(*l, lw + " has min greater than max");
    s.limits[a] = std::make_pair(radians(lo), radians(hi));
  }
}

// Joint limits hold for the posture in the file as for any other: clamp and report.
void clampToLimits(const Reader& rd, Body& body, const std::vector<const Value*>& poseValues,
                   const std::vector<const Value*>& places, std::vector<std::string>* warnings) {
  for (int i = 0; i < body.size(); ++i) {
    const ClampReport rep = body.setPose(i, body.segment(i).pose);
    for (const auto& item : rep.items) {
      static const char* axes[] = {"rx", "ry", "rz"};
      if (warnings) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s %s of '%s' clamped from %g to %g degrees (its limit)",
                      rd.place(poseValues[i] ? *poseValues[i] : *places[i]).c_str(),
                      axes[item.axis], body.segment(i).name.c_str(), degrees(item.requested),
                      degrees(item.applied));
        warnings->push_back(buf);
      }
    }
  }
}

}  // namespace

Body parseBody(const std::string& text, const std::string& name,
               std::vector<std::string>* warnings) {
  const Reader rd(name);
  const Value doc = json::parse(text, name);
  rd.expectType(doc, Type::Object, "the model file");
  rd.header(doc, "human-model", kFormatVersion, "the model file");
  rd.allowOnly(doc,
               {"format", "version", "name", "units", "notes", "tension", "root", "segments",
                "joint_shapes"},
               "the model file");
  Body body;
  if (const Value* n = doc.find("name")) {
    rd.expectType(*n, Type::String, "\"name\"");
    body.name = n->string;
  }
  if (const Value* n = doc.find("notes")) {
    rd.expectType(*n, Type::Array, "\"notes\"");
    for (const Value& s : n->items) body.notes.push_back(rd.string(s, "a note"));
  }
  body.tension = rd.numberOr(doc, "tension", 0.5, "the model's");
  if (body.tension <= 0) rd.fail(*doc.find("tension"), "\"tension\" must be positive");
  if (const Value* root = doc.find("root")) {
    rd.expectType(*root, Type::Object, "\"root\"");
    rd.allowOnly(*root, {"position", "rotation_deg"}, "\"root\"");
    body.root = Eigen::Isometry3d::Identity();
    body.root.translate(rd.vec3Or(*root, "position", "the root"));
    body.root.rotate(jointRotation(radians(rd.vec3Or(*root, "rotation_deg", "the root"))));
  }
  if (const Value* js = doc.find("joint_shapes")) readJointShapes(rd, *js, body);
  const Value& segs = rd.require(doc, "segments", "the model file");
  rd.expectType(segs, Type::Array, "\"segments\"");
  if (segs.items.empty()) rd.fail(segs, "the model has no segments");
  if (segs.items.size() > kMaxSegments) {
    rd.fail(segs, "more than " + std::to_string(kMaxSegments) + " segments");
  }
  std::vector<const Value*> places;
  std::vector<std::pair<int, const Value*>> mirrors;
  std::vector<const Value*> poseValues;
  for (size_t i = 0; i < segs.items.size(); ++i) {
    const Value& v = segs.items[i];
    std::string what = "segment " + std::to_string(i);
    rd.expectType(v, Type::Object, what);
    rd.allowOnly(v,
                 {"name", "parent", "length", "rest_offset", "rest_rotation_deg", "pose_deg",
                  "limits_deg", "mirror_of", "rings"},
                 what);
    Segment s;
    const Value& nm = rd.require(v, "name", what);
    rd.expectType(nm, Type::String, what + " \"name\"");
    if (nm.string.empty()) rd.fail(nm, what + " has an empty name");
    s.name = nm.string;
    if (body.find(s.name) >= 0) rd.fail(nm, "the segment name '" + s.name + "' is used twice");
    what = "segment '" + s.name + "'";
    const Value& parent = rd.require(v, "parent", what);
    if (parent.type == Type::String) {
      s.parent = body.find(parent.string);
      if (s.parent < 0) {
        rd.fail(parent, what + ": its parent '" + parent.string +
                            "' is not defined before it (parents come first; no cycles)");
      }
    } else if (parent.type != Type::Null) {
      rd.fail(parent, what + " \"parent\" must be a segment name or null");
    } else if (i != 0) {
      rd.fail(parent, what + ": only the first segment may be the root (parent null)");
    }
    if (i == 0 && s.parent >= 0) rd.fail(parent, "the first segment must be the root");
    s.length = rd.number(rd.require(v, "length", what), what + " \"length\"");
    if (s.length < 0) rd.fail(*v.find("length"), what + " has a negative length");
    s.restOffset = rd.vec3Or(v, "rest_offset", what);
    s.restRotation = radians(rd.vec3Or(v, "rest_rotation_deg", what));
    s.pose = radians(rd.vec3Or(v, "pose_deg", what));
    poseValues.push_back(v.find("pose_deg"));
    if (const Value* lim = v.find("limits_deg")) readLimits(rd, *lim, what, s);
    if (const Value* m = v.find("mirror_of")) {
      rd.expectType(*m, Type::String, what + " \"mirror_of\"");
      mirrors.emplace_back(static_cast<int>(i), m);
      if (v.find("rings")) {
        rd.fail(*v.find("rings"), what +
                                      " mirrors another segment, so it takes its rings from "
                                      "there and must not list its own");
      }
    } else if (const Value* rings = v.find("rings")) {
      rd.expectType(*rings, Type::Array, what + " \"rings\"");
      if (rings->items.size() > kMaxRings) {
        rd.fail(*rings, what + " has more than " + std::to_string(kMaxRings) + " rings");
      }
      for (size_t r = 0; r < rings->items.size(); ++r) {
        s.rings.push_back(readRing(rd, rings->items[r], what + " ring " + std::to_string(r)));
      }
    }
    places.push_back(&v);
    body.addSegment(std::move(s));
  }
  for (const auto& [i, m] : mirrors) {
    const int src = body.find(m->string);
    if (src < 0)
      rd.fail(*m, "segment '" + body.segment(i).name + "' mirrors '" + m->string +
                      "', which is not in the model");
    body.segment(i).mirrorOf = src;
  }
  try {
    for (const auto& [i, m] : mirrors) {
      const int src = body.segment(i).mirrorOf;
      if (src == i || body.segment(src).mirrorOf >= 0) {
        rd.fail(*m, "segment '" + body.segment(i).name +
                        "' must mirror a segment that is not itself a mirror");
      }
    }
    body.syncMirrors();
    body.validate();
  } catch (const ModelError& e) {
    const Value& at = e.segment() >= 0 ? *places[e.segment()] : doc;
    throw ParseError(rd.place(at) + e.what());
  }
  clampToLimits(rd, body, poseValues, places, warnings);
  return body;
}

Body loadBody(const std::string& path, std::vector<std::string>* warnings) {
  return parseBody(readFile(path, kMaxBytes, "a model file"), path, warnings);
}

std::string formatBody(const Body& body) {
  std::ostringstream o;
  o << "{\n  \"format\": \"human-model\",\n  \"version\": " << kFormatVersion << ",\n";
  o << "  \"name\": " << json::quote(body.name) << ",\n";
  o << "  \"units\": \"m\",\n";
  if (!body.notes.empty()) {
    o << "  \"notes\": [";
    for (size_t i = 0; i < body.notes.size(); ++i) {
      o << (i ? ",\n    " : "\n    ") << json::quote(body.notes[i]);
    }
    o << "\n  ],\n";
  }
  o << "  \"tension\": " << formatNumber(body.tension) << ",\n";
  o << "  \"root\": {\"position\": " << formatVector(body.root.translation())
    << ", \"rotation_deg\": " << formatRotationDegrees(body.root.linear()) << "},\n";
  if (!body.jointShapes.empty()) {
    o << "  \"joint_shapes\": [";
    for (size_t i = 0; i < body.jointShapes.size(); ++i) {
      const JointShapesRef& r = body.jointShapes[i];
      o << (i ? ",\n    " : "\n    ") << "{\"file\": " << json::quote(r.file);
      if (!r.joint.empty()) {
        o << ", \"joint\": " << json::quote(r.joint) << ", \"parent\": " << json::quote(r.parent);
      }
      if (r.mirror) o << ", \"mirror\": true";
      o << "}";
    }
    o << "\n  ],\n";
  }
  o << "  \"segments\": [";
  for (int i = 0; i < body.size(); ++i) {
    const Segment& s = body.segment(i);
    o << (i ? ",\n" : "\n") << "    {\n      \"name\": " << json::quote(s.name) << ",\n";
    o << "      \"parent\": "
      << (s.parent < 0 ? std::string("null") : json::quote(body.segment(s.parent).name)) << ",\n";
    o << "      \"length\": " << formatNumber(s.length) << ",\n";
    o << "      \"rest_offset\": " << formatVector(s.restOffset) << ",\n";
    o << "      \"rest_rotation_deg\": " << formatDegreesVector(s.restRotation) << ",\n";
    o << "      \"pose_deg\": " << formatDegreesVector(s.pose);
    bool anyLimit = false;
    static const char* axes[] = {"rx", "ry", "rz"};
    for (int a = 0; a < 3; ++a) {
      if (!s.limits[a]) continue;
      o << (anyLimit ? ", " : ",\n      \"limits_deg\": {") << "\"" << axes[a] << "\": ["
        << formatDegrees(s.limits[a]->first) << ", " << formatDegrees(s.limits[a]->second) << "]";
      anyLimit = true;
    }
    if (anyLimit) o << "}";
    if (s.mirrorOf >= 0) {
      o << ",\n      \"mirror_of\": " << json::quote(body.segment(s.mirrorOf).name) << "\n    }";
      continue;
    }
    o << ",\n      \"rings\": [";
    for (size_t k = 0; k < s.rings.size(); ++k) {
      o << (k ? ",\n" : "\n") << "        " << json::formatRing(s.rings[k]);
    }
    o << "\n      ]\n    }";
  }
  o << "\n  ]\n}\n";
  return o.str();
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  auto failed = [&](const char* what, int e) {
    ::unlink(tmp.c_str());
    return std::runtime_error(std::string("cannot ") + what + " " + path + ": " + std::strerror(e));
  };
  ::unlink(tmp.c_str());  // a stale temporary file of an earlier process with this pid
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw failed("write", errno);
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t k = ::write(fd, text.data() + done, text.size() - done);
    if (k < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      throw failed("write", e);
    }
    done += static_cast<size_t>(k);
  }
  if (::fsync(fd) != 0) {
    const int e = errno;
    ::close(fd);
    throw failed("flush", e);
  }
  if (::close(fd) != 0) throw failed("flush", errno);
  if (::rename(tmp.c_str(), path.c_str()) != 0) throw failed("replace", errno);
  // Make the rename itself durable.
  const size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash + 1);
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

void saveBody(const Body& body, const std::string& path) {
  writeFileKeepingBackup(path, formatBody(body));
}

}  // namespace human
