// The modes of thesis 3.4.2 (table 3-1), one row each: its menu item and where the item
// appears, what must be picked first, whether it edits the body, its cursor, what the mouse
// does in it (Appendix B map3: vertical and horizontal motion change two parameters, the middle
// and right buttons raise and lower the third) and its part of the status strip. The menus,
// the button help, the HELP screen, the command table and the key bindings all read it.
#pragma once

#include <string>
#include <vector>

namespace human::widgets {

class Modeller;
struct StatusInputs;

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

/// What the pop-up menu was opened over: a kind of picked object, a view's empty space, or the
/// border of the window (the strips, the gaps and the edge of each view).
enum class Place { Segment, VerticalCurve, Point, Ring, View, Border };
/// A menu item's place and its position among that menu's items.
struct MenuSlot {
  Place place;
  int order;
};
/// What must be picked before a mode can be entered.
enum class Needs { Nothing, Segment, Ring, Point };
/// The cursor in a mode (thesis 3.4.4): the arrow, a box attached to the object, or a slot's
/// X (empty) or R (readable).
enum class ModeCursor { Arrow, Box, Slot };

struct ModeInfo {
  Mode mode;
  const char* name;               ///< "MOVE JOINT"
  const char* category;           ///< "posture"
  const char* menu;               ///< the menu item that enters it ("move joint"), "" for none
  std::vector<MenuSlot> places;   ///< the menus the item is in
  Needs needs;                    ///< what must be picked first
  bool editsBody;                 ///< one Editor command (one undo step) from entry to exit
  bool dragDetail;                ///< the coarse drag surface while in it
  bool returnsPointer;            ///< on exit the pointer goes back to the pick (thesis 6.1)
  bool followsPointer;            ///< motion drives it even without displacement
  ModeCursor cursor;              ///< while in it
  const char* command;            ///< the command that enters it ("mode.move-joint")
  const char* description;        ///< the command's line in the key list
  std::vector<const char*> keys;  ///< its default keys
  const char* vertical;           ///< what vertical motion changes
  const char* horizontal;         ///< what horizontal motion changes
  const char* middle;             ///< what the middle button does
  const char* right;              ///< what the right button does
  void (*enter)(Modeller&, int x, int y);               ///< at entry, or null
  void (*drag)(Modeller&, int dx, int dy, bool shift);  ///< motion, or null
  void (*third)(Modeller&, int sign);          ///< middle (+1) and right (-1) buttons, or null
  std::string (*status)(const StatusInputs&);  ///< its part of the status strip, or null
};

/// Every mode, in the thesis's order (viewing, utilities, posture, shape).
const std::vector<ModeInfo>& modeTable();
const ModeInfo& modeInfo(Mode mode);

/// Where a mode's menu item appears, in words ("point, ring"), for the HELP screen.
std::string placeText(const ModeInfo& mode);

}  // namespace human::widgets
