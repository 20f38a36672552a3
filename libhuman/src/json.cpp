#include "human/json.h"

#include <cmath>
#include <cstdlib>

#include "human/format.h"
#include "text_cursor.h"

namespace human::json {

const Value* Value::find(const std::string& key) const {
  for (const auto& [k, v] : members) {
    if (k == key) return &v;
  }
  return nullptr;
}

Value Value::ofNumber(double number) {
  Value v;
  v.type = Type::Number;
  v.number = number;
  return v;
}

Value Value::of(const std::string& string) {
  Value v;
  v.type = Type::String;
  v.string = string;
  return v;
}

Value Value::ofBool(bool boolean) {
  Value v;
  v.type = Type::Bool;
  v.boolean = boolean;
  return v;
}

Value Value::object() {
  Value v;
  v.type = Type::Object;
  return v;
}

Value Value::array() {
  Value v;
  v.type = Type::Array;
  return v;
}

Value& Value::operator[](const std::string& key) {
  if (type == Type::Null) type = Type::Object;
  for (auto& [k, v] : members) {
    if (k == key) return v;
  }
  members.emplace_back(key, Value());
  keyPlaces.emplace_back(0, 0);
  return members.back().second;
}

Value& Value::push(Value item) {
  if (type == Type::Null) type = Type::Array;
  items.push_back(std::move(item));
  return items.back();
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
  Parser(const std::string& text, const std::string& name) : c_(text, name) {}

  Value document() {
    skipSpace();
    if (c_.atEnd()) fail("the file is empty; expected a JSON object");
    Value v = value(0);
    skipSpace();
    if (!c_.atEnd()) fail("unexpected text after the end of the JSON document");
    return v;
  }

 private:
  TextCursor c_;

  [[noreturn]] void fail(const std::string& what) const { c_.fail(what); }
  [[noreturn]] void failAt(int line, int col, const std::string& what) const {
    c_.failAt(line, col, what);
  }
  char peek() const { return c_.peek(); }
  void advance() { c_.advance(); }
  void skipSpace() { c_.skipWhile(isBlank); }
  void expect(char c, const char* what) {
    if (peek() != c) {
      if (c_.atEnd()) fail(std::string("the file ends early; expected ") + what);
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
    v.line = c_.line();
    v.column = c_.column();
    if (c_.atEnd()) fail("the file ends early; expected a value");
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
        const int kl = c_.line(), kc = c_.column();
        if (peek() != '"') {
          if (c_.atEnd()) fail("the file ends early inside an object");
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
    if (c_.at("NaN") || c_.at("Infinity")) {
      fail("NaN and Infinity are not numbers a model may hold");
    }
    fail("expected a value, found " + describe(c));
  }

  bool word(const char* w) {
    if (!c_.at(w)) return false;
    for (const char* p = w; *p; ++p) advance();
    return true;
  }

  double number() {
    const int l = c_.line(), c = c_.column();
    const size_t start = c_.pos();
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
    const std::string token = c_.since(start);
    const double d = std::strtod(token.c_str(), nullptr);
    if (!std::isfinite(d)) failAt(l, c, "the number " + token + " is too large");
    return d;
  }

  std::string string() {
    advance();  // opening quote
    std::string out;
    for (;;) {
      if (c_.atEnd()) fail("the file ends inside a string");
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
          if (c_.atEnd()) fail("the file ends inside a string");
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

namespace {

void dumpTo(std::string& o, const Value& v, int indent, int depth) {
  const std::string in =
      indent ? "\n" + std::string(static_cast<size_t>(indent * (depth + 1)), ' ') : std::string();
  const std::string out =
      indent ? "\n" + std::string(static_cast<size_t>(indent * depth), ' ') : std::string();
  const char* comma = indent ? "," : ", ";
  switch (v.type) {
    case Value::Type::Null:
      o += "null";
      return;
    case Value::Type::Bool:
      o += v.boolean ? "true" : "false";
      return;
    case Value::Type::Number:
      o += formatNumber(v.number);
      return;
    case Value::Type::String:
      o += quote(v.string);
      return;
    case Value::Type::Array:
      if (v.items.empty()) {
        o += "[]";
        return;
      }
      o += "[";
      for (size_t i = 0; i < v.items.size(); ++i) {
        o += (i ? comma : "") + in;
        dumpTo(o, v.items[i], indent, depth + 1);
      }
      o += out + "]";
      return;
    case Value::Type::Object:
      if (v.members.empty()) {
        o += "{}";
        return;
      }
      o += "{";
      for (size_t i = 0; i < v.members.size(); ++i) {
        o += (i ? comma : "") + in + quote(v.members[i].first) + ": ";
        dumpTo(o, v.members[i].second, indent, depth + 1);
      }
      o += out + "}";
      return;
  }
}

}  // namespace

std::string dump(const Value& value, int indent) {
  std::string o;
  dumpTo(o, value, indent, 0);
  return o;
}

}  // namespace human::json
