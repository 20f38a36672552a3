// The modes of thesis 3.4.2 (table 3-1) and every other command of the modeller, in one table
// that the menus, the button help, the HELP screen and the key bindings all read.
#pragma once

#include <string>
#include <vector>

namespace human::widgets {

enum class Mode {
  Pick,
  Help,
  ChangeView,
  MoveObject,
  MoveJoint,
  PostureIO,
  DragPoint,
  ChangeSegment,
  MoveRing,
  ChangeRing,
  ShapeIO
};

/// One mode: its name on the screen, its category (viewing, utilities, posture, shape), and
/// what the mouse does in it (Appendix B map3: vertical and horizontal motion change two
/// parameters, the middle and right buttons raise and lower the third).
struct ModeInfo {
  Mode mode;
  const char* name;        ///< "MOVE JOINT"
  const char* category;    ///< "posture"
  const char* menu;        ///< the menu item that enters it ("move joint"), "" for none
  const char* command;     ///< the command that enters it from the keyboard ("mode.move-joint")
  const char* vertical;    ///< what vertical motion changes
  const char* horizontal;  ///< what horizontal motion changes
  const char* middle;      ///< what the middle button does
  const char* right;       ///< what the right button does
};

/// Every mode, in the thesis's order (viewing, utilities, posture, shape).
const std::vector<ModeInfo>& modeTable();
const ModeInfo& modeInfo(Mode mode);

/// A command that a key can be bound to: the modes' commands and the actions.
struct CommandInfo {
  const char* name;         ///< "edit.undo"
  const char* description;  ///< "undo the last change"
};
const std::vector<CommandInfo>& commandTable();
/// True when `name` is in commandTable().
bool isCommand(const std::string& name);

/// The bottom strip's text for a mode: what each button and the motion do.
std::string buttonHelp(Mode mode);

}  // namespace human::widgets
