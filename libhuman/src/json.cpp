#include "json.h"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "human/io.h"
#include "json_reader.h"

namespace human::json {

const Value* Value::find(const std::string& key) const {
  for (const auto& [k, v] : members) {
    if (k == key) return &v;
  }
  return nullptr;
}

const char* typeName(Value::Type t) {
  switch (t) {
    case Value::Type::Null:
      return "null";
    case Value::Type::Bool:
      return "a boolean";
    case Value::Type::Number:
      return "a number";
    case Value::Type::String:
      return "a string";
    case Value::Type::Array:
      return "an array";
    case Value::Type::Object:
      return "an object";
  }
  return "?";
}

namespace {

class Parser {
 public:
  Parser(const std::string& text, const std::string& name) : s_(text), name_(name) {}

  Value document() {
    skipSpace();
    if (pos_ >= s_.size()) fail("the file is empty; expected a JSON object");
    Value v = value(0);
    skipSpace();
    if (pos_ < s_.size()) fail("unexpected text after the end of the JSON document");
    return v;
  }

 private:
  const std::string& s_;
  const std::string& name_;
  size_t pos_ = 0;
  int line_ = 1, col_ = 1;

  [[noreturn]] void fail(const std::string& what) const { failAt(line_, col_, what); }
  [[noreturn]] void failAt(int line, int col, const std::string& what) const {
    throw ParseError(name_ + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + what);
  }

  char peek() const { return pos_ < s_.size() ? s_[pos_] : '\0'; }
  void advance() {
    if (s_[pos_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++pos_;
  }
  void skipSpace() {
    while (pos_ < s_.size() &&
           (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r')) {
      advance();
    }
  }
  void expect(char c, const char* what) {
    if (peek() != c) {
      if (pos_ >= s_.size()) fail(std::string("the file ends early; expected ") + what);
      fail(std::string("expected ") + what + ", found " + describe(peek()));
    }
    advance();
  }
  static std::string describe(char c) {
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) >= 127) {
      char buf[16];
      std::snprintf(buf, sizeof buf, "byte 0x%02x", static_cast<unsigned char>(c));
      return buf;
    }
    return std::string("'") + c + "'";
  }

  Value value(int depth) {
    if (depth > 64) fail("nesting deeper than 64 levels");
    skipSpace();
    Value v;
    v.line = line_;
    v.column = col_;
    if (pos_ >= s_.size()) fail("the file ends early; expected a value");
    const char c = peek();
    if (c == '{') {
      v.type = Value::Type::Object;
      advance();
      skipSpace();
      if (peek() == '}') {
        advance();
        return v;
      }
      for (;;) {
        skipSpace();
        const int kl = line_, kc = col_;
        if (peek() != '"') {
          if (pos_ >= s_.size()) fail("the file ends early inside an object");
          fail("expected a member name in double quotes, found " + describe(peek()));
        }
        std::string key = string();
        if (v.find(key)) failAt(kl, kc, "the member \"" + key + "\" appears twice");
        skipSpace();
        expect(':', "':' after a member name");
        v.members.emplace_back(std::move(key), value(depth + 1));
        v.keyPlaces.emplace_back(kl, kc);
        skipSpace();
        if (peek() == ',') {
          advance();
          continue;
        }
        expect('}', "',' or '}' in an object");
        return v;
      }
    }
    if (c == '[') {
      v.type = Value::Type::Array;
      advance();
      skipSpace();
      if (peek() == ']') {
        advance();
        return v;
      }
      for (;;) {
        v.items.push_back(value(depth + 1));
        skipSpace();
        if (peek() == ',') {
          advance();
          continue;
        }
        expect(']', "',' or ']' in an array");
        return v;
      }
    }
    if (c == '"') {
      v.type = Value::Type::String;
      v.string = string();
      return v;
    }
    if (c == '-' || (c >= '0' && c <= '9')) {
      v.type = Value::Type::Number;
      v.number = number();
      return v;
    }
    if (word("true")) {
      v.type = Value::Type::Bool;
      v.boolean = true;
      return v;
    }
    if (word("false")) {
      v.type = Value::Type::Bool;
      return v;
    }
    if (word("null")) return v;
    if (s_.compare(pos_, 3, "NaN") == 0 || s_.compare(pos_, 8, "Infinity") == 0) {
      fail("NaN and Infinity are not numbers a model may hold");
    }
    fail("expected a value, found " + describe(c));
  }

  bool word(const char* w) {
    const size_t n = std::char_traits<char>::length(w);
    if (s_.compare(pos_, n, w) != 0) return false;
    for (size_t i = 0; i < n; ++i) advance();
    return true;
  }

  double number() {
    const int l = line_, c = col_;
    const size_t start = pos_;
    if (peek() == '-') advance();
    if (peek() == '0') {
      advance();
    } else if (peek() >= '1' && peek() <= '9') {
      while (peek() >= '0' && peek() <= '9') advance();
    } else {
      fail("a number needs digits after '-'");
    }
    if (peek() == '.') {
      advance();
      if (!(peek() >= '0' && peek() <= '9')) fail("a number needs digits after '.'");
      while (peek() >= '0' && peek() <= '9') advance();
    }
    if (peek() == 'e' || peek() == 'E') {
      advance();
      if (peek() == '+' || peek() == '-') advance();
      if (!(peek() >= '0' && peek() <= '9')) fail("a number needs digits in its exponent");
      while (peek() >= '0' && peek() <= '9') advance();
    }
    const std::string token = s_.substr(start, pos_ - start);
    const double d = std::strtod(token.c_str(), nullptr);
    if (!std::isfinite(d)) failAt(l, c, "the number " + token + " is too large");
    return d;
  }

  std::string string() {
    advance();  // opening quote
    std::string out;
    for (;;) {
      if (pos_ >= s_.size()) fail("the file ends inside a string");
      const char c = peek();
      if (c == '"') {
        advance();
        return out;
      }
      if (static_cast<unsigned char>(c) < 32) fail("a control character inside a string");
      if (c != '\\') {
        out += c;
        advance();
        continue;
      }
      advance();
      const char e = peek();
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          advance();
          unsigned code = 0;
          for (int i = 0; i < 4; ++i) {
            const char h = peek();
            code <<= 4;
            if (h >= '0' && h <= '9')
              code |= h - '0';
            else if (h >= 'a' && h <= 'f')
              code |= h - 'a' + 10;
            else if (h >= 'A' && h <= 'F')
              code |= h - 'A' + 10;
            else
              fail("\\u needs four hexadecimal digits");
            if (i < 3) advance();
          }
          // UTF-8 for the basic plane; surrogate halves are kept as they are.
          if (code < 0x80) {
            out += static_cast<char>(code);
          } else if (code < 0x800) {
            out += static_cast<char>(0xC0 | (code >> 6));
            out += static_cast<char>(0x80 | (code & 0x3F));
          } else {
            out += static_cast<char>(0xE0 | (code >> 12));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (code & 0x3F));
          }
          break;
        }
        default:
          if (pos_ >= s_.size()) fail("the file ends inside a string");
          fail("unknown escape \\" + std::string(1, e) + " in a string");
      }
      advance();
    }
  }
};

}  // namespace

