#include "human/digitized.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "human/format.h"
#include "human/read_file.h"
#include "human/units.h"
#include "text_cursor.h"

namespace human {
namespace {

constexpr size_t kMaxBytes = 16u << 20;
constexpr size_t kMaxEntries = 1000, kMaxRings = 1000, kMaxNumbers = 2000;

struct Token {
  enum Kind { Open, Close, Atom, End } kind = End;
  std::string text;
  int line = 1, column = 1;
};

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

class Lexer {
 public:
  Lexer(const std::string& s, const std::string& name) : c_(s, name) {}

  Token next() {
    for (;;) {
      c_.skipWhile(isSpace);
      if (c_.peek() != ';') break;
      c_.skipWhile([](char c) { return c != '\n'; });
    }
    Token t;
    t.line = c_.line();
    t.column = c_.column();
    if (c_.atEnd()) return t;
    const size_t start = c_.pos();
    if (c_.peek() == '(' || c_.peek() == ')') {
      t.kind = c_.peek() == '(' ? Token::Open : Token::Close;
      c_.advance();
    } else {
      t.kind = Token::Atom;
      c_.skipWhile([](char c) { return !isSpace(c) && c != '(' && c != ')' && c != ';'; });
    }
    t.text = c_.since(start);
    return t;
  }

  [[noreturn]] void fail(const Token& t, const std::string& what) const {
    c_.failAt(t.line, t.column, what);
  }

  static std::string shown(const Token& t) {
    return t.kind == Token::End ? "the end of the file" : shownToken(t.text);
  }

  void expect(const Token& t, Token::Kind k, const char* what) const {
    if (t.kind != k) fail(t, std::string("expected ") + what + ", found " + shown(t));
  }

  double number(const Token& t, const char* what) const {
    if (t.kind != Token::Atom || !isDecimal(t.text)) {
      fail(t, std::string("expected ") + what + ", found " + shown(t));
    }
    const double d = std::strtod(t.text.c_str(), nullptr);
    if (!std::isfinite(d)) fail(t, "the number " + shown(t) + " is too large");
    return d;
  }

 private:
  TextCursor c_;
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
    for (int a = 0; a < 3; ++a) d.angles[a] = radians(lx.number(lx.next(), names[a]));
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
  if (out.empty()) {
    // Like every other reader: an empty file is an error, not an empty description.
    lx.fail(lx.next(), "the file is empty; expected '(' to start a segment");
  }
  return out;
}

std::vector<DigitizedSegment> loadDigitized(const std::string& path) {
  return parseDigitized(readFile(path, kMaxBytes, "a digitized description"), path);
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
