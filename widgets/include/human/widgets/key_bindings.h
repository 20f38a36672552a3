// The one table of keyboard shortcuts (thesis 7.2: the user defines the keys): key chord ->
// command name from commandTable(). Defaults in code; a user file overrides them.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace human::widgets {

/// A bad key file: the message names the file, line and column.
class BindingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class KeyBindings {
 public:
  /// The default bindings (see docs/keys.md).
  static KeyBindings defaults();

  /// Applies a user file over these bindings: {"bindings": {"ctrl+z": "edit.undo", "u": null}}
  /// binds or, with null, unbinds. Unknown commands and malformed chords are errors.
  void load(const std::string& path);
  void loadText(const std::string& text, const std::string& name);

  /// The chord of a key event as VTK reports it: "ctrl+shift+z", "f1", "delete".
  static std::string chord(const std::string& keysym, bool ctrl, bool shift, bool alt);
  /// The same form for a chord a user wrote ("Ctrl+Z" -> "ctrl+shift+z"); "" if malformed.
  static std::string normalise(const std::string& text);

  void bind(const std::string& chord, const std::string& command);
  void unbind(const std::string& chord);
  /// The command bound to a chord, or "".
  std::string command(const std::string& chord) const;
  /// Every chord bound to a command, sorted.
  std::vector<std::string> keysFor(const std::string& command) const;
  const std::map<std::string, std::string>& all() const { return table_; }

 private:
  std::map<std::string, std::string> table_;
};

}  // namespace human::widgets
