#include "human/widgets/key_bindings.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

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
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BindingError(path + ": cannot open the key file");
  std::stringstream text;
  text << in.rdbuf();
  loadText(text.str(), path);
}

void KeyBindings::loadText(const std::string& text, const std::string& name) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // Turn the byte offset into a line number for the message.
    const size_t at = std::min<size_t>(e.byte, text.size());
    const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
    throw BindingError(name + ":" + std::to_string(line) + ": not valid JSON");
  }
  auto lineOf = [&](const std::string& key) {
    const size_t at = text.find("\"" + key + "\"");
    return at == std::string::npos
               ? 1L
               : 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  };
  if (!doc.is_object() || !doc.contains("bindings") || !doc["bindings"].is_object()) {
    throw BindingError(name + ":1: expected {\"bindings\": {\"key\": \"command\", ...}}");
  }
  for (const auto& [key, value] : doc["bindings"].items()) {
    const std::string chord = normalise(key);
    const std::string where = name + ":" + std::to_string(lineOf(key)) + ": ";
    if (chord.empty()) throw BindingError(where + "\"" + key + "\" is not a key chord");
    if (value.is_null()) {
      unbind(chord);
      continue;
    }
    if (!value.is_string()) throw BindingError(where + "the command must be a string or null");
    const std::string command = value.get<std::string>();
    if (!isCommand(command)) {
      throw BindingError(where + "unknown command \"" + command +
                         "\" (see human edit --help-keys)");
    }
    bind(chord, command);
  }
}

}  // namespace human::widgets
