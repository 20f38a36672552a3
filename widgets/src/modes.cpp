#include "human/widgets/modes.h"

#include <stdexcept>

namespace human::widgets {

const std::vector<ModeInfo>& modeTable() {
  static const std::vector<ModeInfo> table = {
      {Mode::ChangeView, "CHANGE VIEW", "viewing", "change view", "mode.change-view",
       "pan (GLOBAL: eye up)", "pan (GLOBAL: eye round)", "zoom in", "zoom out"},
      {Mode::MoveObject, "MOVE OBJECT", "viewing", "move object", "mode.move-object",
       "turn about horizontal", "turn about vertical", "scale up", "scale down (shift: move)"},
      {Mode::Pick, "PICK", "utilities", "", "mode.end", "-", "-", "zoom in", "zoom out"},
      {Mode::Help, "HELP", "utilities", "help", "mode.help", "-", "-", "-", "-"},
      {Mode::MoveJoint, "MOVE JOINT", "posture", "move joint", "mode.move-joint", "rx (flexion)",
       "ry (lateral)", "rz + (twist)", "rz -"},
      {Mode::PostureIO, "POSTURE I/O", "posture", "posture I/O", "mode.posture-io", "-",
       "choose the slot", "load", "save"},
      {Mode::DragPoint, "DRAG POINT", "shape", "drag point", "mode.drag-point", "up/down in view",
       "left/right in view", "toward you", "away"},
      {Mode::ChangeSegment, "CHANGE SEGMENT", "shape", "edit shape", "mode.change-segment",
       "longer/shorter", "fatter/thinner", "deeper (sy)", "flatter"},
      {Mode::MoveRing, "MOVE RING", "shape", "move ring", "mode.move-ring", "tz along segment",
       "tilt", "sy larger", "smaller"},
      {Mode::ChangeRing, "CHANGE RING", "shape", "edit shape", "mode.change-ring",
       "expand/contract", "twist", "sx wider", "narrower"},
      {Mode::ShapeIO, "SHAPE I/O", "shape", "shape I/O", "mode.shape-io", "-", "choose the slot",
       "load", "save"},
  };
  return table;
}

const ModeInfo& modeInfo(Mode mode) {
  for (const ModeInfo& m : modeTable()) {
    if (m.mode == mode) return m;
  }
  throw std::logic_error("unknown mode");
}

const std::vector<CommandInfo>& commandTable() {
  static const std::vector<CommandInfo> table = {
      {"mode.change-view", "CHANGE VIEW on the view under the cursor"},
      {"mode.move-object", "MOVE OBJECT: turn, move and scale the figure"},
      {"mode.help", "HELP: show or hide this screen"},
      {"mode.move-joint", "MOVE JOINT on the picked segment"},
      {"mode.posture-io", "POSTURE I/O: load or save a numbered posture"},
      {"mode.drag-point", "DRAG POINT on the picked control point"},
      {"mode.change-segment", "CHANGE SEGMENT on the picked segment"},
      {"mode.move-ring", "MOVE RING on the picked ring"},
      {"mode.change-ring", "CHANGE RING on the picked ring"},
      {"mode.shape-io", "SHAPE I/O: load or save a numbered standard shape"},
      {"mode.end", "end a mode entered from the keyboard"},
      {"mode.cancel", "cancel the mode and its change; or unpick"},
      {"edit.undo", "undo the last change"},
      {"edit.redo", "redo what was undone"},
      {"edit.insert-ring", "insert a ring after the picked ring"},
      {"edit.delete-ring", "delete the picked ring"},
      {"edit.mirror-posture", "mirror posture on/off (the other side follows)"},
      {"view.surface", "shaded surface on/off"},
      {"view.grid", "grid of curves on/off"},
      {"view.hide-curve", "hide the picked ring or vertical curve"},
      {"view.show-curves", "show every hidden curve again"},
      {"view.reset", "fit every view to the figure again"},
      {"view.layout-1", "one view (FRONT)"},
      {"view.layout-2", "two views (FRONT, SIDE)"},
      {"view.layout-4", "the four views"},
      {"file.save", "save the model to its file (atomically)"},
      {"app.quit", "quit"},
  };
  return table;
}

bool isCommand(const std::string& name) {
  for (const CommandInfo& c : commandTable()) {
    if (name == c.name) return true;
  }
  return false;
}

std::string buttonHelp(Mode mode) {
  const ModeInfo& m = modeInfo(mode);
  if (mode == Mode::Pick) {
    return "PICK   left: pick and hold for the menu   middle: zoom in   right: zoom out   "
           "h: help";
  }
  if (mode == Mode::Help) return "HELP   release the button (or press h) to return to PICK";
  std::string s = std::string(m.name) + "   ";
  if (std::string(m.vertical) != "-") s += std::string("up/down: ") + m.vertical + "   ";
  if (std::string(m.horizontal) != "-") s += std::string("left/right: ") + m.horizontal + "   ";
  s += std::string("middle: ") + m.middle + "   right: " + m.right + "   release: PICK";
  return s;
}

}  // namespace human::widgets
