#include <algorithm>
#include <sstream>

#include "human/widgets/commands.h"
#include "human/widgets/status_text.h"

namespace human::widgets {
namespace {

std::string pad(std::string s, size_t n) {
  s.resize(std::max(s.size(), n), ' ');
  return s;
}

std::string keysOf(const KeyBindings& bindings, const char* command) {
  std::string keys;
  for (const std::string& k : bindings.keysFor(command)) keys += (keys.empty() ? "" : ",") + k;
  return keys;
}

bool entersMode(const std::string& command) {
  for (const ModeInfo& m : modeTable()) {
    if (m.mode != Mode::Pick && command == m.command) return true;
  }
  return false;
}

}  // namespace

std::string helpScreenText(const KeyBindings& bindings) {
  std::ostringstream o;
  o << "HUMAN EDIT (Chung 1987, ch. 3)   LEFT button on an object: a menu. Move to an item and "
       "hold "
       "the\nbutton to enter its mode; release: back to PICK. Motion changes two parameters, "
       "MIDDLE/RIGHT the third.\n\n";
  o << pad("MODE", 15) << pad("MENU ITEM (WHERE)  KEY", 34) << pad("UP/DOWN", 24)
    << pad("LEFT/RIGHT", 22) << "MIDDLE / RIGHT\n";
  for (const ModeInfo& m : modeTable()) {
    const std::string where = "(" + placeText(m) + ")";
    const std::string enter = std::string(m.menu).empty() ? where : m.menu + (" " + where);
    const std::string keys = m.mode == Mode::Pick ? "" : keysOf(bindings, m.command);
    o << pad(m.name, 15) << pad(pad(enter, 28) + " " + keys, 34) << pad(m.vertical, 24)
      << pad(m.horizontal, 22) << m.middle << " / " << m.right << "\n";
  }
  o << "\nKEYS   (a mode's key works on the picked object; motion then drives it without a "
       "button)\n";
  std::vector<std::string> rows;
  for (const CommandInfo& c : commandTable()) {
    if (entersMode(c.name)) continue;  // in the table above
    const std::string keys = keysOf(bindings, c.name);
    rows.push_back(pad(keys.empty() ? "-" : keys, 22) + c.description);
  }
  const size_t half = (rows.size() + 1) / 2;
  for (size_t i = 0; i < half; ++i) {
    o << pad(rows[i], 70);
    if (i + half < rows.size()) o << rows[i + half];
    o << "\n";
  }
  o << "\nCURSOR   arrow: PICK   box: attached to the object   hourglass: busy   X: empty slot   "
       "R: readable slot";
  return o.str();
}

}  // namespace human::widgets
