// Helpers for reading the project's JSON formats with file:line:column messages.
#pragma once

#include <initializer_list>
#include <string>

#include "human/body.h"
#include "human/errors.h"
#include "human/format.h"
#include "human/json.h"
#include "human/read_file.h"
#include "human/units.h"

namespace human::json {

constexpr size_t kMaxPoints = 1000;

using Type = Value::Type;

class Reader {
 public:
  explicit Reader(const std::string& name) : name_(name) {}
  const std::string& name() const { return name_; }

  [[noreturn]] void fail(const Value& v, const std::string& what) const {
    throw ParseError(place(v) + what);
  }
  std::string place(const Value& v) const {
    return name_ + ":" + std::to_string(v.line) + ":" + std::to_string(v.column) + ": ";
  }
  std::string place(int line, int column) const {
    return name_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
  }
  /// An error at the key of an object's member `member`.
  [[noreturn]] void failAtKey(const Value& obj, size_t member, const std::string& what) const {
    throw ParseError(place(obj.keyPlaces[member].first, obj.keyPlaces[member].second) + what);
  }

  void expectType(const Value& v, Type t, const std::string& what) const {
    if (v.type != t) {
      fail(v, what + " must be " + typeName(t) + ", not " + typeName(v.type));
    }
  }
  void allowOnly(const Value& obj, std::initializer_list<const char*> keys,
                 const std::string& what) const {
    for (size_t i = 0; i < obj.members.size(); ++i) {
      bool ok = false;
      for (const char* k : keys) ok = ok || obj.members[i].first == k;
      if (!ok) {
        std::string list;
        for (const char* k : keys) list += std::string(list.empty() ? "" : ", ") + k;
        throw ParseError(name_ + ":" + std::to_string(obj.keyPlaces[i].first) + ":" +
                         std::to_string(obj.keyPlaces[i].second) + ": unknown member \"" +
                         obj.members[i].first + "\" in " + what + " (known: " + list + ")");
      }
    }
  }
  const Value& require(const Value& obj, const char* key, const std::string& what) const {
    const Value* v = obj.find(key);
    if (!v) fail(obj, what + " needs the member \"" + key + "\"");
    return *v;
  }
  double number(const Value& v, const std::string& what) const {
    expectType(v, Type::Number, what);
    return v.number;
  }
  double numberOr(const Value& obj, const char* key, double fallback,
                  const std::string& what) const {
    const Value* v = obj.find(key);
    return v ? number(*v, what + " \"" + key + "\"") : fallback;
  }
  Eigen::Vector3d vec3(const Value& v, const std::string& what) const {
    expectType(v, Type::Array, what);
    if (v.items.size() != 3) {
      fail(v, what + " must have 3 numbers, not " + std::to_string(v.items.size()));
    }
    return {number(v.items[0], what), number(v.items[1], what), number(v.items[2], what)};
  }
  Eigen::Vector3d vec3Or(const Value& obj, const char* key, const std::string& what) const {
    const Value* v = obj.find(key);
    return v ? vec3(*v, what + " \"" + key + "\"") : Eigen::Vector3d::Zero();
  }
  const std::string& string(const Value& v, const std::string& what) const {
    expectType(v, Type::String, what);
    return v.string;
  }
  bool boolean(const Value& v, const std::string& what) const {
    expectType(v, Type::Bool, what);
    return v.boolean;
  }
  /// Checks the "format" and "version" members of a document; readers call it before any
  /// other check, so that a file of another format or version is named as such.
  void header(const Value& doc, const char* format, int version, const std::string& what) const {
    const Value& f = require(doc, "format", what);
    if (f.type != Type::String || f.string != format) {
      fail(f, std::string("\"format\" must be \"") + format + "\"");
    }
    const Value& v = require(doc, "version", what);
    if (v.type != Type::Number) {
      fail(v, std::string("\"version\" must be a number, not ") + typeName(v.type));
    }
    if (v.number != version) {
      fail(v, "version " + formatNumber(v.number) + " is not supported (this program reads " +
                  std::to_string(version) + ")");
    }
  }

 private:
  const std::string& name_;
};

inline Ring readRing(const Reader& rd, const Value& v, const std::string& what) {
  rd.expectType(v, Type::Object, what);
  rd.allowOnly(v, {"tz", "tilt_deg", "twist_deg", "sx", "sy", "points"}, what);
  Ring r;
  r.tz = rd.numberOr(v, "tz", 0, what);
  r.tilt = radians(rd.numberOr(v, "tilt_deg", 0, what));
  r.twist = radians(rd.numberOr(v, "twist_deg", 0, what));
  r.sx = rd.numberOr(v, "sx", 1, what);
  r.sy = rd.numberOr(v, "sy", 1, what);
  if (r.sx < 0) rd.fail(*v.find("sx"), what + " \"sx\" must not be negative");
  if (r.sy < 0) rd.fail(*v.find("sy"), what + " \"sy\" must not be negative");
  const Value& pts = rd.require(v, "points", what);
  rd.expectType(pts, Type::Array, what + " \"points\"");
  if (pts.items.size() < 4) {
    rd.fail(pts,
            what + " has " + std::to_string(pts.items.size()) + " points; a ring needs at least 4");
  }
  if (pts.items.size() > kMaxPoints) {
    rd.fail(pts, what + " has more than " + std::to_string(kMaxPoints) + " points");
  }
  for (size_t j = 0; j < pts.items.size(); ++j) {
    const Value& p = pts.items[j];
    const std::string pw = what + " point " + std::to_string(j);
    rd.expectType(p, Type::Array, pw);
    if (p.items.size() != 2) rd.fail(p, pw + " must be [x, y]");
    r.points.emplace_back(rd.number(p.items[0], pw), rd.number(p.items[1], pw));
  }
  return r;
}

/// A ring as the model file writes it: {"tz": .., "tilt_deg": .., ..., "points": [[x, y], ...]}.
inline std::string formatRing(const Ring& g) {
  std::string o = "{\"tz\": " + formatNumber(g.tz) + ", \"tilt_deg\": " + formatDegrees(g.tilt) +
                  ", \"twist_deg\": " + formatDegrees(g.twist) + ", \"sx\": " + formatNumber(g.sx) +
                  ", \"sy\": " + formatNumber(g.sy) + ",\n         \"points\": [";
  for (size_t j = 0; j < g.points.size(); ++j) {
    o += (j ? ", [" : "[") + formatNumber(g.points[j].x()) + ", " + formatNumber(g.points[j].y()) +
         "]";
  }
  return o + "]}";
}

}  // namespace human::json
