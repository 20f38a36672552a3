#include "human/digitized.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "format_util.h"
#include "human/io.h"
#include "json_reader.h"

namespace human {
namespace {

constexpr double kDeg = M_PI / 180;
constexpr size_t kMaxBytes = 16u << 20;
constexpr size_t kMaxEntries = 1000, kMaxRings = 1000, kMaxNumbers = 2000;

struct Token {
  enum Kind { Open, Close, Atom, End } kind = End;
  std::string text;
  int line = 1, column = 1;
};

class Lexer {
 public:
  Lexer(const std::string& s, const std::string& name) : s_(s), name_(name) {}

  Token next() {
    for (;;) {
      while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) advance();
      if (pos_ < s_.size() && s_[pos_] == ';') {
        while (pos_ < s_.size() && s_[pos_] != '\n') advance();
        continue;
      }
      break;
    }
    Token t;
    t.line = line_;
    t.column = col_;
    if (pos_ >= s_.size()) return t;
    if (s_[pos_] == '(' || s_[pos_] == ')') {
      t.kind = s_[pos_] == '(' ? Token::Open : Token::Close;
      t.text = s_[pos_];
      advance();
      return t;
    }
    t.kind = Token::Atom;
    const size_t start = pos_;
    while (pos_ < s_.size() && !std::isspace(static_cast<unsigned char>(s_[pos_])) &&
           s_[pos_] != '(' && s_[pos_] != ')' && s_[pos_] != ';') {
      advance();
    }
    t.text = s_.substr(start, pos_ - start);
    return t;
  }

  [[noreturn]] void fail(const Token& t, const std::string& what) const {
    throw ParseError(name_ + ":" + std::to_string(t.line) + ":" + std::to_string(t.column) + ": " +
                     what);
  }

  static std::string shown(const Token& t) {
    if (t.kind == Token::End) return "the end of the file";
    std::string out;
    for (unsigned char c : t.text.substr(0, 24)) {
      if (c >= 32 && c < 127) {
        out += static_cast<char>(c);
      } else {
        char b[8];
        std::snprintf(b, sizeof b, "\\x%02x", c);
        out += b;
      }
    }
    return "'" + out + (t.text.size() > 24 ? "...'" : "'");
  }

  void expect(const Token& t, Token::Kind k, const char* what) const {
    if (t.kind != k) fail(t, std::string("expected ") + what + ", found " + shown(t));
  }

  double number(const Token& t, const char* what) const {
    if (t.kind != Token::Atom) fail(t, std::string("expected ") + what + ", found " + shown(t));
    const std::string& x = t.text;
    size_t i = (x[0] == '+' || x[0] == '-') ? 1 : 0, digits = 0;
    while (i < x.size() && std::isdigit(static_cast<unsigned char>(x[i]))) ++i, ++digits;
    if (i < x.size() && x[i] == '.') {
      ++i;
      while (i < x.size() && std::isdigit(static_cast<unsigned char>(x[i]))) ++i, ++digits;
    }
    if (digits > 0 && i < x.size() && (x[i] == 'e' || x[i] == 'E')) {
      ++i;
      if (i < x.size() && (x[i] == '+' || x[i] == '-')) ++i;
      size_t e = 0;
      while (i < x.size() && std::isdigit(static_cast<unsigned char>(x[i]))) ++i, ++e;
      if (e == 0) digits = 0;
    }
    if (digits == 0 || i != x.size()) {
      fail(t, std::string("expected ") + what + ", found " + shown(t));
    }
    const double d = std::strtod(x.c_str(), nullptr);
    if (!std::isfinite(d)) fail(t, "the number " + shown(t) + " is too large");
    return d;
  }

