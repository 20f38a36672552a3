// A small JSON reader that remembers where each value stood (line and column), so that every
// error in a file can name its place.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace human::json {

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
};

const char* typeName(Value::Type t);

/// Parses JSON text. Throws human::ParseError "name:line:column: what" on bad input.
/// Nesting deeper than 64 levels is refused so that no input can exhaust the stack.
Value parse(const std::string& text, const std::string& name);

/// Quotes a string as a JSON string literal.
std::string quote(const std::string& s);

}  // namespace human::json
