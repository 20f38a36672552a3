// The standard-shape file: docs/formats/shapes.md.
#include <sstream>

#include "human/format.h"
#include "human/io.h"
#include "human/shapes.h"
#include "json_reader.h"

namespace human {

namespace {

using json::Reader;
using json::Value;
using Type = Value::Type;

constexpr int kShapesVersion = 1;
constexpr size_t kMaxStandards = 10000;
// The knee's five standards take 16 KB; a joint studied over a fine grid of orientations in
// several parameters stays well under this.
constexpr size_t kMaxBytes = 16u << 20;

// Appends one segment's rings to a state vector in shapeStateOf()'s layout.
void appendRings(std::vector<double>& state, const std::vector<Ring>& rings) {
  for (const Ring& r : rings) {
    state.insert(state.end(), {r.tz, r.tilt, r.twist, r.sx, r.sy});
    for (const auto& p : r.points) state.insert(state.end(), {p.x(), p.y()});
  }
}

// The "parameters" list: 1 to 4 distinct names of rx, ry, rz, parent_rz.
std::vector<ShapeParameter> readParameters(const Reader& rd, const Value& params) {
  rd.expectType(params, Type::Array, "\"parameters\"");
  if (params.items.empty() || params.items.size() > 4) {
    rd.fail(params, "\"parameters\" must name 1 to 4 of rx, ry, rz, parent_rz");
  }
  std::vector<ShapeParameter> out;
  for (const Value& p : params.items) {
    rd.expectType(p, Type::String, "a parameter");
    ShapeParameter sp;
    if (!parseShapeParameter(p.string, &sp)) {
      rd.fail(p, "unknown parameter \"" + p.string + "\" (known: rx, ry, rz, parent_rz)");
    }
    for (ShapeParameter o : out) {
      if (o == sp) rd.fail(p, "the parameter \"" + p.string + "\" appears twice");
    }
    out.push_back(sp);
  }
  return out;
}

}  // namespace

JointShapes parseJointShapes(const std::string& text, const std::string& name) {
  const Reader rd(name);
  const Value doc = json::parse(text, name);
  rd.expectType(doc, Type::Object, "the standard-shape file");
  rd.header(doc, "human-shapes", kShapesVersion, "the standard-shape file");
  rd.allowOnly(doc,
               {"format", "version", "notes", "joint", "parent", "parameters", "interpolator",
                "enabled", "ring_counts", "standards"},
               "the standard-shape file");
  JointShapes js;
  const Value& joint = rd.require(doc, "joint", "the standard-shape file");
  rd.expectType(joint, Type::String, "\"joint\"");
  js.child = joint.string;
  const Value& parent = rd.require(doc, "parent", "the standard-shape file");
  rd.expectType(parent, Type::String, "\"parent\"");
  js.parent = parent.string;
  js.parameters = readParameters(rd, rd.require(doc, "parameters", "the standard-shape file"));
  if (const Value* m = doc.find("interpolator")) {
    rd.expectType(*m, Type::String, "\"interpolator\"");
    if (!parseInterpolator(m->string, &js.method)) {
      rd.fail(*m, "unknown interpolator \"" + m->string +
                      "\" (known: multilinear, inverse-square, cubic, radial-basis)");
    }
  }
  if (const Value* e = doc.find("enabled")) {
    rd.expectType(*e, Type::Bool, "\"enabled\"");
    js.enabled = e->boolean;
  }
  const Value& standards = rd.require(doc, "standards", "the standard-shape file");
  rd.expectType(standards, Type::Array, "\"standards\"");
  if (standards.items.empty()) rd.fail(standards, "there are no standards");
  if (standards.items.size() > kMaxStandards) {
    rd.fail(standards, "more than " + std::to_string(kMaxStandards) + " standards");
  }
  std::vector<size_t> ringCounts, pointCounts;  // from the first standard, per segment
  for (size_t i = 0; i < standards.items.size(); ++i) {
    const Value& v = standards.items[i];
    const std::string what = "standard " + std::to_string(i);
    rd.expectType(v, Type::Object, what);
    rd.allowOnly(v, {"label", "key_deg", "segments"}, what);
    StandardShape s;
    if (const Value* l = v.find("label")) {
      rd.expectType(*l, Type::String, what + " \"label\"");
      s.label = l->string;
    }
    const Value& key = rd.require(v, "key_deg", what);
    rd.expectType(key, Type::Array, what + " \"key_deg\"");
    if (key.items.size() != js.parameters.size()) {
      rd.fail(key, what + " has " + std::to_string(key.items.size()) + " key values for " +
                       std::to_string(js.parameters.size()) + " parameters");
    }
    s.key.resize(key.items.size());
    for (size_t k = 0; k < key.items.size(); ++k) {
      s.key[k] = radians(rd.number(key.items[k], what + " key"));
    }
    for (size_t j = 0; j < i; ++j) {
      if (js.standards[j].key == s.key) {
        rd.fail(key, what + " has the same orientation as standard " + std::to_string(j));
      }
    }
    const Value& segs = rd.require(v, "segments", what);
    rd.expectType(segs, Type::Array, what + " \"segments\"");
    if (segs.items.size() != 2) rd.fail(segs, what + " must hold the parent and the child");
    for (size_t k = 0; k < 2; ++k) {
      const Value& sv = segs.items[k];
      const std::string sw = what + " segment " + std::to_string(k);
      rd.expectType(sv, Type::Object, sw);
      rd.allowOnly(sv, {"name", "rings"}, sw);
      const Value& nm = rd.require(sv, "name", sw);
      const std::string& expected = k == 0 ? js.parent : js.child;
      if (nm.type != Type::String || nm.string != expected) {
        rd.fail(nm, sw + " must be '" + expected + "' (the " + (k == 0 ? "parent" : "child") +
                        " comes first)");
      }
      const Value& rings = rd.require(sv, "rings", sw);
      rd.expectType(rings, Type::Array, sw + " \"rings\"");
      std::vector<Ring> rs;
      for (size_t r = 0; r < rings.items.size(); ++r) {
        rs.push_back(json::readRing(rd, rings.items[r],
                                    what + " '" + expected + "' ring " + std::to_string(r)));
      }
      if (i == 0) {
        ringCounts.push_back(rs.size());
      } else if (rs.size() != ringCounts[k]) {
        rd.fail(rings, what + " gives '" + expected + "' " + std::to_string(rs.size()) +
                           " rings; standard 0 gives it " + std::to_string(ringCounts[k]));
      }
      for (size_t r = 0; r < rs.size(); ++r) {
        const size_t index = (k == 0 ? 0 : ringCounts[0]) + r;
        if (i == 0) {
          pointCounts.push_back(rs[r].points.size());
        } else if (rs[r].points.size() != pointCounts[index]) {
          rd.fail(rings.items[r], what + " '" + expected + "' ring " + std::to_string(r) + " has " +
                                      std::to_string(rs[r].points.size()) +
                                      " points; standard 0 has " +
                                      std::to_string(pointCounts[index]));
        }
      }
      appendRings(s.state, rs);
    }
    js.standards.push_back(std::move(s));
  }
  js.ringsPerSegment = ringCounts;
  js.pointsPerRing = pointCounts;
  try {
    js.prepare();
  } catch (const ModelError& e) {
    throw ParseError(rd.place(standards) + e.what());
  }
  return js;
}

JointShapes loadJointShapes(const std::string& path) {
  return parseJointShapes(readFile(path, kMaxBytes, "a standard-shape file"), path);
}

std::string formatJointShapes(const JointShapes& js) {
  std::ostringstream o;
  o << "{\n  \"format\": \"human-shapes\",\n  \"version\": " << kShapesVersion << ",\n";
  o << "  \"joint\": " << json::quote(js.child) << ",\n";
  o << "  \"parent\": " << json::quote(js.parent) << ",\n";
  o << "  \"parameters\": [";
  for (size_t i = 0; i < js.parameters.size(); ++i) {
    o << (i ? ", " : "") << json::quote(toString(js.parameters[i]));
  }
  o << "],\n  \"interpolator\": " << json::quote(toString(js.method)) << ",\n";
  o << "  \"enabled\": " << (js.enabled ? "true" : "false") << ",\n";
  o << "  \"standards\": [";
  // The ring layout is implied by the state; rebuild rings from it with the first standard's
  // point counts, which prepare() and the reader have made equal for all.
  for (size_t i = 0; i < js.standards.size(); ++i) {
    const StandardShape& s = js.standards[i];
    o << (i ? ",\n" : "\n") << "    {\"label\": " << json::quote(s.label) << ", \"key_deg\": [";
    for (int k = 0; k < s.key.size(); ++k) {
      o << (k ? ", " : "") << formatDegrees(s.key[k]);
    }
    o << "],\n     \"segments\": [";
    size_t at = 0;
    for (size_t seg = 0; seg < 2; ++seg) {
      o << (seg ? ",\n       " : "\n       ")
        << "{\"name\": " << json::quote(seg == 0 ? js.parent : js.child) << ", \"rings\": [";
      const size_t count = seg < js.ringsPerSegment.size() ? js.ringsPerSegment[seg] : 0;
      for (size_t r = 0; r < count; ++r) {
        Ring ring;
        ring.tz = s.state[at];
        ring.tilt = s.state[at + 1];
        ring.twist = s.state[at + 2];
        ring.sx = s.state[at + 3];
        ring.sy = s.state[at + 4];
        at += 5;
        const size_t n = js.pointsPerRing[seg == 0 ? r : js.ringsPerSegment[0] + r];
        for (size_t j = 0; j < n; ++j, at += 2)
          ring.points.emplace_back(s.state[at], s.state[at + 1]);
        o << (r ? ",\n         " : "\n         ") << json::formatRing(ring);
      }
      o << "]}";
    }
    o << "]}";
  }
  o << "\n  ]\n}\n";
  return o.str();
}

std::vector<JointShapes> loadBodyJointShapes(const Body& body, const std::string& modelPath,
                                             const FileReader& read) {
  std::vector<JointShapes> out;
  const size_t slash = modelPath.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : modelPath.substr(0, slash + 1);
  for (const JointShapesRef& ref : body.jointShapes) {
    const std::string path = !ref.file.empty() && ref.file[0] == '/' ? ref.file : dir + ref.file;
    JointShapes js;
    try {
      js = read ? parseJointShapes(read(path, kMaxBytes, "a standard-shape file"), path)
                : loadJointShapes(path);
    } catch (const ParseError& e) {
      throw ParseError(ref.place + "in the standard shapes it names: " + e.what());
    }
    if (!ref.joint.empty()) {
      js.child = ref.joint;
      js.parent = ref.parent;
    }
    js.mirrored = ref.mirror;
    try {
      checkJointShapesFit(js, body);
    } catch (const ModelError& e) {
      throw ParseError(ref.place + e.what());
    }
    out.push_back(std::move(js));
  }
  return out;
}

void saveJointShapes(const JointShapes& shapes, const std::string& path) {
  writeFileAtomically(path, formatJointShapes(shapes));
}

}  // namespace human