Value parse(const std::string& text, const std::string& name) {
  return Parser(text, name).document();
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 32) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string readFile(const std::string& path) {
  constexpr size_t kMaxFileBytes = 64u << 20;
  struct stat st;
  if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    throw ParseError(path + ":1:1: is a directory, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path + ":1:1: cannot open the file: " + std::strerror(errno));
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes) {
      throw ParseError(path + ":1:1: the file is larger than 64 MiB");
    }
  }
  return text;
}

std::string formatNumber(double d) {
  if (d == 0) return "0";  // also turns -0 into 0
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", d);
  // Prefer the shortest form that reads back exactly.
  for (int prec = 6; prec < 17; ++prec) {
    char shorter[32];
    std::snprintf(shorter, sizeof shorter, "%.*g", prec, d);
    if (std::strtod(shorter, nullptr) == d) return shorter;
  }
  return buf;
}

std::string formatRing(const Ring& g) {
  std::string o =
      "{\"tz\": " + formatNumber(g.tz) + ", \"tilt_deg\": " + formatNumber(g.tilt / kDeg) +
      ", \"twist_deg\": " + formatNumber(g.twist / kDeg) + ", \"sx\": " + formatNumber(g.sx) +
      ", \"sy\": " + formatNumber(g.sy) + ",\n         \"points\": [";
  for (size_t j = 0; j < g.points.size(); ++j) {
    o += (j ? ", [" : "[") + formatNumber(g.points[j].x()) + ", " + formatNumber(g.points[j].y()) +
         "]";
  }
  return o + "]}";
}

}  // namespace human::json
