// Every command of the modeller in one table (as F3D registers its interactor commands): its
// name, what it does, its default keys and the function that runs it. The key bindings, the
// HELP screen, `human edit --help-keys` and the modeller's execute() all read it.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace human::widgets {

class Modeller;

struct CommandInfo {
  const char* name;               ///< "edit.undo"
  const char* description;        ///< "undo the last change"
  std::vector<const char*> keys;  ///< default chords ("ctrl+z")
  std::function<void(Modeller&)> run;
};

/// The entry commands of the modes (in the mode table's order), then every other command.
const std::vector<CommandInfo>& commandTable();
/// The row named `name`, or null.
const CommandInfo* findCommand(const std::string& name);
/// True when `name` is in commandTable().
bool isCommand(const std::string& name);

}  // namespace human::widgets
