// libhuman's JSON reader, the project's one: it remembers where each value stood (line and
// column), so that every error in a file can name its place.
#pragma once

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "human/errors.h"

namespace human::json {

/// One JSON value with the line and column where it starts.
struct Value {
  enum class Type { Null, Bool, Number, String, Array, Object };
  Type type = Type::Null;
  bool boolean = false;
  double number = 0;
  std::string string;
  std::vector<Value> items;                            ///< Array
  std::vector<std::pair<std::string, Value>> members;  ///< Object, in file order
  std::vector<std::pair<int, int>> keyPlaces;          ///< line, column of each member's key
  int line = 1, column = 1;

  /// The member named so, or nullptr.
  const Value* find(const std::string& key) const;

  // Builders, for writing JSON with dump(). A number is a double (integers up to 2^53 exact).
  template <class T, std::enable_if_t<std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, int> = 0>
  static Value of(T number) {
    return ofNumber(static_cast<double>(number));
  }
  static Value ofNumber(double number);
  static Value of(const std::string& string);
  static Value of(const char* string) { return of(std::string(string)); }
  static Value ofBool(bool boolean);
  static Value object();
  static Value array();
  /// The member named so, appended as null when missing (members keep their order); the value
  /// becomes an object if it was null.
  Value& operator[](const std::string& key);
  /// Appends an item; the value becomes an array if it was null.
  Value& push(Value item);
};

/// "a number", "an object", ... for messages.
const char* typeName(Value::Type t);

/// Parses JSON text (a UTF-8 byte-order mark is skipped; UTF-16 is refused as such). Throws
/// human::ParseError "name:line:column: what" on bad input. Nesting deeper than 64 levels is
/// refused so that no input can exhaust the stack.
Value parse(const std::string& text, const std::string& name);

/// Quotes a string as a JSON string literal.
std::string quote(const std::string& s);

/// The value as JSON text, `indent` spaces a level (0: on one line); numbers in their shortest
/// exact form.
std::string dump(const Value& value, int indent = 2);

}  // namespace human::json