 private:
  void advance() {
    if (s_[pos_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++pos_;
  }

  const std::string& s_;
  const std::string& name_;
  size_t pos_ = 0;
  int line_ = 1, col_ = 1;
};

}  // namespace

std::vector<DigitizedSegment> parseDigitized(const std::string& text, const std::string& name) {
  Lexer lx(text, name);
  std::vector<DigitizedSegment> out;
  for (Token t = lx.next(); t.kind != Token::End; t = lx.next()) {
    lx.expect(t, Token::Open, "'(' to start a segment");
    if (out.size() >= kMaxEntries)
      lx.fail(t, "more than " + std::to_string(kMaxEntries) + " segments");
    DigitizedSegment d;
    d.line = t.line;
    d.column = t.column;
    const Token id = lx.next();
    if (id.kind != Token::Atom) lx.fail(id, "expected a segment_id, found " + Lexer::shown(id));
    d.segment = id.text;
    const char* names[] = {"rx (degrees)", "ry (degrees)", "rz (degrees)"};
    for (int a = 0; a < 3; ++a) d.angles[a] = lx.number(lx.next(), names[a]) * kDeg;
    lx.expect(lx.next(), Token::Open, "'(' to start the shape-description");
    for (Token r = lx.next();; r = lx.next()) {
      if (r.kind == Token::Close) break;  // "()" gives the posture alone
      const std::string label = "ring" + std::to_string(d.rings.size() + 1);
      if (r.kind != Token::Atom || r.text != label) {
        lx.fail(r, "expected " + label + " or ')', found " + Lexer::shown(r));
      }
      if (d.rings.size() >= kMaxRings) {
        lx.fail(r, "more than " + std::to_string(kMaxRings) + " rings in one segment");
      }
      DigitizedSegment::Ring ring;
      ring.line = r.line;
      ring.column = r.column;
      ring.tz = lx.number(lx.next(), "the ring's tz");
      lx.expect(lx.next(), Token::Open, "'(' before the ring's points");
      std::vector<double> xy;
      Token v = lx.next();
      for (; v.kind == Token::Atom; v = lx.next()) {
        if (xy.size() >= kMaxNumbers) {
          lx.fail(v, "more than " + std::to_string(kMaxNumbers / 2) + " points in one ring");
        }
        xy.push_back(lx.number(v, "a coordinate"));
      }
      lx.expect(v, Token::Close, "a coordinate or ')' after the ring's points");
      if (xy.size() % 2) lx.fail(v, label + " has an odd number of coordinates (x y pairs)");
      for (size_t k = 0; k < xy.size(); k += 2) ring.points.emplace_back(xy[k], xy[k + 1]);
      d.rings.push_back(std::move(ring));
    }
    lx.expect(lx.next(), Token::Close, "')' to end the segment");
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<DigitizedSegment> loadDigitized(const std::string& path) {
  return parseDigitized(json::readFile(path, kMaxBytes, "a digitized description"), path);
}

void applyDigitized(Body& body, const std::vector<DigitizedSegment>& entries,
                    const std::string& name) {
  auto place = [&](int line, int column) {
    return name + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
  };
  Body out = body;
  std::vector<const DigitizedSegment*> bySegment(body.size(), nullptr);
  for (const DigitizedSegment& d : entries) {
    int s = out.find(d.segment);
    if (s < 0 && !d.segment.empty() &&
        d.segment.find_first_not_of("0123456789") == std::string::npos && d.segment.size() < 6) {
      s = std::atoi(d.segment.c_str());
      if (s >= out.size()) s = -1;
    }
    if (s < 0) {
      throw ParseError(place(d.line, d.column) + "segment '" + d.segment + "' is not in the model");
    }
    if (bySegment[s]) {
      throw ParseError(place(d.line, d.column) + "segment '" + out.segment(s).name +
                       "' is described twice (first at line " + std::to_string(bySegment[s]->line) +
                       ")");
    }
    bySegment[s] = &d;
    Segment& seg = out.segment(s);
    seg.pose = d.angles;  // as digitized: not clamped to the limits
    if (d.rings.empty()) continue;
    seg.mirrorOf = -1;
    seg.rings.clear();
    for (const DigitizedSegment::Ring& r : d.rings) {
      Ring ring;
      ring.tz = r.tz;
      ring.points = r.points;
      seg.rings.push_back(std::move(ring));
    }
  }
  // A source's new shape reaches the segments that still mirror it.
  out.syncMirrors();
  try {
    out.validate();
  } catch (const ModelError& e) {
    const int s = e.segment();
    if (s >= 0 && s < static_cast<int>(bySegment.size()) && bySegment[s]) {
      throw ParseError(place(bySegment[s]->line, bySegment[s]->column) + e.what());
    }
    // The fault lies in a segment the file did not describe (a chain it joins, say): name the
    // first entry of that chain's segments, or the file.
    for (const Chain& c : out.chains()) {
      bool inChain = false;
      for (int k : c.segments) inChain = inChain || k == s;
      if (!inChain) continue;
      for (int k : c.segments) {
        if (bySegment[k])
          throw ParseError(place(bySegment[k]->line, bySegment[k]->column) + e.what());
      }
    }
    throw ParseError(name + ":1:1: " + e.what());
  }
  body = std::move(out);
}

std::string formatDigitized(const Body& body, std::vector<std::string>* dropped) {
  std::ostringstream o;
  o << "; human: the digitized description of thesis 7.3 (angles in degrees, lengths in metres)\n";
  for (int s = 0; s < body.size(); ++s) {
    const Segment& seg = body.segment(s);
    o << "(" << seg.name << " " << formatDegrees(seg.pose.x()) << " " << formatDegrees(seg.pose.y())
      << " " << formatDegrees(seg.pose.z()) << "\n  (";
    for (size_t r = 0; r < seg.rings.size(); ++r) {
      const Ring& ring = seg.rings[r];
      if (ring.tilt != 0 && dropped) {
        dropped->push_back(seg.name + " ring " + std::to_string(r));
      }
      const Eigen::Rotation2Dd twist(ring.twist);
      o << (r ? "\n   " : "") << "ring" << (r + 1) << " " << formatNumber(ring.tz) << " (";
      for (size_t j = 0; j < ring.points.size(); ++j) {
        const Eigen::Vector2d p =
            twist * Eigen::Vector2d(ring.sx * ring.points[j].x(), ring.sy * ring.points[j].y());
        o << (j ? " " : "") << formatNumber(p.x()) << " " << formatNumber(p.y());
      }
      o << ")";
    }
    o << "))\n";
  }
  return o.str();
}

}  // namespace human
