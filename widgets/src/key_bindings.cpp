#include "human/widgets/key_bindings.h"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "human/json.h"
#include "human/read_file.h"
#include "human/widgets/commands.h"

namespace human::widgets {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

KeyBindings KeyBindings::defaults() {
  KeyBindings k;
  for (const CommandInfo& c : commandTable()) {
    for (const char* chord : c.keys) k.bind(chord, c.name);
  }
  return k;
}

std::string KeyBindings::chord(const std::string& keysym, bool ctrl, bool shift, bool alt) {
  std::string key = keysym;
  // X reports shift+b as the keysym "B": a letter's case is the shift key.
  if (key.size() == 1 && std::isupper(static_cast<unsigned char>(key[0]))) {
    shift = true;
    key = lower(key);
  }
  key = lower(key);
  std::string out;
  if (ctrl) out += "ctrl+";
  if (alt) out += "alt+";
  if (shift) out += "shift+";
  return out + key;
}

std::string KeyBindings::normalise(const std::string& text) {
  bool ctrl = false, shift = false, alt = false;
  // "ctrl++" binds the plus key: a trailing "+" after a separator is the key itself.
  std::string modifiers = text, key;
  if (text == "+") {
    modifiers.clear();
    key = "+";
  } else if (text.size() >= 2 && text.compare(text.size() - 2, 2, "++") == 0) {
    modifiers = text.substr(0, text.size() - 2);
    key = "+";
  } else {
    const size_t at = text.rfind('+');
    key = at == std::string::npos ? text : text.substr(at + 1);
    modifiers = at == std::string::npos ? "" : text.substr(0, at);
  }
  if (key.empty()) return "";
  std::stringstream in(modifiers);
  std::string part;
  while (!modifiers.empty() && std::getline(in, part, '+')) {
    const std::string m = lower(part);
    if (m == "ctrl" || m == "control") {
      ctrl = true;
    } else if (m == "shift") {
      shift = true;
    } else if (m == "alt") {
      alt = true;
    } else {
      return "";
    }
  }
  return chord(key, ctrl, shift, alt);
}

void KeyBindings::bind(const std::string& chord, const std::string& command) {
  table_[chord] = command;
}

void KeyBindings::unbind(const std::string& chord) { table_.erase(chord); }

std::string KeyBindings::command(const std::string& chord) const {
  const auto it = table_.find(chord);
  return it == table_.end() ? "" : it->second;
}

std::vector<std::string> KeyBindings::keysFor(const std::string& command) const {
  std::vector<std::string> out;
  for (const auto& [chord, c] : table_) {
    if (c == command) out.push_back(chord);
  }
  return out;
}

void KeyBindings::load(const std::string& path) {
  // A key file binds a few dozen chords; anything near this size is not one.
  constexpr size_t kMaxBytes = 1u << 20;
  std::string text;
  try {
    text = human::readFile(path, kMaxBytes, "a key file");
  } catch (const human::ParseError& e) {
    throw BindingError(e.what());
  }
  loadText(text, path);
}

void KeyBindings::loadText(const std::string& text, const std::string& name) {
  namespace json = human::json;
  using Type = json::Value::Type;
  json::Value doc;
  try {
    doc = json::parse(text, name);
  } catch (const human::ParseError& e) {
    throw BindingError(e.what());
  }
  auto place = [&](int line, int column) {
    return name + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
  };
  const json::Value* bindings = doc.type == Type::Object ? doc.find("bindings") : nullptr;
  if (!bindings || bindings->type != Type::Object) {
    const json::Value& at = bindings ? *bindings : doc;
    throw BindingError(place(at.line, at.column) +
                       "expected {\"bindings\": {\"key\": \"command\", ...}}");
  }
  for (size_t i = 0; i < bindings->members.size(); ++i) {
    const auto& [key, value] = bindings->members[i];
    const auto [line, column] = bindings->keyPlaces[i];
    const std::string chord = normalise(key);
    if (chord.empty())
      throw BindingError(place(line, column) + "\"" + key + "\" is not a key chord");
    if (value.type == Type::Null) {
      unbind(chord);
      continue;
    }
    if (value.type != Type::String) {
      throw BindingError(place(value.line, value.column) + "the command must be a string or null");
    }
    if (!isCommand(value.string)) {
      throw BindingError(place(value.line, value.column) + "unknown command \"" + value.string +
                         "\" (see human edit --help-keys)");
    }
    bind(chord, value.string);
  }
}

}  // namespace human::widgets
